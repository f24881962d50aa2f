/// @file
/// The noise identification of `fogcal allan`: per sensor axis the Allan-type deviation with
/// its confidence interval (noise/allan.hpp), the 5-term fit with its bootstrap errors
/// (noise/allan_fit.hpp), and their renderings: the JSON report (with the noise model file of
/// noise/noise_model_file.hpp embedded as `noise_model`, so that `--noise` reads it), the
/// per-tau CSV, the text lines and the figure.
///
/// Units: the fit works in the series' unit u (gyro deg/h, or output units for raw counts
/// without coefficients; accelerometer m/s^2). Reported in datasheet units
/// (noise/datasheet.hpp):
///   gyro (deg/h)   arw_deg_rth [deg/sqrt(h)], bias_instability_dph [deg/h],
///                  rrw_dph_rth [(deg/h)/sqrt(h)], quantisation [arcsec],
///                  rate_ramp [(deg/h)/h]
///   gyro (output)  arw_u_rth [u sqrt(h)], bias_instability_u [u], rrw_u_rth [u/sqrt(h)],
///                  quantisation [u s], rate_ramp [u/h]
///   accelerometer  vrw_ug_rthz [ug/sqrt(Hz)], bias_instability_ug [ug], rrw_ug_rts
///                  [ug/sqrt(s)], quantisation [ug s], rate_ramp [ug/s]
/// each with a `_std` sibling (one bootstrap standard error).
///
/// Slope readings: for each kept term, the tau values where it is the largest share of the
/// fitted variance, and the least-squares slope of log adev over log tau measured there,
/// against the term's own slope (-1 Q, -1/2 N, 0 B, +1/2 K, +1 R).
#pragma once

#include <array>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "fogcal/io/allan_input.hpp"
#include "fogcal/noise/allan.hpp"
#include "fogcal/noise/allan_fit.hpp"
#include "fogcal/noise/noise_model_file.hpp"
#include "fogcal/report/allan_static_check.hpp"
#include "fogcal/report/figure.hpp"

namespace fogcal::report {

struct AllanReportOptions {
  noise::AllanOptions allan;
  /// The fit; its seed is the master seed, axis i uses derive_seed(seed, i).
  noise::AllanFitOptions fit;
  StaticCheckOptions static_check;
  /// The fit uses the tau values in [fit_tau_min_s, fit_tau_max_s] only (the curve is
  /// reported whole): to leave out a part the power-law model does not describe (a dither or
  /// vibration hump, a disturbance at long tau).
  double fit_tau_min_s = 0.0;
  double fit_tau_max_s = std::numeric_limits<double>::infinity();

  /// OptionError naming the field.
  void validate() const;
};

/// Where a kept term dominates the fitted variance and the slope measured there.
struct SlopeReading {
  noise::NoiseTerm term = noise::NoiseTerm::white;
  double expected = 0.0;  ///< -1, -1/2, 0, +1/2, +1
  double tau_from_s = 0.0, tau_to_s = 0.0;
  int points = 0;         ///< tau values where it dominates (0: nowhere)
  double measured = 0.0;  ///< least-squares slope over them (NaN for fewer than 2)
};

/// Does the fitted model describe the curve? [choice] Not when, over the fitted points, the
/// median of |ln(adev / model)| exceeds ln 1.5 (the model is off by a factor 1.5 typically), or
/// when a precise point (edf >= 30, sigma known to ~13 %) is more than a factor 2 off the
/// model. (The slope readings are not used: at long tau a few clusters scatter a measured slope
/// by +-0.3.) Such a fit (a curve that is no sum of power laws: a hump, a motion, a
/// fit caught at a degenerate solution) is reported but gives no noise model.
struct FitConsistency {
  bool consistent = true;
  double median_log_error = 0.0;  ///< median |ln(adev / model)| over the fitted points
  std::string note;               ///< why not consistent
};

struct AllanAxisReport {
  AllanAxis axis = AllanAxis::gx;
  noise::AllanCurve curve;  ///< the whole curve
  /// The fit of the points in the options' fit range (its model_adev is on those points).
  noise::AllanFitResult fit;
  double fit_tau_from_s = 0.0, fit_tau_to_s = 0.0;  ///< the fitted points' tau range
  std::vector<double> model_adev;                   ///< fitted sigma at every tau of curve
  std::vector<SlopeReading> slopes;                 ///< one per kept term
  FitConsistency consistency;
};

struct AllanReport {
  std::string input;
  std::string format;
  std::size_t samples = 0;
  double dt_s = 0.0, t_begin_s = 0.0, duration_s = 0.0;
  bool gyro_dph = true;
  bool has_accel = false;
  std::string raw_gyro_unit;
  std::string coefficients;  ///< the coefficients file, empty when none
  AllanReportOptions options;
  StaticCheckResult static_check;
  std::vector<AllanAxisReport> axes;  ///< in axis order
  std::vector<std::string> notes;

  const AllanAxisReport* find(AllanAxis a) const;
};

/// Checks that the input is long enough and static (InputError naming the file, the time where
/// it moves and by how much), then estimates and fits every analysed axis (in parallel; the
/// result does not depend on the thread count). The input's series are released as the axes
/// are done. Progress: the fraction of the axes done.
AllanReport analyse_allan(AllanInput input, const AllanReportOptions& options,
                          const std::function<void(double)>& progress = {});

/// The files `fogcal allan` writes (any may be empty): the JSON report, the per-tau CSV and
/// the figure (F.png or F.svg, with F.csv and F.gp beside it).
struct AllanOutputs {
  std::string json, csv, plot;
  /// Before any work: OptionError for a figure not ending in .png/.svg or two outputs on one
  /// path (the figure's data and script count), InputError for an existing file without
  /// `force` or a figure without gnuplot.
  void check(bool force) const;
  /// Writes them; one "wrote ..." line per output.
  std::string write(const AllanReport& r, bool force) const;
};

/// The noise model of the report (gyro and, when all three were analysed, accelerometer);
/// nullopt with the reason in `why` when it cannot be one: gyro in output units, not all three
/// gyro axes analysed, or a gyro fit that does not describe its curve (FitConsistency). The
/// accelerometer model is left out (with the reason in `why`) when one of its fits fails.
std::optional<noise::ImuNoiseModel> allan_noise_model(const AllanReport& r, std::string* why);

/// The JSON report (docs/noise.md): input, samples, dt_s, duration_s, unit, confidence,
/// edf_formula, static_check, axes.<gx..az>.{tau_s, adev, ci_low, ci_high, edf, fit}, and
/// noise_model (or noise_model_note saying why there is none).
nlohmann::ordered_json allan_json(const AllanReport& r);

/// One row per tau per axis: axis,tau_s,adev,ci_low,ci_high,edf (the series' unit: gyro deg/h
/// or output units, accelerometer m/s^2).
std::string allan_csv(const AllanReport& r);

/// Per axis one line: N, B, K (and Q, R when kept) +- one standard error in datasheet units,
/// and what each kept term's slope says; dropped terms named.
std::string allan_text(const AllanReport& r);
/// What `fogcal allan` prints: the static check, the deviation's settings (`o`), allan_text
/// and the notes.
std::string allan_console(const AllanReport& r, const AllanReportOptions& o);

/// Log-log Allan deviation per sensor (a gyro panel, an accelerometer panel when analysed):
/// the curves with their confidence bands, the fitted terms as slope lines with labels, and
/// the read-off points (N at tau = 1 h for gyros / 1 s for accelerometers on the -1/2 line,
/// B at the minimum).
FigurePage allan_figure(const AllanReport& r);

/// The EDF formula used for `kind`, in words (allan_confidence.hpp).
std::string allan_edf_formula(noise::AllanKind kind);

}  // namespace fogcal::report
