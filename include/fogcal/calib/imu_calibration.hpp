/// @file
/// Calibration of a whole IMU (gyro and accelerometer triads) from one hand-rotated
/// multi-position log, without a turntable (spec/full-imu.md, docs/calibration.md §11): the
/// facade the `fogcal calibrate` command goes through, in the shape of calib/recalibration.hpp:
///
///   ImuCalibrationReport r = calibrate_imu_file(path, options);
///   r.brief_report();  r.to_json();  r.warnings;  r.exit_code(strict);
///
/// In order it
///  1. reads the log (io/imu_samples.hpp) and cuts it into dwells and transitions
///     (io/imu_dwells.hpp) — InputError for an unreadable log or fewer than 3 usable dwells;
///     dwells shorter than --min-dwell are dropped, dwells with a gap split, turns with a gap
///     dropped (warnings; the dropped turns only when the rotation source is used), missing
///     rows reported;
///  2. checks the sources against the data: `vertical` and `rotation` need accelerometers (a log
///     without them calibrates the gyro by the norm only, `--sources norm`, and is refused
///     otherwise, saying so), `rotation` needs the transitions' samples; checks the units (the
///     gyro outputs' mean norm against K w_ie, the accelerometers' against K_a gamma);
///  3. judges what the chosen sources determine (calib/imu_least_squares.hpp: the whitened,
///     prior-scaled Jacobian), holds the rest at the preset and says which and why;
///  4. solves one generalised least squares over both triads (Levenberg-Marquardt) with its
///     covariance;
///  5. gives the information ladder: the Cramér-Rao bound of every coefficient for the source
///     sets norm, norm+vertical and norm+vertical+rotation on the same data, at the estimate;
///  6. checks the answer: convergence, the fit (reduced chi^2 within 0.2 .. 5), and every dwell
///     and transition against its own noise (a residual beyond 5 sigma: a dwell that moved, a
///     transition that lost motion) — warnings, also in the JSON and, with `strict`, the exit
///     code (3);
///  7. reports the dwells' mean temperatures when the log has them, and warns when their span
///     exceeds `temp_span_warn_c` (the coefficients are then a mixture over that range).
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "fogcal/calib/gyro_bias_figures.hpp"
#include "fogcal/calib/imu_least_squares.hpp"
#include "fogcal/calib/recalibration.hpp"
#include "fogcal/io/imu_dwells.hpp"
#include "fogcal/io/imu_samples.hpp"
#include "fogcal/model/imu_coefficients.hpp"

namespace fogcal::calib {

struct ImuCalibrationOptions {
  SourceSet sources;  ///< default: norm, vertical and rotation
  /// Latitude and height of the site; default: the log header's. Required one way or the other.
  std::optional<Geodetic> site;
  /// Starting point and held values. Default: ideal triads in the data's units (gyro K = the
  /// mean dwell norm / w_ie for raw counts, 1 per deg/h otherwise; accelerometer K = 1).
  std::optional<ImuCoefficients> preset;
  ImuSolveOptions solve;          ///< LM, noise models, prior, determination threshold
  DwellExtractionOptions dwells;  ///< the cutting of a log
  ImuSamplesOptions input;        ///< the reading of a file
  double units_tolerance = 0.1;   ///< mean norms within 1 +- this of K w_ie and K_a gamma
  bool ladder = true;             ///< compute the information ladder
  /// Height above the ellipsoid, m, also over the log header's site; default: the site's.
  std::optional<double> height_m;
  /// Measured local gravity, m/s^2; default: normal gravity (WGS84, Somigliana) at the site.
  std::optional<double> gravity_mps2;
  /// When the data cannot determine every parameter the sources must (required_parameters):
  /// false refuses (InputError naming what is missing), true estimates what they determine,
  /// holds the rest at the preset and warns.
  bool partial = false;
  /// Hours after the experiment at which the gyro bias' wander is predicted (GyroBiasFigures).
  double horizon_h = 24.0;
  /// A wider span of the dwells' mean temperatures, deg C, warns that the coefficients are a
  /// mixture over that range (fogcal does not model temperature terms).
  double temp_span_warn_c = 2.0;
  void validate() const;  ///< OptionError naming the field
};

struct DwellDiagnostics {
  std::string label;
  double start_s = 0.0, dwell_s = 0.0;
  Eigen::Vector3d up = Eigen::Vector3d::Zero();  ///< measured vertical, body frame
  double accel_norm_ug = 0.0;                    ///< |f| - gamma at the estimate, ug
  double norm_dph = 0.0;                         ///< |w| - w_ie, deg/h
  double vertical_dph = 0.0;                     ///< w . u - w_ie sin L, deg/h
  double accel_norm_sigma = 0.0;  ///< its standard deviation under the noise model, ug
  std::optional<double> temp_c;   ///< mean temperature, deg C, when the log has one
};

struct TransitionDiagnostics {
  std::string from, to;
  double start_s = 0.0, duration_s = 0.0;
  double angle_deg = 0.0;                          ///< measured turn angle
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();  ///< its axis, body frame of `from`
  double tilt_arcsec = 0.0;   ///< |carried - measured vertical| at the estimate
  double sigma_arcsec = 0.0;  ///< its expected size under the noise model (rms of both parts)
};

struct ImuCalibrationReport {
  std::string source;
  std::string format;
  GyroUnit unit = GyroUnit::counts;
  bool has_accel = true;
  SourceSet sources;
  Geodetic site;
  double gravity_mps2 = 0.0;
  std::string gravity_source;  ///< "normal gravity (WGS84) at the site" or "measured (--gravity)"
  int dwells_count = 0;
  int transitions_count = 0;
  ImuCoefficients preset;
  bool preset_given = false;
  ImuCoefficients estimate;
  CoefficientSpread std;            ///< (J^T C^-1 J)^-1 at the solution; NaN: held
  SourceSetAnalysis observability;  ///< of the sources used, at the preset
  /// norm, norm+vertical, all three at the estimate, each for the parameter set
  /// `ladder_parameters` (what the richest set determines): `estimated` of a rung = determined.
  std::vector<SourceSetAnalysis> ladder;
  ImuParameterFlags ladder_parameters{};
  /// Footnote of the ladder: the parameter set and what each rung leaves undetermined.
  std::string ladder_footnote() const;
  ImuSolution solution;
  /// The gyro biases against a constant, against the experiment's average, and their wander
  /// after it (calib/gyro_bias_figures.hpp); empty when the biases are not estimated.
  std::optional<GyroBiasFigures> gyro_bias;
  std::vector<DwellDiagnostics> dwells;
  /// Lowest and highest mean dwell temperature, deg C, when every dwell has one.
  std::optional<std::pair<double, double>> temp_range_c;
  std::vector<TransitionDiagnostics> transitions;
  Termination termination = Termination::converged;
  /// Required parameters (required_parameters) the data did not determine, held at the preset
  /// under `partial` (without it the calibration is refused).
  std::vector<std::string> undetermined;
  bool partial = false;
  std::vector<std::string> warnings;    ///< faults: stderr and JSON; --strict: exit 3
  std::vector<std::string> advisories;  ///< advice, not faults: stderr and JSON, not --strict
  std::vector<std::string> notes;
  double wall_s = 0.0;

  /// gyro, accel (canonical keys), std {gyro, accel}, observable, sources, crlb, dwells,
  /// transitions, wall_s, and the run's details (input, site, preset, lm, termination,
  /// warnings, notes, units).
  nlohmann::ordered_json to_json() const;
  /// Markdown: the coefficients with std and bound, the information ladder, the termination
  /// and the notes. Warnings are not part of it: the CLI prints them on stderr (and the JSON
  /// holds them).
  std::string brief_report() const;
  /// The information ladder alone (markdown table; also part of brief_report).
  std::string ladder_table() const;
  int exit_code(bool strict) const { return strict && !warnings.empty() ? 3 : 0; }
};

/// Progress, 0..1.
using CalibrationProgress = std::function<void(double fraction)>;

/// Calibrates from dwells and transitions already cut (simulated means, a log cut elsewhere).
ImuCalibrationReport calibrate_imu(const ImuDwellData& data, const ImuCalibrationOptions& options,
                                   const CalibrationProgress& progress = {});
/// Reads, cuts and calibrates a log file.
ImuCalibrationReport calibrate_imu_file(const std::filesystem::path& path,
                                        const ImuCalibrationOptions& options,
                                        const CalibrationProgress& progress = {});

/// The parameters of z a calibration with sources `s` must determine (whatever the schedule,
/// a good multi-position log does): the gyro's K, w0 and Egij+Egji always; with the vertical or
/// rotation source also the antisymmetric Egij-Egji; with accelerometers their K and a_0, and
/// with the vertical or rotation source their misalignments. Never the quadratic K2 (held when
/// the data do not separate them from the biases) nor what `s` cannot see by construction (the
/// triad's rotation under the norm alone).
ImuParameterFlags required_parameters(const SourceSet& s, bool has_accel);

/// The ideal triads of the data's units (see ImuCalibrationOptions::preset).
ImuCoefficients default_imu_preset(const ImuDwellData& data);

/// A coefficient's value in the unit the tables print it in, and that unit: scale factors as
/// ppm of `reference`, gyro biases in deg/h, misalignments in arcsec, accelerometer biases in
/// ug, K2 in ug/g^2. `index` < 12: gyro (canonical), else 12 + accelerometer index.
double display_value(int index, double value, double reference);
std::string_view display_unit(int index);

}  // namespace fogcal::calib
