#include "fogcal/calib/mcs_study.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "fogcal/calib/turntable.hpp"
#include "fogcal/core/error.hpp"
#include "fogcal/core/json_file.hpp"
#include "fogcal/core/output_file.hpp"
#include "fogcal/sim/attitudes.hpp"

namespace fogcal::calib {

void McsStudyOptions::validate() const {
  scenario.validate();
  if (preset) preset->validate("preset");
  if (methods.empty()) throw_option_error("methods", "give at least one method");
  const auto known = optim::available_methods();
  auto check = [&](const std::string& m, std::string_view field) {
    if (m == "lm" || m == "turntable") return;
    if (std::find(known.begin(), known.end(), m) == known.end()) {
      throw_option_error(field, fmt::format("unknown method '{}'; known: {}, turntable", m,
                                            fmt::join(known, ", ")));
    }
  };
  for (const auto& m : methods) check(m, "methods");
  for (const auto& m : trace_methods) {
    check(m, "trace_methods");
    if (m == "lm" || m == "turntable") {
      throw_option_error("trace_methods", fmt::format("'{}' has no swarm convergence log", m));
    }
  }
  ThreePhaseOptions tp = three_phase;
  tp.method = "nafsa";
  tp.validate();
  lm.validate();
  MonteCarloOptions mo{runs, seed, threads};
  mo.validate();
}

namespace {

const nlohmann::json& require_number(const nlohmann::json& j, const std::string& key,
                                     std::string_view source) {
  const nlohmann::json& v = j.at(key);
  if (!v.is_number()) throw_input_error(source, 0, fmt::format("'{}' must be a number", key));
  return v;
}

}  // namespace

McsStudyOptions mcs_options_from_json(const nlohmann::json& j, std::string_view source,
                                      McsStudyOptions o) {
  if (!j.is_object()) throw_input_error(source, 0, "a scenario must be a JSON object");
  static const std::vector<std::string> keys = {"truth",     "preset", "lat_deg",    "dwell_s",
                                                "attitudes", "noise",  "runs",       "seed",
                                                "indicator", "phases", "max_cycles", "methods"};
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (std::find(keys.begin(), keys.end(), it.key()) == keys.end()) {
      throw_input_error(
          source, 0, fmt::format("unknown key '{}' (known: {})", it.key(), fmt::join(keys, ", ")));
    }
  }
  const std::string src(source);
  if (j.contains("truth")) o.scenario.truth = coefficients_from_json(j["truth"], src + ": truth");
  if (j.contains("preset")) o.preset = coefficients_from_json(j["preset"], src + ": preset");
  if (j.contains("lat_deg")) {
    const Geodetic& s = o.scenario.site;
    o.scenario.site = Geodetic::from_degrees(require_number(j, "lat_deg", source).get<double>(),
                                             s.lon_deg(), s.h_m);
  }
  if (j.contains("dwell_s"))
    o.scenario.dwell_s = require_number(j, "dwell_s", source).get<double>();
  if (j.contains("runs")) o.runs = require_number(j, "runs", source).get<int>();
  if (j.contains("seed")) o.seed = require_number(j, "seed", source).get<std::uint64_t>();
  if (j.contains("max_cycles")) {
    o.three_phase.max_cycles = require_number(j, "max_cycles", source).get<int>();
  }
  if (j.contains("attitudes")) {
    if (!j["attitudes"].is_string()) {
      throw_input_error(source, 0,
                        "'attitudes' must be a spec string: 24 | 12 | random:N | file.csv");
    }
    o.scenario.attitudes = attitudes_from_spec(j["attitudes"].get<std::string>(), o.seed);
  }
  if (j.contains("indicator")) {
    if (!j["indicator"].is_string()) throw_input_error(source, 0, "'indicator' must be a string");
    o.three_phase.indicator = parse_indicator(j["indicator"].get<std::string>(), "indicator");
  }
  if (j.contains("phases")) {
    if (!j["phases"].is_string()) throw_input_error(source, 0, "'phases' must be a string");
    o.three_phase.mode = parse_phase_mode(j["phases"].get<std::string>(), "phases");
  }
  if (j.contains("methods")) {
    if (!j["methods"].is_array()) throw_input_error(source, 0, "'methods' must be an array");
    o.methods.clear();
    for (const auto& m : j["methods"]) {
      if (!m.is_string()) throw_input_error(source, 0, "'methods' entries must be strings");
      o.methods.push_back(m.get<std::string>());
    }
  }
  if (j.contains("noise")) {
    const nlohmann::json& n = j["noise"];
    if (!n.is_object()) throw_input_error(source, 0, "'noise' must be an object");
    GyroNoiseOptions& g = o.scenario.noise;
    for (auto it = n.begin(); it != n.end(); ++it) {
      const std::string& k = it.key();
      if (!it->is_number())
        throw_input_error(source, 0, fmt::format("noise.{} must be a number", k));
      const double v = it->get<double>();
      if (k == "arw_deg_rth")
        g.arw_deg_rth = v;
      else if (k == "bias_instability_dph")
        g.bias_instability_dph = v;
      else if (k == "bias_corr_s")
        g.bias_corr_s = v;
      else if (k == "sf_jitter_ppm")
        g.sf_jitter_ppm = v;
      else if (k == "quantisation")
        g.quantisation = v;
      else {
        throw_input_error(source, 0,
                          fmt::format("unknown noise key '{}' (known: arw_deg_rth, "
                                      "bias_instability_dph, bias_corr_s, sf_jitter_ppm, "
                                      "quantisation)",
                                      k));
      }
    }
  }
  try {
    o.validate();
  } catch (const OptionError& e) {
    throw_input_error(source, 0, e.what());
  }
  return o;
}

McsStudyOptions read_mcs_scenario(const std::filesystem::path& path, McsStudyOptions base) {
  const nlohmann::json j = read_json_file(path);
  return mcs_options_from_json(j, path.string(), std::move(base));
}

Estimator make_estimator(const std::string& method, const Coefficients& preset,
                         const ThreePhaseOptions& three_phase, const LeastSquaresOptions& lm) {
  if (method == "lm") {
    return [preset, lm](const StaticPositions& d, std::uint64_t) {
      const LeastSquaresResult r = recalibrate_least_squares(d, preset, lm);
      return RunOutput{r.coefficients, 2.0 * r.final_cost, r.evaluations, r.iterations};
    };
  }
  if (method == "turntable") {
    return [](const StaticPositions& d, std::uint64_t) {
      const TurntableResult r = calibrate_turntable(d);
      return RunOutput{r.coefficients, r.residual_rms, 1, 1};
    };
  }
  ThreePhaseOptions tp = three_phase;
  tp.method = method;
  tp.keep_logs = false;
  tp.validate();
  return [preset, tp](const StaticPositions& d, std::uint64_t seed) {
    ThreePhaseOptions o = tp;
    o.seed = seed;
    const ThreePhaseResult r = recalibrate_three_phase(d, preset, o);
    return RunOutput{r.coefficients, r.indicator_value, r.evaluations, r.cycles};
  };
}

McsStudyResult run_mcs_study(const McsStudyOptions& options, const StudyProgress& progress) {
  options.validate();
  McsStudyResult res;
  res.truth = options.scenario.truth;
  res.preset = options.preset.value_or(options.scenario.truth);
  res.indicator = options.three_phase.indicator;
  res.mode = options.three_phase.mode;
  res.runs = options.runs;
  res.seed = options.seed;
  res.scenario = options.scenario;

  // Observability and bound on the noise-free data of the scenario.
  StaticSimOptions clean = options.scenario;
  clean.noise = GyroNoiseOptions::none();
  clean.samples = false;
  const StaticPositions clean_data = simulate_static(clean).positions;
  res.observability = analyse_observability(clean_data, res.truth);
  require_observable(res.observability, "scenario attitude set");
  LeastSquaresOptions lm = options.lm;
  lm.noise = PositionNoiseModel::from(options.scenario.noise);
  lm.check_observability = false;  // checked once above, on the attitude set
  res.crlb = cramer_rao_bound(clean_data, res.truth, lm.noise);

  MonteCarloSource src;
  src.scenario = options.scenario;
  src.truth = res.truth;
  MonteCarloOptions mo{options.runs, options.seed, options.threads};

  for (const std::string& method : options.methods) {
    McsMethodResult mr;
    mr.name = method;
    const Estimator est = make_estimator(method, res.preset, options.three_phase, lm);
    ProgressCallback cb;
    if (progress) cb = [&](int done, int total) { progress(method, done, total); };
    mr.mc = run_monte_carlo(src, est, mo, cb);
    // Observable combinations over the runs.
    const ObservableVector q_true = observable_part(res.truth);
    std::vector<ObservableVector> qs;
    for (const auto& r : mr.mc.runs) qs.push_back(observable_part(r.estimate));
    const double n = static_cast<double>(qs.size());
    for (const auto& q : qs) mr.observable.mean += q / n;
    for (const auto& q : qs) {
      mr.observable.std += (q - mr.observable.mean).cwiseAbs2();
      mr.observable.rmse += (q - q_true).cwiseAbs2();
    }
    mr.observable.std = (mr.observable.std / std::max(1.0, n - 1.0)).cwiseSqrt();
    mr.observable.rmse = (mr.observable.rmse / n).cwiseSqrt();
    res.methods.push_back(std::move(mr));
  }

  // Fig. 4: phase-1 (K) logs on realisation 0, each method with the same swarm seed.
  if (!options.trace_methods.empty()) {
    const StaticPositions data0 = monte_carlo_data(src, options.seed, 0);
    for (const std::string& method : options.trace_methods) {
      ThreePhaseOptions tp = options.three_phase;
      tp.method = method;
      tp.max_cycles = 1;
      tp.keep_logs = true;
      tp.seed = monte_carlo_estimator_seed(options.seed, 0);
      const ThreePhaseResult r = recalibrate_three_phase(data0, res.preset, tp);
      ConvergenceTrace t;
      t.method = method;
      if (!r.phases.empty()) t.log = r.phases.front().result.log;
      res.traces.push_back(std::move(t));
    }
  }
  return res;
}

}  // namespace fogcal::calib
