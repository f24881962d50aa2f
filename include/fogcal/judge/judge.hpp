/// @file
/// A navigation verdict with uncertainty (`fogcal judge`): which coefficient set navigates
/// better, and with what confidence.
///
/// One navigation run cannot decide it: the gyro noise (the flicker bias instability of
/// sim/gyro_noise.hpp above all) moves a 24 h static error by nautical miles from run to run,
/// as much as the coefficient sets differ. So the trajectory is simulated R times with the true
/// ("now") coefficients, each realisation with its own noise (run r: seed derive_seed(seed, r),
/// independent of the thread count), and every realisation is navigated with every set
/// (nav::navigate_each, one pass per realisation). Per set: the final and the maximum
/// horizontal error over the realisations as mean, std and the 5/50/95 % quantiles; per pair
/// of sets: P(a ends closer than b), the fraction of realisations in which a's final error is
/// the smaller (ties count half; the sets share each realisation, so this is a paired
/// comparison), with its 95 % Wilson interval.
///
/// Beside the Monte Carlo: the trajectory simulated once without any noise, navigated with every
/// set (what the coefficient errors alone do), and the linear error model of
/// nav/error_sensitivity.hpp measured on it at the truth, which predicts each set's final error
/// from its coefficient error and propagates its covariance (judge/coefficient_set.hpp).
///
/// The set named "truth" navigates with the exact simulated coefficients: its spread is the
/// noise floor, the part of every set's error that no coefficient set can remove.
///
/// Alignment and reference follow the trajectory (default_navigation): a static start aligns
/// static (zero-velocity filter), a moored swaying start aligns moored; a trajectory that moves
/// is judged against its simulated DGPS reference (1 Hz), a static one against its start.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "fogcal/io/trajectory_log.hpp"
#include "fogcal/judge/coefficient_set.hpp"
#include "fogcal/nav/error_sensitivity.hpp"
#include "fogcal/nav/navigate.hpp"
#include "fogcal/sim/imu_simulator.hpp"
#include "fogcal/sim/trajectory.hpp"

namespace fogcal::judge {

/// The alignment window of the built-in trajectories, s: the lake run's moored start lasts
/// 600 s; the static bench aligns as long.
inline constexpr double kAlignS = 600.0;
/// The static bench's navigation time, h (the paper's Table 5: 24 h).
inline constexpr double kStaticHours = 24.0;

/// A trajectory by name or file: "static24h" is the bench of sim/trajectory.hpp lengthened to
/// `static_hours` of navigation after the alignment window; "lake" the preset; anything else a
/// segments JSON file. `rate_hz` > 0 overrides the sample rate.
TrajectorySpec judge_trajectory(const std::string& name_or_file, double static_hours = kStaticHours,
                                double rate_hz = 0.0);

/// True when the trajectory never moves (every segment static without oscillation).
bool is_static(const TrajectorySpec& spec);

/// Navigation options for the trajectory: static or moored alignment over kAlignS (shorter
/// trajectories: half their first segment), output every 60 s (static) or 1 s (moving).
nav::NavigateOptions default_navigation(const TrajectorySpec& spec);

struct JudgeOptions {
  TrajectorySpec trajectory = judge_trajectory("static24h");
  Coefficients truth = Coefficients::paper_preset();  ///< the triad's now coefficients
  /// Sensor noise, accelerometer errors and DGPS; `now`, `seed` and `gnss.enabled` are set per
  /// run (DGPS on for trajectories that move).
  ImuSimOptions simulation;
  std::optional<nav::NavigateOptions> navigation;  ///< default: default_navigation
  int runs = 30;
  std::uint64_t seed = 1;
  int threads = 0;            ///< 0 = all cores
  bool include_truth = true;  ///< append the set "truth" (the exact coefficients)

  void validate() const;  ///< OptionError naming the field
};

/// Mean, standard deviation (n - 1) and quantiles of a sample.
struct Distribution {
  double mean = 0.0, std = 0.0, p5 = 0.0, p50 = 0.0, p95 = 0.0;
};
Distribution distribution(const std::vector<double>& values);

/// Quantiles over the realisations of one error component at each output time.
struct Band {
  std::vector<double> p5, p50, p95;
};
struct ErrorBands {
  std::vector<double> t_s;         ///< navigation time (log time)
  std::vector<double> distance_m;  ///< distance travelled along the true track at t_s
  Band north_m, east_m, horizontal_m;
};

struct SetVerdict {
  std::string name;
  std::string source;
  ImuCoefficients coefficients;
  std::string covariance_from;  ///< "covariance", "std", "monte carlo" or "" (none)
  /// Per realisation, in run order.
  std::vector<double> final_m, max_m, final_north_m, final_east_m;
  Distribution final_error_m, max_error_m, final_north, final_east;
  nav::PredictedError predicted;   ///< the linear model with the set's covariance
  nav::NavigateResult noise_free;  ///< the noise-free realisation (coefficient errors alone)
  ErrorBands bands;
  TrajectoryLog track;  ///< realisation 0's navigated trajectory
};

struct PairwiseVerdict {
  std::string a, b;
  double p_a_better = 0.0;             ///< fraction of realisations where a ends closer
  double ci_low = 0.0, ci_high = 0.0;  ///< 95 % Wilson interval
  double median_difference_m = 0.0;    ///< median of final_a - final_b
};

struct JudgeResult {
  std::string trajectory;
  double duration_s = 0.0;  ///< navigation time after alignment
  double rate_hz = 0.0;
  int runs = 0;
  std::uint64_t seed = 0;
  std::string alignment;
  std::string error_reference;  ///< "start position" or "DGPS reference"
  Geodetic origin;
  std::vector<SetVerdict> sets;
  std::vector<PairwiseVerdict> pairwise;  ///< every pair (i < j) in set order
  nav::ErrorSensitivity sensitivity;      ///< at the truth, on the noise-free realisation
  TrajectoryLog reference;                ///< realisation 0's DGPS (moving trajectories)
  TrajectoryLog truth_track;              ///< the true trajectory
  double wall_s = 0.0;

  const SetVerdict* find(const std::string& name) const;
  const PairwiseVerdict* pair(const std::string& a, const std::string& b) const;
};

/// Progress: realisations done of the total.
using JudgeProgress = std::function<void(int done, int total)>;

/// See the file comment. OptionError for bad options, InputError for unusable sets.
JudgeResult judge(const JudgeOptions& options, const std::vector<CoefficientSet>& sets,
                  const JudgeProgress& progress = {});

/// The final horizontal error of every set on the trajectory simulated without noise (the
/// check that a lower sample rate leaves the coefficients' effect unchanged).
std::vector<double> noise_free_final_errors(const TrajectorySpec& trajectory,
                                            const Coefficients& truth,
                                            const std::vector<CoefficientSet>& sets,
                                            const nav::NavigateOptions& navigation);

}  // namespace fogcal::judge
