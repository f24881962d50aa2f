#include "fogcal/calib/recalibration.hpp"

#include <chrono>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "fogcal/calib/gauge.hpp"
#include "fogcal/calib/residual_noise.hpp"
#include "fogcal/core/error.hpp"
#include "fogcal/core/numbers.hpp"
#include "fogcal/geo/earth.hpp"
#include "fogcal/model/indicator.hpp"

#include "calib/detail/fit_check.hpp"
namespace fogcal::calib {

namespace {

/// A swarm answer whose chi^2 exceeds the least-squares one by more than this is worse than
/// the noise allows (about the number of estimated combinations).
constexpr double kChi2Margin = kNumObservable;

double mean_norm(const StaticPositions& p) {
  return p.N.rowwise().norm().mean();
}

// r^T C^-1 r of a coefficient set under the whitening L.
double gls_chi2(const StaticPositions& d, const Coefficients& c, const Eigen::MatrixXd& L) {
  const Eigen::VectorXd r = norm_residuals(c.data(), d.N);
  return L.triangularView<Eigen::Lower>().solve(r).squaredNorm();
}

std::string coefficient_unit_of(int i, GyroUnit unit) {
  if (i <= Kgz) {
    return unit == GyroUnit::counts ? "counts/(deg/h)"
                                    : fmt::format("({})/(deg/h)", to_string(unit));
  }
  return std::string(coefficient_unit(i));
}

}  // namespace

EstimatorSettings RecalibrationOptions::default_estimators() {
  return recalibration_settings();
}

void RecalibrationOptions::validate() const {
  const EstimatorInfo& info = find_estimator(method);
  if (preset) preset->validate("preset");
  if (info.searches_box) {
    ThreePhaseOptions tp = estimators.three_phase;
    tp.method = method;
    tp.validate();
    for (const PhaseSettings& p : tp.phases) {
      if (p.fish < info.min_population) {
        throw_option_error("fish", fmt::format("{} needs a population of at least {}", method,
                                               info.min_population));
      }
    }
  }
  estimators.lm.validate();
  estimators.turntable.validate();
  if (runs < 1) throw_option_error("runs", fmt::format("must be at least 1, got {}", runs));
  if (threads < 0) throw_option_error("threads", "must be >= 0 (0 = all cores)");
  if (bootstrap && runs < 2) throw_option_error("bootstrap", "needs runs > 1");
  require_in_range("units_tolerance", units_tolerance, 1e-3, 0.9);
}

double unit_scale_factor(GyroUnit unit) {
  switch (unit) {
    case GyroUnit::dph:
      return 1.0;
    case GyroUnit::dps:
      return 1.0 / units::kHour;
    case GyroUnit::rad_s:
      return units::kDph;
    case GyroUnit::counts:
    case GyroUnit::rad:
      break;
  }
  return kNaN;
}

std::optional<std::string> physical_rates_as_counts(double k) {
  for (const GyroUnit u : {GyroUnit::dph, GyroUnit::dps, GyroUnit::rad_s}) {
    const double ku = unit_scale_factor(u);
    if (std::abs(k / ku - 1.0) <= 0.01) {
      return fmt::format(
          "the outputs are read as raw counts (--gyro-unit counts, the default) and imply K = "
          "{:.6g} counts/(deg/h), {:.4g} x the {:.6g} of rates in {}: they look like rates in {} "
          "— give --gyro-unit {} (the coefficients are otherwise in that unit's scale, and "
          "navigate must read the log the same way)",
          k, k / ku, ku, to_string(u), to_string(u), to_string(u));
    }
  }
  return std::nullopt;
}

Coefficients default_preset(const StaticData& data) {
  const double k = unit_scale_factor(data.unit);
  return Coefficients::ideal(std::isnan(k) ? mean_norm(data.positions) / wgs84::kEarthRateDph : k);
}

void check_units(const StaticData& data, const Coefficients& preset, double tol) {
  const double norm = mean_norm(data.positions);
  const double k_unit = unit_scale_factor(data.unit);
  if (!std::isnan(k_unit)) {
    // Declared physical unit: the outputs themselves must be the Earth rate in that unit.
    const double ratio = norm / (k_unit * wgs84::kEarthRateDph);
    if (std::abs(ratio - 1.0) > tol) {
      std::string guess;
      for (GyroUnit u : {GyroUnit::dph, GyroUnit::dps, GyroUnit::rad_s}) {
        if (std::abs(norm / (unit_scale_factor(u) * wgs84::kEarthRateDph) - 1.0) <= tol) {
          guess = fmt::format("; they look like {} (declare --gyro-unit {})", to_string(u),
                              to_string(u));
        }
      }
      if (guess.empty()) guess = "; raw outputs? declare --gyro-unit counts";
      throw_input_error(data.source, 0,
                        fmt::format("the outputs are declared in {} but their mean norm is {:.6g} "
                                    "{} = {:.4g} x the Earth rate ({:.6g} {}){}",
                                    to_string(data.unit), norm, to_string(data.unit), ratio,
                                    k_unit * wgs84::kEarthRateDph, to_string(data.unit), guess));
    }
  }
  const double k_mean = (preset[Kgx] + preset[Kgy] + preset[Kgz]) / 3.0;
  const double ratio = norm / (k_mean * wgs84::kEarthRateDph);
  if (std::abs(ratio - 1.0) > tol) {
    throw_input_error(
        data.source, 0,
        fmt::format("the preset's scale factors (mean K = {:.6g}) do not fit the data: the "
                    "outputs' mean norm {:.6g} / (K x Earth rate) = {:.4g}, expected 1 +- {}; the "
                    "data imply K = {:.6g} {} (a preset in other units, or data in other units "
                    "than declared)",
                    k_mean, norm, ratio, tol, norm / wgs84::kEarthRateDph,
                    coefficient_unit_of(Kgx, data.unit)));
  }
}

RecalibrationReport recalibrate(const StaticData& data, const RecalibrationOptions& options,
                                const RecalibrationProgress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  options.validate();
  const EstimatorInfo& info = find_estimator(options.method);
  const StaticPositions& pos = data.positions;
  pos.check_consistent(data.source);
  if (!pos.N.allFinite()) throw_input_error(data.source, 0, "outputs are not finite");

  RecalibrationReport rep;
  rep.method = info.name;
  rep.source = data.source;
  rep.unit = data.unit;
  rep.positions = pos.size();
  rep.warnings = pos.warnings;  // gaps and missing rows of the samples
  rep.preset_given = options.preset.has_value();
  rep.preset = options.preset.value_or(default_preset(data));
  if (rep.preset_given) {
    rep.preset.validate("preset");
  } else {
    // The default preset comes from the data: a bad one is the data's fault, not an option's.
    try {
      rep.preset.validate("preset");
    } catch (const InputError& e) {
      throw_input_error(data.source, 0,
                        fmt::format("the outputs give no usable starting triad (no --preset: K "
                                    "= the mean output norm / w_ie, {:.6g}): an output out of "
                                    "range?",
                                    rep.preset[Kgx]));
    }
  }
  rep.indicator = options.estimators.three_phase.indicator;
  rep.runs = options.runs;
  rep.bootstrap = options.bootstrap;
  if (!rep.preset_given) {
    rep.notes.push_back(fmt::format(
        "no preset: started from an ideal triad with K = {:.6g} {}, no bias, no misalignment",
        rep.preset[Kgx], coefficient_unit_of(Kgx, data.unit)));
    if (data.unit == GyroUnit::counts) {
      if (auto w = physical_rates_as_counts(rep.preset[Kgx])) rep.warnings.push_back(std::move(*w));
    }
  }
  check_units(data, rep.preset, options.units_tolerance);

  // 1. Can the data determine what the method estimates?
  rep.observability = analyse_observability(pos, rep.preset);
  for (const auto& w : rep.observability.warnings) rep.warnings.push_back(w);
  if (info.needs_attitudes) {
    if (!pos.attitudes) {
      throw_input_error(data.source, 0,
                        "the turntable method needs the attitude of every position "
                        "(roll_deg,pitch_deg,yaw_deg columns)");
    }
  } else {
    pos.check_determinable(data.source);
    require_observable(rep.observability, data.source);
    rep.notes.push_back(
        "the Earth-rate norm cannot see a rotation of the triad: the antisymmetric "
        "misalignments Egij-Egji are held at the preset, only the sums Egij+Egji are estimated");
  }

  EstimatorSettings settings = options.estimators;
  settings.lm.check_observability = false;  // checked above
  // 2. Run.
  EstimatorOutput out;
  if (options.runs == 1) {
    out = info.run(pos, rep.preset, settings, options.seed);
    rep.estimate = out.coefficients;
    rep.std_coefficients = out.std_coefficients;
    rep.evaluations_per_run = static_cast<double>(out.evaluations);
    for (std::size_t i = 0; i < kNumCoefficients; ++i) {
      rep.at_bound_fraction[i] = out.at_bound[i] ? 1.0 : 0.0;
    }
    if (out.lm) rep.covariance = out.lm->covariance;
    rep.lm = out.lm;
    rep.three_phase = out.three_phase;
    rep.turntable = out.turntable;
  } else {
    if (!options.bootstrap && !info.searches_box) {
      rep.warnings.push_back(fmt::format(
          "{} is deterministic: without bootstrap every run gives the same estimate (std 0)",
          info.name));
    }
    MonteCarloSource src;
    src.data = pos;
    src.bootstrap = options.bootstrap;
    const MonteCarloResult mc =
        run_monte_carlo(src, make_estimator(info.name, rep.preset, settings),
                        MonteCarloOptions{options.runs, options.seed, options.threads}, progress);
    rep.estimate.v = mc.stats.mean;
    rep.std_coefficients = mc.stats.std;
    rep.evaluations_per_run = mc.evaluations_per_run;
    rep.at_bound_fraction = mc.stats.at_bound_fraction;
    // One run on the whole data for the box and the termination of the method.
    out = info.run(pos, rep.preset, settings, options.seed);
  }
  rep.searched_box = out.searched_box;
  rep.half_widths = out.half_widths;
  rep.box = settings.three_phase.box;

  // 3. Check the answer.
  rep.indicator_preset = evaluate_indicator(rep.indicator, rep.preset.data(), pos.N);
  rep.indicator_estimate = evaluate_indicator(rep.indicator, rep.estimate.data(), pos.N);
  rep.chi2 = rep.chi2_lm = kNaN;
  std::vector<Termination> ends;
  if (!out.converged) {
    ends.push_back(Termination::not_converged);
    rep.warnings.push_back(fmt::format("{} did not converge ({})", info.name, out.termination));
  }
  if (out.searched_box) {
    std::string held;
    for (int i = 0; i < kNumCoefficients; ++i) {
      const double f = rep.at_bound_fraction[static_cast<std::size_t>(i)];
      if (f > 0.0) {
        held +=
            fmt::format("{}{}", held.empty() ? "" : ", ",
                        options.runs > 1
                            ? fmt::format("{} ({:.0f} % of runs)",
                                          kCoefficientNames[static_cast<std::size_t>(i)], 100.0 * f)
                            : std::string(kCoefficientNames[static_cast<std::size_t>(i)]));
      }
    }
    if (!held.empty()) {
      ends.push_back(Termination::held_by_box);
      rep.warnings.push_back(fmt::format(
          "held by the search box ({} box): {} ended within 1 % of the box edge; that value is "
          "the box's, not the data's (widen the prior, --prior, or use --method lm)",
          enum_name(kBoxKindNames, rep.box), held));
    }
  }
  const bool norm_based = !info.needs_attitudes;
  if (norm_based) {
    try {
      const ResidualNoise rn = residual_noise(pos, rep.preset, settings.lm.noise);
      rep.chi2 = gls_chi2(pos, rep.estimate, rn.cholesky);
      if (out.lm) {
        rep.chi2_lm = rep.chi2;
        if (auto w = detail::poor_fit_warning(out.lm->reduced_chi2,
                                              "give the sensor's noise: --noise N.json from "
                                              "`fogcal allan`, or --arw / --bias-instability")) {
          ends.push_back(Termination::poor_fit);
          rep.warnings.push_back(std::move(*w));
        }
        if (auto w = detail::pessimistic_noise_advice(out.lm->reduced_chi2,
                                                      "give the sensor's measured noise: --noise "
                                                      "N.json from `fogcal allan`")) {
          rep.advisories.push_back(std::move(*w));
        }
      } else if (options.compare_with_lm && out.searched_box) {
        LeastSquaresOptions lo = settings.lm;
        const LeastSquaresResult lm = recalibrate_least_squares(pos, rep.preset, lo);
        rep.chi2_lm = gls_chi2(pos, lm.coefficients, rn.cholesky);
        if (rep.chi2 - rep.chi2_lm > kChi2Margin) {
          ends.push_back(Termination::worse_than_lm);
          rep.warnings.push_back(fmt::format(
              "{} is worse than least squares on the same data by more than the noise allows: "
              "chi2 {:.4g} against {:.4g} (difference {:.3g} > {:.0f})",
              info.name, rep.chi2, rep.chi2_lm, rep.chi2 - rep.chi2_lm, kChi2Margin));
        }
      }
    } catch (const InputError& e) {
      rep.warnings.push_back(std::string("no weighted comparison: ") + e.what());
    }
  }
  // The most severe ending first: not converged, held by the box, worse than LM, poor fit.
  rep.termination = Termination::converged;
  for (Termination t : {Termination::not_converged, Termination::held_by_box,
                        Termination::worse_than_lm, Termination::poor_fit}) {
    if (std::find(ends.begin(), ends.end(), t) != ends.end()) {
      rep.termination = t;
      break;
    }
  }

  // 4. The bound at the estimate, with the same noise model.
  try {
    rep.bound = cramer_rao_bound(pos, rep.estimate, settings.lm.noise);
  } catch (const InputError& e) {
    rep.bound.std_coefficients.fill(kNaN);
    rep.bound.std_observable.fill(kNaN);
    rep.warnings.push_back(std::string("no Cramér-Rao bound: ") + e.what());
  }
  rep.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return rep;
}

nlohmann::ordered_json RecalibrationReport::to_json() const {
  nlohmann::ordered_json j;
  j["method"] = method;
  j["input"] = source;
  j["unit"] = std::string(to_string(unit));
  j["positions"] = positions;
  j["runs"] = runs;
  j["bootstrap"] = bootstrap;
  j["termination"] = std::string(enum_name(kTerminationNames, termination));
  j["warnings"] = warnings;
  j["advisories"] = advisories;
  j["notes"] = notes;
  j["parameters"] = estimate;
  auto finite_or_null = [](const std::array<double, kNumCoefficients>& v) {
    nlohmann::ordered_json o = nlohmann::ordered_json::object();
    for (std::size_t i = 0; i < v.size(); ++i) {
      o[std::string(kCoefficientNames[i])] =
          std::isfinite(v[i]) ? nlohmann::ordered_json(v[i]) : nlohmann::ordered_json(nullptr);
    }
    return o;
  };
  j["std"] = finite_or_null(std_coefficients);
  j["preset"] = preset;
  j["preset_given"] = preset_given;
  nlohmann::ordered_json ppm;
  for (int i = Kgx; i <= Kgz; ++i) {
    ppm[std::string(kCoefficientNames[static_cast<std::size_t>(i)])] =
        1e6 * (estimate[i] / preset[i] - 1.0);
  }
  j["scale_factor_ppm_vs_preset"] = ppm;
  nlohmann::ordered_json units_j;
  for (int i = 0; i < kNumCoefficients; ++i) {
    units_j[std::string(kCoefficientNames[static_cast<std::size_t>(i)])] =
        coefficient_unit_of(i, unit);
  }
  j["coefficient_units"] = units_j;
  j["bound"] = {{"coefficients", finite_or_null(bound.std_coefficients)},
                {"note", "Cramér-Rao bound of the Earth-rate norm at the estimate, gauge-fixed"}};
  nlohmann::ordered_json obs = nlohmann::ordered_json::object();
  const ObservableVector q = observable_part(estimate);
  for (int i = 0; i < kNumObservable; ++i)
    obs[std::string(kObservableNames[static_cast<std::size_t>(i)])] = q[i];
  j["observable"] = {
      {"estimated", obs},
      {"unobservable", std::vector<std::string>(kGaugeNames.begin(), kGaugeNames.end())},
      {"rank", observability.rank},
      {"condition_number", observability.condition_number}};
  if (covariance) {
    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    for (int i = 0; i < kNumObservable; ++i) {
      std::vector<double> row(kNumObservable);
      for (int k = 0; k < kNumObservable; ++k)
        row[static_cast<std::size_t>(k)] = (*covariance)(i, k);
      rows.push_back(row);
    }
    j["covariance"] = {
        {"order", std::vector<std::string>(kObservableNames.begin(), kObservableNames.end())},
        {"matrix", rows},
        {"note", "(J^T C^-1 J)^-1 at the solution, C from the noise model"}};
  }
  j["indicator"] = std::string(to_string(indicator));
  j["indicator_preset"] = indicator_preset;
  j["indicator_value"] = indicator_estimate;
  auto num_or_null = [](double v) {
    return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
  };
  j["chi2"] = num_or_null(chi2);
  j["chi2_lm"] = num_or_null(chi2_lm);
  if (searched_box) {
    j["box"] = {{"kind", std::string(enum_name(kBoxKindNames, box))},
                {"half_widths", coefficient_object(half_widths)},
                {"at_bound_fraction", coefficient_object(at_bound_fraction)}};
  }
  if (lm) {
    j["lm"] = {{"iterations", lm->iterations},  {"initial_cost", lm->initial_cost},
               {"final_cost", lm->final_cost},  {"reduced_chi2", lm->reduced_chi2},
               {"converged", lm->converged},    {"correlated_weights", lm->correlated},
               {"termination", lm->termination}};
  }
  if (three_phase) {
    j["swarm"] = {{"cycles", three_phase->cycles},
                  {"stop", three_phase->stop},
                  {"phases", std::string(to_string(three_phase->mode))}};
  }
  if (turntable) {
    j["turntable"] = {{"residual_rms", turntable->residual_rms},
                      {"condition_number", turntable->condition_number}};
  }
  j["evaluations_per_run"] = evaluations_per_run;
  j["wall_s"] = wall_s;
  return j;
}

std::string RecalibrationReport::brief_report() const {
  std::string s = fmt::format(
      "fogcal recalibrate {} - {} ({} positions, outputs in {}{})\n\n", source, method, positions,
      to_string(unit),
      runs > 1 ? fmt::format(", {} runs{}", runs, bootstrap ? " bootstrap" : "") : std::string());
  s += "| coef | unit | preset | estimate | change | std | bound |";
  if (searched_box) s += " held by box |";
  s += "\n|---|---|---|---|---|---|---|";
  if (searched_box) s += "---|";
  s += "\n";
  auto num = [](double v, const char* f) {
    return std::isfinite(v) ? fmt::format(fmt::runtime(f), v) : std::string("—");
  };
  for (int i = 0; i < kNumCoefficients; ++i) {
    const auto u = static_cast<std::size_t>(i);
    const std::string change =
        i <= Kgz ? fmt::format("{:+.1f} ppm", 1e6 * (estimate[i] / preset[i] - 1.0))
                 : fmt::format("{:+.3g}", estimate[i] - preset[i]);
    s += fmt::format("| {} | {} | {:.10g} | {:.10g} | {} | {} | {} |", kCoefficientNames[u],
                     coefficient_unit_of(i, unit), preset[i], estimate[i], change,
                     num(std_coefficients[u], "{:.3g}"), num(bound.std_coefficients[u], "{:.3g}"));
    if (searched_box) {
      s += at_bound_fraction[u] > 0.0 ? fmt::format(" {:.0f} % |", 100.0 * at_bound_fraction[u])
                                      : std::string(" |");
    }
    s += "\n";
  }
  s += fmt::format("\nindicator {}: {:.6g} at the preset, {:.6g} at the estimate",
                   to_string(indicator), indicator_preset, indicator_estimate);
  if (std::isfinite(chi2)) s += fmt::format("; chi2 {:.4g}", chi2);
  if (std::isfinite(chi2_lm) && chi2_lm != chi2)
    s += fmt::format(" (least squares {:.4g})", chi2_lm);
  s += fmt::format("; {:.0f} evaluations per run, {:.3f} s\n", evaluations_per_run, wall_s);
  s += fmt::format("termination: {}\n", enum_name(kTerminationNames, termination));
  for (const auto& n : notes) s += "note: " + n + "\n";
  return s;
}

}  // namespace fogcal::calib
