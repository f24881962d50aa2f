#include "fogcal/report/allan_report.hpp"

#include <atomic>
#include <mutex>
#include <set>

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include "fogcal/core/error.hpp"
#include "fogcal/core/numbers.hpp"
#include "fogcal/core/output_file.hpp"
#include "fogcal/core/seed.hpp"
#include "fogcal/noise/datasheet.hpp"

namespace fogcal::report {

namespace {

using nlohmann::ordered_json;
using noise::NoiseTerm;
constexpr int kTerms = noise::kNumNoiseTerms;

// --- Units -------------------------------------------------------------------------------

// One reported coefficient: JSON key, unit (ASCII for JSON, UTF-8 for text and plots) and the
// factor from NoiseTerms units (u, s) to it.
struct TermUnit {
  const char* key;
  const char* unit;
  const char* unit_text;
  double scale;
};

struct SensorUnits {
  std::array<TermUnit, kTerms> term;  // Q, N, B, K, R
  const char* series_unit;            // of tau_s/adev arrays (JSON, CSV)
  const char* display_unit;           // of the plot's y axis
  double display_scale;               // series unit -> display unit
  double white_readoff_tau_s;         // where sigma on the -1/2 line equals N in its unit
  double walk_readoff_tau_s;          // where sigma on the +1/2 line equals K in its unit
};

const SensorUnits kGyroDph{{{{"quantisation", "arcsec", "arcsec", 1.0},
                             {"arw_deg_rth", "deg/sqrt(h)", "deg/√h", 1.0 / 60.0},
                             {"bias_instability_dph", "deg/h", "deg/h", 1.0},
                             {"rrw_dph_rth", "(deg/h)/sqrt(h)", "(deg/h)/√h", 60.0},
                             {"rate_ramp", "(deg/h)/h", "(deg/h)/h", 3600.0}}},
                           "deg/h",
                           "deg/h",
                           1.0,
                           3600.0,
                           3.0 * 3600.0};
const SensorUnits kGyroOutput{{{{"quantisation", "u*s", "u·s", 1.0},
                                {"arw_u_rth", "u*sqrt(h)", "u·√h", 1.0 / 60.0},
                                {"bias_instability_u", "u", "u", 1.0},
                                {"rrw_u_rth", "u/sqrt(h)", "u/√h", 60.0},
                                {"rate_ramp", "u/h", "u/h", 3600.0}}},
                              "output units",
                              "output units",
                              1.0,
                              3600.0,
                              3.0 * 3600.0};
const SensorUnits kAccel{
    {{{"quantisation", "ug*s", "µg·s", 1.0 / noise::datasheet::kMicroG},
      {"vrw_ug_rthz", "ug/sqrt(Hz)", "µg/√Hz", 1.0 / noise::datasheet::kMicroG},
      {"bias_instability_ug", "ug", "µg", 1.0 / noise::datasheet::kMicroG},
      {"rrw_ug_rts", "ug/sqrt(s)", "µg/√s", 1.0 / noise::datasheet::kMicroG},
      {"rate_ramp", "ug/s", "µg/s", 1.0 / noise::datasheet::kMicroG}}},
    "m/s^2",
    "µg",
    1.0 / noise::datasheet::kMicroG,
    1.0,
    3.0};

const SensorUnits& units_of(const AllanReport& r, AllanAxis a) {
  if (!is_gyro(a)) return kAccel;
  return r.gyro_dph ? kGyroDph : kGyroOutput;
}

constexpr std::array<const char*, kTerms> kSymbol = {"Q", "N", "B", "K", "R"};
constexpr std::array<double, kTerms> kSlope = {-1.0, -0.5, 0.0, 0.5, 1.0};
constexpr std::array<const char*, kTerms> kSlopeText = {"−1", "−1/2", "0", "+1/2", "+1"};
constexpr std::array<const char*, kTerms> kGyroMeaning = {
    "angle quantisation", "angle random walk", "bias instability", "rate random walk", "rate ramp"};
constexpr std::array<const char*, kTerms> kAccelMeaning = {
    "velocity quantisation", "velocity random walk", "bias instability", "acceleration random walk",
    "acceleration ramp"};

const char* meaning(AllanAxis a, int k) {
  return (is_gyro(a) ? kGyroMeaning : kAccelMeaning)[static_cast<std::size_t>(k)];
}

double term_value(const noise::NoiseTerms& t, int k) {
  const double v[kTerms] = {t.quantisation, t.white, t.flicker, t.random_walk, t.ramp};
  return v[k];
}

double json_number(double v) {
  return std::isfinite(v) ? v : kNaN;  // nlohmann writes NaN as null
}

// --- Slopes ------------------------------------------------------------------------------

double lsq_slope(const noise::AllanCurve& c, const std::vector<std::size_t>& idx) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (const std::size_t i : idx) {
    if (!(c.adev[i] > 0.0)) continue;
    const double x = std::log10(c.tau_s[i]), y = std::log10(c.adev[i]);
    sx += x, sy += y, sxx += x * x, sxy += x * y, ++n;
  }
  const double den = n * sxx - sx * sx;
  return (n >= 2 && den > 0.0) ? (n * sxy - sx * sy) / den : kNaN;
}

std::vector<SlopeReading> slope_readings(const noise::AllanCurve& c,
                                         const noise::AllanFitResult& f) {
  std::vector<SlopeReading> out;
  for (int k = 0; k < kTerms; ++k) {
    if (!f.term[static_cast<std::size_t>(k)].included) continue;
    SlopeReading s;
    s.term = static_cast<NoiseTerm>(k);
    s.expected = kSlope[static_cast<std::size_t>(k)];
    std::vector<std::size_t> idx;
    for (std::size_t i = 0; i < c.size(); ++i) {
      int best = -1;
      double best_v = 0.0;
      for (int q = 0; q < kTerms; ++q) {
        const double v = std::pow(term_value(f.terms, q), 2) *
                         noise::allan_basis(static_cast<NoiseTerm>(q), c.tau_s[i]);
        if (v > best_v) best_v = v, best = q;
      }
      if (best == k) idx.push_back(i);
    }
    s.points = static_cast<int>(idx.size());
    s.measured = lsq_slope(c, idx);
    if (!idx.empty()) {
      s.tau_from_s = c.tau_s[idx.front()];
      s.tau_to_s = c.tau_s[idx.back()];
    }
    out.push_back(s);
  }
  return out;
}

std::string slope_says(const SlopeReading& s, AllanAxis a) {
  const int k = static_cast<int>(s.term);
  if (s.points == 0) {
    return fmt::format("slope {}: {}, never the largest term",
                       kSlopeText[static_cast<std::size_t>(k)], meaning(a, k));
  }
  if (!std::isfinite(s.measured)) {
    return fmt::format("slope {}: {} at tau = {:.3g} s", kSlopeText[static_cast<std::size_t>(k)],
                       meaning(a, k), s.tau_from_s);
  }
  return fmt::format("slope {}: {}, measured {:+.2f} over tau {:.3g}-{:.3g} s",
                     kSlopeText[static_cast<std::size_t>(k)], meaning(a, k), s.measured,
                     s.tau_from_s, s.tau_to_s);
}

// The points of c with tau in [lo, hi].
noise::AllanCurve sub_curve(const noise::AllanCurve& c, double lo, double hi) {
  noise::AllanCurve s = c;
  s.m.clear(), s.tau_s.clear(), s.adev.clear(), s.ci_low.clear(), s.ci_high.clear();
  s.edf.clear(), s.alpha.clear(), s.stride.clear();
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (c.tau_s[i] < lo * (1 - 1e-9) || c.tau_s[i] > hi * (1 + 1e-9)) continue;
    s.m.push_back(c.m[i]);
    s.tau_s.push_back(c.tau_s[i]);
    s.adev.push_back(c.adev[i]);
    s.ci_low.push_back(c.ci_low[i]);
    s.ci_high.push_back(c.ci_high[i]);
    s.edf.push_back(c.edf[i]);
    if (i < c.alpha.size()) s.alpha.push_back(c.alpha[i]);
    if (i < c.stride.size()) s.stride.push_back(c.stride[i]);
  }
  return s;
}

double model_sigma(const noise::NoiseTerms& t, double tau) {
  return std::sqrt(noise::allan_variance(t, tau));
}

FitConsistency consistency_of(const noise::AllanCurve& fitted, const noise::AllanFitResult& f) {
  FitConsistency c;
  std::vector<double> err;
  for (std::size_t i = 0; i < fitted.size(); ++i) {
    const double m = model_sigma(f.terms, fitted.tau_s[i]);
    if (fitted.adev[i] > 0.0 && m > 0.0) err.push_back(std::abs(std::log(fitted.adev[i] / m)));
  }
  if (!err.empty()) {
    auto mid = err.begin() + static_cast<std::ptrdiff_t>(err.size() / 2);
    std::nth_element(err.begin(), mid, err.end());
    c.median_log_error = *mid;
  }
  if (err.empty() || c.median_log_error > std::log(1.5)) {
    c.consistent = false;
    c.note = fmt::format(
        "the fitted model is off the curve by a median factor {:.3g} over the fitted points",
        std::exp(c.median_log_error));
    return c;
  }
  // A precise point (edf >= 30: sigma known to ~13 %) more than a factor 2 off the model.
  for (std::size_t i = 0; i < fitted.size(); ++i) {
    const double m = model_sigma(f.terms, fitted.tau_s[i]);
    if (!(fitted.edf[i] >= 30.0) || !(fitted.adev[i] > 0.0) || !(m > 0.0)) continue;
    const double factor = std::exp(std::abs(std::log(fitted.adev[i] / m)));
    if (factor > 2.0) {
      c.consistent = false;
      c.note = fmt::format(
          "at tau = {:.3g} s (edf {:.0f}) the curve is {:.3g} and the model {:.3g}, a factor "
          "{:.3g} apart: the curve is not this sum of power laws there",
          fitted.tau_s[i], fitted.edf[i], fitted.adev[i], m, factor);
      return c;
    }
  }
  return c;
}

// --- Text helpers ------------------------------------------------------------------------

std::string sensor_name(AllanAxis a) {
  return is_gyro(a) ? "gyro" : "accelerometer";
}

}  // namespace

// --- Options, analysis -------------------------------------------------------------------

void AllanReportOptions::validate() const {
  allan.validate();
  fit.validate();
  static_check.validate();
  if (std::isnan(fit_tau_min_s) || std::isnan(fit_tau_max_s) || fit_tau_min_s < 0.0 ||
      !(fit_tau_max_s > fit_tau_min_s)) {
    throw_option_error("report.fit_tau_min_s", fmt::format("the fit range [{}, {}] s is empty",
                                                           fit_tau_min_s, fit_tau_max_s));
  }
}

const AllanAxisReport* AllanReport::find(AllanAxis a) const {
  for (const auto& x : axes) {
    if (x.axis == a) return &x;
  }
  return nullptr;
}

AllanReport analyse_allan(AllanInput in, const AllanReportOptions& o,
                          const std::function<void(double)>& progress) {
  o.validate();
  AllanReport r;
  r.input = in.source;
  r.format = in.format;
  r.samples = in.samples;
  r.dt_s = in.dt_s;
  r.t_begin_s = in.t_begin_s;
  r.duration_s = in.duration_s;
  r.gyro_dph = in.gyro_dph;
  r.has_accel = in.has_accel;
  r.raw_gyro_unit = in.raw_gyro_unit;
  r.coefficients = in.compensated ? in.coefficients_source : std::string();
  r.options = o;
  r.notes = in.notes;
  r.static_check = check_static(in, o.static_check);
  if (!r.static_check.is_static()) {
    throw_input_error(
        in.source, 0,
        fmt::format("the log is not static: it {}. The Allan deviation of a moving log measures "
                    "the motion, not the sensor noise; analyse a static part with --start/--end "
                    "or other axes with --axes (or raise --static-threshold if the departures "
                    "are sensor drift)",
                    r.static_check.summary()));
  }
  std::vector<AllanAxis> todo;
  for (int a = 0; a < kAllanAxes; ++a) {
    const auto ai = static_cast<std::size_t>(a);
    if (in.analysed[ai]) {
      todo.push_back(static_cast<AllanAxis>(a));
    } else {
      std::vector<double>().swap(in.rate[ai]);  // read for the static check only
    }
  }
  r.axes.resize(todo.size());
  std::atomic<int> done{0};
  std::mutex progress_mutex;
  tbb::parallel_for(std::size_t{0}, todo.size(), [&](std::size_t i) {
    const AllanAxis axis = todo[i];
    const auto ai = static_cast<std::size_t>(axis);
    AllanAxisReport& ar = r.axes[i];
    ar.axis = axis;
    noise::AllanFitOptions fo = o.fit;
    fo.seed = derive_seed(o.fit.seed, ai);
    try {
      ar.curve = noise::allan_deviation(in.rate[ai], in.dt_s, o.allan);
      std::vector<double>().swap(in.rate[ai]);
      const noise::AllanCurve fitted = sub_curve(ar.curve, o.fit_tau_min_s, o.fit_tau_max_s);
      if (fitted.size() < 3) {  // the catch below names the file and the axis
        throw InputError(
            fmt::format("{} of the {} tau values ({:.3g}-{:.3g} s) lie in the fit range "
                        "[{:.3g}, {:.3g}] s (--fit-tau-min/--fit-tau-max); at least 3 are needed",
                        fitted.size(), ar.curve.size(), ar.curve.tau_s.front(),
                        ar.curve.tau_s.back(), o.fit_tau_min_s, o.fit_tau_max_s));
      }
      ar.fit = noise::fit_allan_curve(fitted, fo);
      ar.fit_tau_from_s = fitted.tau_s.front();
      ar.fit_tau_to_s = fitted.tau_s.back();
      ar.slopes = slope_readings(fitted, ar.fit);
      ar.consistency = consistency_of(fitted, ar.fit);
    } catch (const InputError& e) {
      throw_input_error(in.source, 0, fmt::format("axis {}: {}", to_string(axis), e.what()));
    }
    ar.model_adev.resize(ar.curve.size());
    for (std::size_t k = 0; k < ar.curve.size(); ++k) {
      ar.model_adev[k] = model_sigma(ar.fit.terms, ar.curve.tau_s[k]);
    }
    const int d = ++done;
    if (progress) {
      const std::lock_guard<std::mutex> lock(progress_mutex);
      progress(static_cast<double>(d) / static_cast<double>(todo.size()));
    }
  });
  return r;
}

std::optional<noise::ImuNoiseModel> allan_noise_model(const AllanReport& r, std::string* why) {
  auto fail = [&](std::string text) -> std::optional<noise::ImuNoiseModel> {
    if (why) *why = std::move(text);
    return std::nullopt;
  };
  if (why) why->clear();
  if (!r.gyro_dph) {
    return fail(
        "the gyro noise is in output units (raw counts without --coefficients); a noise model "
        "file is in deg/h: rerun fogcal allan with --coefficients C.json");
  }
  noise::ImuNoiseModel m;
  for (int a = 0; a < 3; ++a) {
    const AllanAxisReport* x = r.find(static_cast<AllanAxis>(a));
    if (!x) {
      return fail(fmt::format(
          "only some gyro axes were analysed (--axes); a noise model needs gx, gy and gz"));
    }
    if (!x->consistency.consistent) {
      return fail(
          fmt::format("the fit of {} does not describe its curve ({}); restrict the fit "
                      "range (--fit-tau-min/--fit-tau-max) to where it does",
                      to_string(x->axis), x->consistency.note));
    }
    m.gyro[static_cast<std::size_t>(a)] = x->fit.terms;
  }
  std::array<noise::NoiseTerms, 3> acc;
  bool all_accel = true;
  for (int a = 3; a < kAllanAxes; ++a) {
    const AllanAxisReport* x = r.find(static_cast<AllanAxis>(a));
    if (!x || !x->consistency.consistent) {
      if (x && why) {
        *why = fmt::format("no accelerometer model: the fit of {} does not describe its curve",
                           to_string(x->axis));
      }
      all_accel = false;
      break;
    }
    acc[static_cast<std::size_t>(a - 3)] = x->fit.terms;
  }
  if (why && all_accel) why->clear();
  if (all_accel) m.accel = acc;
  m.flicker = r.options.fit.flicker;
  return m;
}

// --- JSON --------------------------------------------------------------------------------

std::string allan_edf_formula(noise::AllanKind kind) {
  const std::string interval =
      "; interval (SP 1065 eq. 45): sigma^2 nu / chi^2_{(1+p)/2}(nu) .. sigma^2 nu / "
      "chi^2_{(1-p)/2}(nu); the noise type at each tau from the local log-log slope (nearest of "
      "-1 white PM, -1/2 white FM, 0 flicker FM, +1/2 random-walk FM), the EDF then made "
      "non-increasing in tau";
  switch (kind) {
    case noise::AllanKind::overlapping:
      return "NIST SP 1065 Table 5 (Howe, Allan & Barnes 1981), fully overlapping Allan "
             "variance, N = samples + 1, m = cluster size: white FM edf = [3(N-1)/(2m) - "
             "2(N-2)/N] 4m^2/(4m^2+5); flicker FM 5N^2/(4m(N+3m)); random-walk FM "
             "(N-2)/(m(N-3)^2) [(N-1)^2 - 3m(N-1) + 4m^2]; white PM (N+1)(N-2m)/(2(N-m))" +
             interval;
    case noise::AllanKind::modified:
      return "NIST SP 1065 Table 5 EDF of the overlapping Allan variance used as an "
             "approximation for the modified Allan variance (Greenhall's EDF algorithm is not "
             "implemented)" +
             interval;
    case noise::AllanKind::total:
      return "NIST SP 1065 Table 7, total variance: edf = b N/m - c, (b, c) = (1.50, 0) white "
             "FM, (1.17, 0.22) flicker FM, (0.93, 0.36) random-walk FM; Table 5 for white PM" +
             interval;
  }
  return "";
}

nlohmann::ordered_json allan_json(const AllanReport& r) {
  ordered_json j;
  j["tool"] = "fogcal allan";
  j["input"] = r.input;
  j["format"] = r.format;
  j["coefficients"] = r.coefficients.empty() ? ordered_json(nullptr) : ordered_json(r.coefficients);
  j["samples"] = r.samples;
  j["dt_s"] = r.dt_s;
  j["duration_s"] = r.duration_s;
  j["t_begin_s"] = r.t_begin_s;
  j["unit"] = {{"gyro", r.gyro_dph ? "deg/h" : "output units"},
               {"accel", "m/s^2"},
               {"raw_gyro", r.raw_gyro_unit}};
  j["kind"] = std::string(noise::to_string(r.options.allan.kind));
  j["overlap"] = r.options.allan.overlap == noise::AllanOverlap::fast ? "fast" : "full";
  j["per_decade"] = r.options.allan.per_decade;
  j["min_cluster"] = r.options.allan.min_cluster;
  j["confidence"] = r.options.allan.confidence;
  j["edf_formula"] = allan_edf_formula(r.options.allan.kind);
  {
    const StaticCheckResult& s = r.static_check;
    ordered_json sc;
    sc["static"] = s.is_static();
    sc["window_s"] = s.window_s;
    sc["windows"] = s.windows;
    sc["threshold_sigma"] = r.options.static_check.threshold_sigma;
    sc["unit"] = s.unit;
    ordered_json axes = ordered_json::object();
    for (std::size_t a = 0; a < 3; ++a) {
      if (!s.checked[a]) continue;
      axes[std::string(to_string(static_cast<AllanAxis>(a)))] = {
          {"median", s.median[a]}, {"spread", s.spread[a]}, {"threshold", s.threshold[a]}};
    }
    sc["axes"] = axes;
    sc["summary"] = s.summary();
    j["static_check"] = sc;
  }
  j["fit_options"] = {{"bootstrap_replicates", r.options.fit.bootstrap_replicates},
                      {"seed", r.options.fit.seed},
                      {"significance", r.options.fit.significance},
                      {"min_share", r.options.fit.min_share},
                      {"bias_correction", r.options.fit.bias_correction}};
  j["notes"] = r.notes;
  ordered_json axes = ordered_json::object();
  for (const AllanAxisReport& x : r.axes) {
    const SensorUnits& u = units_of(r, x.axis);
    const noise::AllanCurve& c = x.curve;
    const noise::AllanFitResult& f = x.fit;
    ordered_json ja;
    ja["sensor"] = sensor_name(x.axis);
    ja["unit"] = u.series_unit;
    ja["tau_s"] = c.tau_s;
    ja["adev"] = c.adev;
    ja["ci_low"] = c.ci_low;
    ja["ci_high"] = c.ci_high;
    ja["edf"] = c.edf;
    ja["m"] = c.m;
    ordered_json jf;
    for (int k : {1, 2, 3, 0, 4}) {  // N, B, K, Q, R
      const auto ki = static_cast<std::size_t>(k);
      const noise::FittedTerm& t = f.term[ki];
      jf[u.term[ki].key] = json_number(t.value * u.term[ki].scale);
      jf[std::string(u.term[ki].key) + "_std"] =
          t.included ? json_number(t.std * u.term[ki].scale) : 0.0;
    }
    ordered_json units = ordered_json::object();
    for (int k : {1, 2, 3, 0, 4}) {
      units[u.term[static_cast<std::size_t>(k)].key] = u.term[static_cast<std::size_t>(k)].unit;
    }
    jf["units"] = units;
    ordered_json terms = ordered_json::array(), dropped = ordered_json::array();
    for (int k = 0; k < kTerms; ++k) {
      const auto ki = static_cast<std::size_t>(k);
      const noise::FittedTerm& t = f.term[ki];
      ordered_json jt;
      jt["term"] = kSymbol[ki];
      jt["name"] = meaning(x.axis, k);
      jt["key"] = u.term[ki].key;
      jt["slope"] = kSlope[ki];
      jt["included"] = t.included;
      jt["value"] = json_number(t.value * u.term[ki].scale);
      jt["std"] = json_number(t.std * u.term[ki].scale);
      jt["value_before_bias_correction"] = json_number(t.uncorrected * u.term[ki].scale);
      jt["note"] = t.note;
      terms.push_back(jt);
      if (!t.included)
        dropped.push_back({{"term", kSymbol[ki]}, {"key", u.term[ki].key}, {"reason", t.note}});
    }
    jf["terms"] = terms;
    jf["dropped"] = dropped;
    jf["read_offs"] = {
        {"method",
         "IEEE 952 C.1 from the curve: N = sigma sqrt(tau) where the local slope is nearest -1/2; "
         "B = min sigma / 0.664; K = sigma sqrt(3/tau) beyond the minimum where the slope is "
         "nearest +1/2 (null when no slope is within 0.15)"},
        {u.term[1].key, json_number(f.read_offs.white * u.term[1].scale)},
        {std::string(u.term[1].key) + "_tau_s", json_number(f.read_offs.white_tau_s)},
        {u.term[2].key, json_number(f.read_offs.flicker * u.term[2].scale)},
        {std::string(u.term[2].key) + "_tau_s", json_number(f.read_offs.flicker_tau_s)},
        {u.term[3].key, json_number(f.read_offs.random_walk * u.term[3].scale)},
        {std::string(u.term[3].key) + "_tau_s", json_number(f.read_offs.random_walk_tau_s)}};
    ordered_json slopes = ordered_json::array();
    for (const SlopeReading& s : x.slopes) {
      slopes.push_back({{"term", kSymbol[static_cast<std::size_t>(s.term)]},
                        {"expected_slope", s.expected},
                        {"measured_slope", json_number(s.measured)},
                        {"tau_from_s", s.tau_from_s},
                        {"tau_to_s", s.tau_to_s},
                        {"points", s.points},
                        {"says", slope_says(s, x.axis)}});
    }
    jf["slope_readings"] = slopes;
    jf["model_adev"] = x.model_adev;
    jf["fit_tau_range_s"] = {x.fit_tau_from_s, x.fit_tau_to_s};
    jf["consistent"] = x.consistency.consistent;
    jf["median_log_error"] = x.consistency.median_log_error;
    if (!x.consistency.consistent) jf["consistency_note"] = x.consistency.note;
    jf["points"] = f.points;
    jf["chi2"] = json_number(f.chi2);
    jf["bootstrap_replicates"] = f.bootstrap_replicates;
    jf["bootstrap_dt_s"] = f.bootstrap_dt_s;
    jf["seed"] = derive_seed(r.options.fit.seed, static_cast<std::uint64_t>(x.axis));
    ja["fit"] = jf;
    axes[std::string(to_string(x.axis))] = ja;
  }
  j["axes"] = axes;
  std::string why;
  if (const auto m = allan_noise_model(r, &why)) {
    j["noise_model"] = noise::to_json(*m);
    if (!why.empty()) j["noise_model_note"] = why;
  } else {
    j["noise_model_note"] = "no noise_model: " + why;
  }
  return j;
}

// --- CSV, text ---------------------------------------------------------------------------

std::string allan_csv(const AllanReport& r) {
  std::string s = "axis,tau_s,adev,ci_low,ci_high,edf\n";
  for (const AllanAxisReport& x : r.axes) {
    const noise::AllanCurve& c = x.curve;
    for (std::size_t i = 0; i < c.size(); ++i) {
      fmt::format_to(std::back_inserter(s), "{},{:.10g},{:.10g},{:.10g},{:.10g},{:.6g}\n",
                     to_string(x.axis), c.tau_s[i], c.adev[i], c.ci_low[i], c.ci_high[i], c.edf[i]);
    }
  }
  return s;
}

std::string allan_console(const AllanReport& r, const AllanReportOptions& o) {
  std::string s = fmt::format(
      "{}\n{} deviation, {:.1f} % intervals, {} bootstrap replicates, seed {}:\n{}",
      r.static_check.summary(), noise::to_string(o.allan.kind), 100.0 * o.allan.confidence,
      o.fit.bootstrap_replicates, o.fit.seed, allan_text(r));
  for (const std::string& n : r.notes) s += fmt::format("note: {}\n", n);
  return s;
}

std::string allan_text(const AllanReport& r) {
  std::string s;
  for (const AllanAxisReport& x : r.axes) {
    const SensorUnits& u = units_of(r, x.axis);
    std::string line = fmt::format("{}:", to_string(x.axis));
    std::string dropped;
    for (int k : {1, 2, 3, 0, 4}) {
      const auto ki = static_cast<std::size_t>(k);
      const noise::FittedTerm& t = x.fit.term[ki];
      if (!t.included) {
        if (k == 1 || k == 2 || k == 3) dropped += fmt::format(" {}", kSymbol[ki]);
        continue;
      }
      std::string says;
      for (const SlopeReading& sr : x.slopes) {
        if (static_cast<int>(sr.term) == k) says = slope_says(sr, x.axis);
      }
      line += fmt::format("  {} = {:.4g} ± {:.2g} {} [{}]", kSymbol[ki], t.value * u.term[ki].scale,
                          t.std * u.term[ki].scale, u.term[ki].unit_text, says);
    }
    if (!dropped.empty()) line += fmt::format("  (dropped:{})", dropped);
    if (!x.consistency.consistent) {
      line += fmt::format("  -- NOT A FIT OF THIS CURVE: {}", x.consistency.note);
    }
    s += line + "\n";
  }
  return s;
}

// --- Figure ------------------------------------------------------------------------------

FigurePage allan_figure(const AllanReport& r) {
  FigurePage page;
  static constexpr std::array<int, 3> kAxisColour = {5, 6, 3};  // blue, vermillion, green
  static constexpr std::array<int, kTerms> kDash = {4, 2, 3, 4, 5};
  for (const bool gyro : {true, false}) {
    std::vector<const AllanAxisReport*> axes;
    for (const auto& x : r.axes) {
      if (is_gyro(x.axis) == gyro) axes.push_back(&x);
    }
    if (axes.empty()) continue;
    const SensorUnits& u = units_of(r, axes.front()->axis);
    Figure f;
    f.title = fmt::format(
        "{} Allan deviation ({}{}), {} — {} % bands", gyro ? "Gyro" : "Accelerometer",
        noise::to_string(r.options.allan.kind),
        r.options.allan.kind == noise::AllanKind::overlapping
            ? (r.options.allan.overlap == noise::AllanOverlap::fast ? ", fast" : ", full")
            : "",
        gnuplot_literal(std::filesystem::path(r.input).filename().string()),
        fmt::format("{:.1f}", 100.0 * r.options.allan.confidence));
    f.xlabel = "τ (s)";
    f.ylabel = fmt::format("σ(τ) ({})", u.display_unit);
    f.log_x = f.log_y = true;
    f.key = "bottom left";
    f.width_px = 1000;
    f.height_px = 650;
    double y_lo = std::numeric_limits<double>::infinity(), y_hi = 0.0;
    double x_lo = std::numeric_limits<double>::infinity(), x_hi = 0.0;
    auto include = [&](double x, double y) {
      if (!(x > 0.0) || !(y > 0.0) || !std::isfinite(x) || !std::isfinite(y)) return;
      x_lo = std::min(x_lo, x), x_hi = std::max(x_hi, x);
      y_lo = std::min(y_lo, y), y_hi = std::max(y_hi, y);
    };
    std::array<bool, kTerms> term_labelled{};
    for (std::size_t ia = 0; ia < axes.size(); ++ia) {
      const AllanAxisReport& x = *axes[ia];
      const noise::AllanCurve& c = x.curve;
      const std::string name(to_string(x.axis));
      const std::string colour(
          kOkabeIto[static_cast<std::size_t>(kAxisColour[static_cast<std::size_t>(x.axis) % 3])]);
      const double ds = u.display_scale;
      Series band;
      band.name = name + " interval";
      band.color = colour;
      band.in_key = false;
      band.fill_opacity = 0.2;
      Series curve;
      curve.name = name;
      curve.style = "linespoints";
      curve.color = colour;
      curve.point_type = 7;
      curve.point_size = 0.5;
      for (std::size_t i = 0; i < c.size(); ++i) {
        if (!(c.adev[i] > 0.0)) continue;
        band.x.push_back(c.tau_s[i]);
        band.y_low.push_back(c.ci_low[i] * ds);
        band.y_high.push_back(c.ci_high[i] * ds);
        curve.x.push_back(c.tau_s[i]);
        curve.y.push_back(c.adev[i] * ds);
        include(c.tau_s[i], c.ci_low[i] * ds);
        include(c.tau_s[i], c.ci_high[i] * ds);
      }
      f.series.push_back(std::move(band));
      f.series.push_back(std::move(curve));
      if (c.size() == 0) continue;
      // Fitted terms as slope lines: sigma_k(tau) = sqrt(c_k basis_k(tau)), drawn where the
      // term is at least a tenth of the fitted sigma, and for N (K) on to its read-off tau.
      const double t0 = x.fit_tau_from_s, t1 = x.fit_tau_to_s;
      for (int k = 0; k < kTerms; ++k) {
        const auto ki = static_cast<std::size_t>(k);
        if (!x.fit.term[ki].included) continue;
        const double coef = x.fit.term[ki].value;
        const double lo = std::log10(t0), hi = std::log10(t1);
        double read_tau = kNaN;
        if (k == 1) read_tau = u.white_readoff_tau_s;
        if (k == 3) read_tau = u.walk_readoff_tau_s;
        const double lo_e = std::isfinite(read_tau) ? std::min(lo, std::log10(read_tau)) : lo;
        const double hi_e = std::isfinite(read_tau) ? std::max(hi, std::log10(read_tau)) : hi;
        Series line;
        line.name = fmt::format("{} {} slope {}", name, kSymbol[ki], kSlope[ki]);
        line.color = colour;
        line.dash = kDash[ki];
        line.line_width = 1.2;
        line.in_key = false;
        const int steps = 60;
        for (int s = 0; s <= steps; ++s) {
          const double tau = std::pow(10.0, lo_e + (hi_e - lo_e) * s / steps);
          const double sk = coef * std::sqrt(noise::allan_basis(static_cast<NoiseTerm>(k), tau));
          double total = 0.0;
          for (int q = 0; q < kTerms; ++q) {
            total += std::pow(term_value(x.fit.terms, q), 2) *
                     noise::allan_basis(static_cast<NoiseTerm>(q), tau);
          }
          const bool extension = tau < t0 || tau > t1;
          if (!extension && sk < 0.1 * std::sqrt(total)) continue;
          if (extension && !(k == 1 || k == 3)) continue;
          line.x.push_back(tau);
          line.y.push_back(sk * ds);
        }
        if (line.x.empty()) continue;
        if (!term_labelled[ki]) {
          term_labelled[ki] = true;
          const std::size_t e = k <= 1 ? 0 : line.x.size() - 1;
          f.labels.push_back({fmt::format("{} {}", kSymbol[ki], kSlopeText[ki]), line.x[e],
                              line.y[e], "", k <= 1 ? "right" : "left", k <= 1 ? -0.5 : 0.5,
                              k == 2 ? 0.8 : 0.0});
        }
        for (std::size_t p = 0; p < line.x.size(); ++p) include(line.x[p], line.y[p]);
        f.series.push_back(std::move(line));
      }
      // Read-off points: N at its tau on the -1/2 line, B at the minimum; their values are
      // listed in the top right corner, one line per axis.
      Series marks;
      marks.name = name + " read-offs";
      marks.style = "points";
      marks.color = colour;
      marks.point_type = 9;
      marks.point_size = 1.6;
      marks.in_key = false;
      std::string listed;
      if (x.fit.term[1].included) {
        const double tau = u.white_readoff_tau_s;
        const double sig = x.fit.term[1].value / std::sqrt(tau) * ds;
        marks.x.push_back(tau);
        marks.y.push_back(sig);
        include(tau, sig);
        f.labels.push_back({"N", tau, sig, colour, "left", 0.8, 0.0});
        listed = fmt::format("N = {:.3g} {} (▲ at τ = {})", x.fit.term[1].value * u.term[1].scale,
                             u.term[1].unit_text, gyro ? "1 h" : "1 s");
      }
      std::size_t imin = 0;
      for (std::size_t i = 1; i < c.size(); ++i) {
        if (c.adev[i] > 0.0 && c.adev[i] < c.adev[imin]) imin = i;
      }
      if (c.adev[imin] > 0.0) {
        marks.x.push_back(c.tau_s[imin]);
        marks.y.push_back(c.adev[imin] * ds);
        f.labels.push_back({"B", c.tau_s[imin], c.adev[imin] * ds, colour, "left", 0.8, 0.0});
        // Without a fitted flicker term the minimum is only a bound on B.
        listed += fmt::format("{}B {} σ_{{min}}/0.664 = {:.3g} {} (▲ at the minimum)",
                              listed.empty() ? "" : ", ", x.fit.term[2].included ? "=" : "≤",
                              x.fit.read_offs.flicker * u.term[2].scale, u.term[2].unit_text);
      }
      if (!listed.empty()) {
        if (!x.consistency.consistent) listed += " — the fit does not describe this curve";
        Label l{fmt::format("{}: {}", name, listed), 0.98, 0.95, colour, "right", 0.0,
                -1.3 * static_cast<double>(ia)};
        l.graph = true;
        f.labels.push_back(std::move(l));
      }
      f.series.push_back(std::move(marks));
    }
    if (x_hi > 0.0) {
      f.x_min = x_lo / 1.5;
      f.x_max = x_hi * 1.5;
      f.y_min = y_lo / 2.0;
      f.y_max = y_hi * 6.0;  // room for the read-off list
      // Labels in the right part of the panel go to the left of their point.
      const double span = std::log(f.x_max / f.x_min);
      for (Label& l : f.labels) {
        if (!l.graph && l.align == "left" && std::log(l.x / f.x_min) > 0.55 * span) {
          l.align = "right";
          l.dx_char = -l.dx_char;
        }
      }
    }
    page.panels.push_back(std::move(f));
  }
  page.columns = 1;
  return page;
}

void AllanOutputs::check(bool force) const {
  // Every output is checked before the log is read, so that a refusal costs nothing and
  // nothing is written when the analysis fails.
  std::vector<std::filesystem::path> outputs;
  if (!json.empty()) outputs.emplace_back(json);
  if (!csv.empty()) outputs.emplace_back(csv);
  if (!plot.empty()) {
    const std::filesystem::path p(plot);
    if (p.extension() != ".png" && p.extension() != ".svg") {
      throw_option_error("--plot", fmt::format("'{}' must end in .png or .svg", plot));
    }
    const FigureFiles f = figure_files(p);
    outputs.insert(outputs.end(), {f.image, f.csv, f.script});
  }
  std::set<std::filesystem::path> seen;
  for (const auto& p : outputs) {
    if (!seen.insert(std::filesystem::absolute(p).lexically_normal()).second) {
      throw_option_error("--json/--csv/--plot",
                         fmt::format("two outputs would be written to '{}' (the plot also writes "
                                     "its data and script beside the image)",
                                     p.string()));
    }
    check_output_path(p, force);
  }
  if (!plot.empty() && !gnuplot_available()) {
    throw InputError("--plot needs gnuplot on PATH (`make deps` installs gnuplot-nox)");
  }
}

std::string AllanOutputs::write(const AllanReport& r, bool force) const {
  std::string lines;
  if (!json.empty()) {
    const nlohmann::ordered_json j = allan_json(r);
    write_text_file(json, j.dump(2) + "\n", force);
    lines += fmt::format("wrote {}{}\n", json,
                         j.contains("noise_model") ? " (also a --noise model file)" : "");
  }
  if (!csv.empty()) {
    write_text_file(csv, allan_csv(r), force);
    lines += fmt::format("wrote {}\n", csv);
  }
  if (!plot.empty()) {
    write_figure(allan_figure(r), plot, force);
    lines += figure_files(plot).written();
  }
  return lines;
}

}  // namespace fogcal::report
