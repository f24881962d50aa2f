/// @file
/// The experiment planner (`fogcal plan`): before the experiment, how long must the triad dwell,
/// and at how many attitudes, to reach a given precision?
///
/// For each attitude set and each dwell time of a grid, the Cramér-Rao bound of the 12
/// coefficients (calib/cramer_rao.hpp) under the sensor's noise model (sim/gyro_noise.hpp: the
/// same model the simulator, the weights and the Allan fit use; typically read from the noise
/// model `fogcal allan` wrote) for a schedule of dwells of that length separated by
/// `transition_s`. The bound is summarised per group: the worst scale factor (ppm of K), the
/// worst bias (deg/h) and the worst misalignment (arcsec; from the Earth-rate norm only the
/// sums Egij + Egji are observable and the individual misalignments are gauge-fixed,
/// std(Egij) = std(sum)/2).
///
/// The gyro bias is given three ways (calib/gyro_bias_figures.hpp, docs/calibration.md §11):
/// the bound's std (`bias_dph`: the error against one constant bias for ever, which under
/// flicker depends on the band's longest correlation time and includes the bias' own wander),
/// the error against the bias averaged over the experiment (`bias_vs_experiment_dph`: what the
/// calibration achieves; the sandwich A C_avg A^T of the fit's gain, for the norm alone the
/// 9-combination GLS of the bound) and the wander of the bias averaged over the `horizon_h`
/// hours after the experiment against that average (`bias_wander_dph`, the noise model alone).
///
/// A target (K ppm, bias deg/h, misalignment arcsec) is reached at the shortest dwell of the
/// grid where every group is at or below it; the bias target is judged against the
/// experiment's average (what a calibration achieves; the wander after it is a property of the
/// sensor, not of the experiment). When no dwell reaches it, the planner says which noise term
/// sets the floor: the figure at the longest dwell is recomputed with each term of the noise
/// model alone, and the term whose figure comes closest to the full one is named. Bias
/// instability (flicker) does not average away with longer dwells (the dwell means wander
/// between attitudes), so the floor is often reached within the grid.
///
/// Sources (`sources`, default the norm alone: the gyro-only bound above). With the vertical or
/// the rotations the experiment is a hand-rotated one with accelerometers: the schedule of
/// sim/rotation_schedule.hpp over the set's attitudes (single-axis turns, 10-90 deg/s; the
/// turns' own durations replace `transition_s` in the bound) and the joint bound of
/// calib/imu_least_squares.hpp (ladder_rung: gyro and accelerometer, one parameter set for
/// every rung, the accelerometer noise `accel_noise`). Each point then also carries the ladder
/// norm, norm+vertical, norm+vertical+rotation up to the requested set, so that the plan shows
/// what each source buys at each dwell.
///
/// Attitude sets: the norm alone needs at least 9 attitudes (the 9 combinations it determines);
/// with the vertical or the rotations any set of 3 or more is planned, and what it does not
/// determine is held as `fogcal calibrate` holds it (its bound NaN), e.g. the classic
/// 6-position test.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "fogcal/calib/cramer_rao.hpp"
#include "fogcal/calib/gyro_bias_figures.hpp"
#include "fogcal/calib/imu_problem.hpp"
#include "fogcal/geo/attitude.hpp"
#include "fogcal/geo/geodetic.hpp"
#include "fogcal/model/coefficients.hpp"
#include "fogcal/sim/accel_noise.hpp"
#include "fogcal/sim/gyro_noise.hpp"

namespace fogcal::calib {

/// Precision targets, 1-sigma; a target <= 0 is not checked.
struct PlanTarget {
  double scale_factor_ppm = 0.0;
  double bias_dph = 0.0;
  double misalignment_arcsec = 0.0;
  bool any() const { return scale_factor_ppm > 0.0 || bias_dph > 0.0 || misalignment_arcsec > 0.0; }
};

/// One attitude set to plan for.
struct AttitudeSet {
  std::string name;  ///< "24", "12", "random:N" or a file name
  std::vector<Attitude> attitudes;
};

struct PlanOptions {
  std::vector<AttitudeSet> sets;                       ///< empty: the 24 cube attitudes
  Coefficients preset = Coefficients::paper_preset();  ///< the triad the bound is evaluated at
  Geodetic site = Geodetic::from_degrees(45.7, 126.6, 0.0);
  GyroNoiseOptions noise;
  /// Dwell times to evaluate, s (empty: 30 s .. 30000 s (8.3 h), 3 per decade).
  std::vector<double> dwell_s;
  double transition_s = 60.0;  ///< time between dwells (the noise runs on)
  PlanTarget target;
  SourceSet sources = SourceSet::only_norm();
  AccelNoiseOptions accel_noise;  ///< with the vertical or rotation sources
  double horizon_h = 24.0;        ///< of the bias wander after the experiment
  void validate() const;          ///< OptionError naming the field
};

/// The group summary of one source set's bound (see PlanPoint).
struct PlanRung {
  std::string sources;  ///< "norm", "norm+vertical", ...
  double scale_factor_ppm = 0.0;
  double bias_dph = 0.0;
  double misalignment_arcsec = 0.0;  ///< individual when determined, else gauge-fixed
};

/// The bound of one attitude set at one dwell, and its summary per group.
struct PlanPoint {
  double dwell_s = 0.0;
  double experiment_s = 0.0;  ///< total time: dwells and transitions
  CramerRaoBound bound;
  double scale_factor_ppm = 0.0;        ///< worst axis
  double bias_dph = 0.0;                ///< worst axis, against one constant bias
  double misalignment_arcsec = 0.0;     ///< worst misalignment (gauge-fixed)
  double bias_vs_experiment_dph = 0.0;  ///< worst axis, against the experiment's average
  double bias_wander_dph = 0.0;         ///< worst axis, over horizon_h after the experiment
  GyroBiasFigures gyro_bias;            ///< the three figures per axis (the requested sources)
  bool meets_target = false;            ///< K, bias against the experiment's average, misal
  /// With sources beyond the norm: the ladder up to the requested set (the last rung is the
  /// point's own summary).
  std::vector<PlanRung> ladder;
};

struct SetPlan {
  AttitudeSet set;
  std::vector<PlanPoint> points;                  ///< in the order of the dwell grid
  std::optional<double> dwell_reaching_target_s;  ///< shortest dwell meeting the target
  /// When the target is not reached: the noise term that sets the floor ("white rate noise
  /// (ARW)", "bias instability (flicker)", ...) and the floor of each group at the longest dwell.
  std::string limiting_term;
};

struct PlanResult {
  PlanOptions options;
  std::vector<SetPlan> sets;
  std::string summary() const;  ///< a few lines: the answer per attitude set
  /// True when no target is set or some attitude set reaches it.
  bool target_reached() const;
};

/// The default grid: 30 s .. 30000 s (8.3 h), 3 per decade.
std::vector<double> default_dwell_grid();

PlanResult plan_experiment(const PlanOptions& options);

}  // namespace fogcal::calib
