/// @file
/// Recalibration of the 12 coefficients from one multi-position static data set: the facade
/// every user of the library goes through (the `fogcal recalibrate` command only parses flags
/// into RecalibrationOptions and prints the report). In the shape of Ceres'
/// Solve(options, problem, &summary):
///
///   RecalibrationReport r = recalibrate(data, options);
///   r.brief_report();  r.to_json();  r.termination;  r.warnings;
///
/// It never returns a silent wrong answer. In order, it
///  1. checks the data: consistent positions, determinable (StaticPositions::
///     check_determinable: the outputs pin one ellipsoid) and observable (calib/observability:
///     the Jacobian's rank) for every norm-based method, the attitudes and the latitude for the
///     turntable method — InputError otherwise;
///  2. checks the units: for outputs declared in a physical unit the mean output norm must be
///     the Earth rate in that unit, and the preset's K must imply the outputs' size (mean norm /
///     (K w_ie) within 0.9 .. 1.1) — InputError naming the K the data imply otherwise;
///  3. runs the chosen estimator of the registry (calib/estimator.hpp), once or as a Monte
///     Carlo over swarm seeds (and, optionally, a bootstrap over positions);
///  4. checks the answer: a swarm estimate within 1 % of its box edge, a swarm whose weighted
///     cost exceeds the least-squares solution's on the same data by more than the noise level
///     (chi^2 difference > 9, the number of observable combinations), a least-squares solver
///     that did not converge, a noise model that does not describe the scatter (reduced chi^2
///     outside 0.2 .. 5) — each a warning in the text, the JSON and, with `strict`, the exit
///     code;
///  5. gives the bound (calib/cramer_rao.hpp, at the estimate) and the observability report.
///
/// Exit codes (RecalibrationReport::exit_code): 0 done; 3 done with warnings and `strict`;
/// the CLI uses 1 for an error in the input or the options and 2 for a malformed command line.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "fogcal/calib/cramer_rao.hpp"
#include "fogcal/calib/estimator.hpp"
#include "fogcal/calib/observability.hpp"
#include "fogcal/core/enum_names.hpp"
#include "fogcal/io/static_data.hpp"
#include "fogcal/model/coefficients.hpp"

namespace fogcal::calib {

struct RecalibrationOptions {
  std::string method = "lm";  ///< any name of the estimator registry
  /// Starting point, box centre and held gauge. Default: an ideal triad in the data's unit
  /// (K = the mean output norm / Earth rate for counts, the unit's own K otherwise; no bias,
  /// no misalignment).
  std::optional<Coefficients> preset;
  /// The methods' settings. Defaults for real recalibration: rms indicator, the stated prior's
  /// box, generalised least squares with the paper's sensor noise.
  EstimatorSettings estimators = default_estimators();
  int runs = 1;            ///< > 1: Monte Carlo over swarm seeds (see bootstrap)
  bool bootstrap = false;  ///< with runs > 1: resample the positions per run
  std::uint64_t seed = 1;
  int threads = 0;  ///< Monte Carlo worker threads (0 = all cores)
  /// Swarms: also solve by least squares and warn when the swarm's answer is worse.
  bool compare_with_lm = true;
  double units_tolerance = 0.1;  ///< mean norm / (K w_ie) must lie in 1 +- this
  void validate() const;         ///< OptionError naming the field

  static EstimatorSettings default_estimators();
};

/// How the recalibration ended, the most severe first when several apply.
enum class Termination { converged, not_converged, held_by_box, worse_than_lm, poor_fit };
inline constexpr EnumTable<Termination, 5> kTerminationNames{
    {{Termination::converged, "converged"},
     {Termination::not_converged, "not_converged"},
     {Termination::held_by_box, "held_by_box"},
     {Termination::worse_than_lm, "worse_than_lm"},
     {Termination::poor_fit, "poor_fit"}}};

struct RecalibrationReport {
  std::string method;
  std::string source;
  GyroUnit unit = GyroUnit::counts;
  int positions = 0;
  Coefficients preset;
  bool preset_given = false;
  Coefficients estimate;
  /// Standard deviation per coefficient: the method's own (LM covariance, turntable scatter)
  /// for one run, the spread over the runs of a Monte Carlo; NaN when there is none.
  std::array<double, kNumCoefficients> std_coefficients{};
  /// LM, one run: covariance of the 9 observable combinations.
  std::optional<Eigen::Matrix<double, kNumObservable, kNumObservable>> covariance;
  CramerRaoBound bound;  ///< at the estimate, the same noise model
  ObservabilityReport observability;
  IndicatorKind indicator = IndicatorKind::rms;
  double indicator_preset = 0.0;
  double indicator_estimate = 0.0;
  /// Generalised chi^2 (r^T C^-1 r) at the estimate and at the least-squares solution (NaN
  /// when not computed).
  double chi2 = 0.0;
  double chi2_lm = 0.0;
  int runs = 1;
  bool bootstrap = false;
  double evaluations_per_run = 0.0;
  double wall_s = 0.0;
  /// Swarms: box half-widths and the fraction of runs in which each coefficient was held.
  bool searched_box = false;
  BoxKind box = BoxKind::prior;
  std::array<double, kNumCoefficients> half_widths{};
  std::array<double, kNumCoefficients> at_bound_fraction{};
  std::optional<LeastSquaresResult> lm;
  std::optional<ThreePhaseResult> three_phase;
  std::optional<TurntableResult> turntable;
  Termination termination = Termination::converged;
  std::vector<std::string> warnings;  ///< faults, said plainly (stderr, JSON; --strict: exit 3)
  /// Warnings that are advice, not faults (a pessimistic noise model): stderr and JSON, and
  /// they do not fail --strict.
  std::vector<std::string> advisories;
  std::vector<std::string> notes;  ///< facts worth knowing that are not faults

  /// The result file: method, input, unit, parameters (the 12, a coefficients file other
  /// commands read), std, preset, ppm (K relative to the preset), bound, covariance,
  /// observability, indicator values, termination, warnings, notes, and the run's figures.
  nlohmann::ordered_json to_json() const;
  /// A few lines: the table of coefficients with units, std and bound, the termination and the
  /// notes. Warnings are not part of it: the CLI prints them on stderr (they are in the JSON).
  std::string brief_report() const;
  /// 0, or 3 when `strict` and there are warnings.
  int exit_code(bool strict) const { return strict && !warnings.empty() ? 3 : 0; }
};

/// Progress of a Monte Carlo recalibration: runs done, runs total.
using RecalibrationProgress = std::function<void(int done, int total)>;

/// See the file comment. InputError for data that cannot be recalibrated, OptionError for
/// options out of range.
RecalibrationReport recalibrate(const StaticData& data, const RecalibrationOptions& options,
                                const RecalibrationProgress& progress = {});

/// The ideal triad of the data's unit (see RecalibrationOptions::preset).
Coefficients default_preset(const StaticData& data);
/// K of an ideal triad whose outputs are in `unit` (output per deg/h): 1 for deg/h, 1/3600 for
/// deg/s, pi/(180*3600) for rad/s; NaN for counts (the data must tell).
double unit_scale_factor(GyroUnit unit);
/// A forgotten gyro unit: the warning (naming --gyro-unit) when the scale factor `k_counts`
/// that outputs declared raw counts imply (their mean norm / w_ie, counts per deg/h) lies
/// within 1 % of unit_scale_factor of a physical rate unit (deg/h, deg/s, rad/s), i.e. the
/// outputs look like rates in that unit; nothing otherwise. `calibrate` and `recalibrate` warn
/// with it when the default preset takes K from the data.
std::optional<std::string> physical_rates_as_counts(double k_counts);
/// The units check of step 2 (InputError naming `data.source`).
void check_units(const StaticData& data, const Coefficients& preset, double tolerance);

}  // namespace fogcal::calib
