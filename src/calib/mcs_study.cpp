#include "fogcal/calib/mcs_study.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "fogcal/calib/turntable.hpp"
#include "fogcal/core/error.hpp"
#include "fogcal/core/json_file.hpp"
#include "fogcal/core/output_file.hpp"
#include "fogcal/core/seed.hpp"
#include "fogcal/sim/attitudes.hpp"

namespace fogcal::calib {

EstimatorSettings McsStudyOptions::default_estimators() {
  return recalibration_settings();  // a user's study: rms and the stated prior, not Table 1
}

Coefficients McsStudyOptions::resolved_truth() const {
  switch (truth_mode) {
    case TruthMode::prior:
      return draw_truth(preset, estimators.three_phase.prior, derive_seed(seed, 0x7A07));
    case TruthMode::preset:
      return preset;
    case TruthMode::given:
      return truth;
  }
  return preset;
}

void McsStudyOptions::validate() const {
  scenario.validate();
  preset.validate("preset");
  if (truth_mode == TruthMode::given) truth.validate("truth");
  if (methods.empty()) throw_option_error("methods", "give at least one method");
  for (const auto& m : methods) find_estimator(m, "methods");
  for (const auto& m : trace_methods) {
    if (!find_estimator(m, "trace_methods").searches_box) {
      throw_option_error("trace_methods", fmt::format("'{}' has no swarm convergence log", m));
    }
  }
  ThreePhaseOptions tp = estimators.three_phase;
  tp.method = "nafsa";
  tp.validate();
  estimators.lm.validate();
  MonteCarloOptions mo{runs, seed, threads};
  mo.validate();
}

namespace {

constexpr std::int64_t kMaxInt = std::numeric_limits<int>::max();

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
  static const std::vector<std::string> keys = {
      "truth", "preset", "prior",     "box",    "lat_deg",    "dwell_s", "attitudes", "noise",
      "runs",  "seed",   "indicator", "phases", "max_cycles", "methods", "nafsa"};
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (std::find(keys.begin(), keys.end(), it.key()) == keys.end()) {
      throw_input_error(
          source, 0, fmt::format("unknown key '{}' (known: {})", it.key(), fmt::join(keys, ", ")));
    }
  }
  const std::string src(source);
  ThreePhaseOptions& tp = o.estimators.three_phase;
  auto text = [&](const char* key) {
    if (!j[key].is_string())
      throw_input_error(source, 0, fmt::format("'{}' must be a string", key));
    return j[key].get<std::string>();
  };
  try {
    if (j.contains("truth")) {
      if (j["truth"].is_string()) {
        o.truth_mode = parse_enum(kTruthModeNames, text("truth"), "truth");
      } else {
        o.truth_mode = TruthMode::given;
        o.truth = coefficients_from_json(j["truth"], src + ": truth");
      }
    }
    if (j.contains("preset")) o.preset = coefficients_from_json(j["preset"], src + ": preset");
    if (j.contains("prior")) tp.prior = prior_from_json(j["prior"], src + ": prior");
    if (j.contains("box")) tp.box = parse_enum(kBoxKindNames, text("box"), "box");
    if (j.contains("lat_deg")) {
      const Geodetic& s = o.scenario.site;
      o.scenario.site = Geodetic::from_degrees(require_number(j, "lat_deg", source).get<double>(),
                                               s.lon_deg(), s.h_m);
    }
    if (j.contains("dwell_s")) {
      o.scenario.dwell_s = require_number(j, "dwell_s", source).get<double>();
    }
    if (j.contains("runs"))
      o.runs = static_cast<int>(json_integer(j["runs"], source, "runs", 1, kMaxInt));
    if (j.contains("seed")) o.seed = json_seed(j["seed"], source, "seed");
    if (j.contains("max_cycles")) {
      tp.max_cycles =
          static_cast<int>(json_integer(j["max_cycles"], source, "max_cycles", 1, kMaxInt));
    }
    if (j.contains("attitudes")) {
      o.scenario.attitudes = attitudes_from_spec(text("attitudes"), o.seed);
    }
    if (j.contains("indicator")) {
      tp.indicator = parse_enum(kIndicatorNames, text("indicator"), "indicator");
    }
    if (j.contains("phases")) tp.mode = parse_enum(kPhaseModeNames, text("phases"), "phases");
    if (j.contains("methods")) {
      if (!j["methods"].is_array()) throw_input_error(source, 0, "'methods' must be an array");
      o.methods.clear();
      for (const auto& m : j["methods"]) {
        if (!m.is_string()) throw_input_error(source, 0, "'methods' entries must be strings");
        o.methods.push_back(m.get<std::string>());
      }
    }
    if (j.contains("nafsa")) {
      const nlohmann::json& n = j["nafsa"];
      if (!n.is_object()) throw_input_error(source, 0, "'nafsa' must be an object");
      for (auto it = n.begin(); it != n.end(); ++it) {
        const std::string& k = it.key();
        const double v = require_number(n, k, source).get<double>();
        if (k == "cf_min")
          tp.nafsa.cf_min = v;
        else if (k == "cf_max")
          tp.nafsa.cf_max = v;
        else if (k == "visual_floor")
          tp.nafsa.visual_floor = v;
        else if (k == "try_number")
          tp.nafsa.try_number = static_cast<int>(v);
        else
          throw_input_error(source, 0,
                            fmt::format("unknown nafsa key '{}' (known: cf_min, cf_max, "
                                        "visual_floor, try_number)",
                                        k));
      }
    }
    if (j.contains("noise")) o.scenario.noise = gyro_noise_from_json(j["noise"], source);
    o.validate();
  } catch (const OptionError& e) {
    throw_input_error(source, 0, e.what());
  }
  return o;
}

GyroNoiseOptions gyro_noise_from_json(const nlohmann::json& n, std::string_view source) {
  if (!n.is_object()) throw_input_error(source, 0, "'noise' must be an object");
  double arw = 0.0005, bias = 0.005, corr = 100.0, rrw = 0.0, jitter = 10.0, quant = 0.0;
  BiasModel model = BiasModel::flicker;
  for (auto it = n.begin(); it != n.end(); ++it) {
    const std::string& k = it.key();
    if (k == "bias_model") {
      if (!it->is_string()) throw_input_error(source, 0, "noise.bias_model must be a string");
      model = parse_enum(kBiasModelNames, it->get<std::string>(), "noise.bias_model");
      continue;
    }
    if (!it->is_number()) throw_input_error(source, 0, fmt::format("noise.{} must be a number", k));
    const double v = it->get<double>();
    if (k == "arw_deg_rth")
      arw = v;
    else if (k == "bias_instability_dph")
      bias = v;
    else if (k == "bias_corr_s")
      corr = v;
    else if (k == "rrw_dph_rth")
      rrw = v;
    else if (k == "sf_jitter_ppm")
      jitter = v;
    else if (k == "quantisation")
      quant = v;
    else
      throw_input_error(source, 0,
                        fmt::format("unknown noise key '{}' (known: arw_deg_rth, "
                                    "bias_instability_dph, bias_model, bias_corr_s, rrw_dph_rth, "
                                    "sf_jitter_ppm, quantisation)",
                                    k));
  }
  GyroNoiseOptions g = GyroNoiseOptions::datasheet(arw, bias, model, corr, rrw);
  g.sf_jitter_ppm = jitter;
  g.quantisation = quant;
  return g;
}

McsStudyOptions read_mcs_scenario(const std::filesystem::path& path, McsStudyOptions base) {
  return with_json_errors(path.string(), [&] {
    return mcs_options_from_json(read_json_file(path), path.string(), std::move(base));
  });
}

const McsMethodResult* McsStudyResult::find(std::string_view name) const {
  for (const auto& m : methods) {
    if (m.name == name) return &m;
  }
  return nullptr;
}

McsStudyResult run_mcs_study(const McsStudyOptions& options, const StudyProgress& progress) {
  options.validate();
  McsStudyResult res;
  res.truth = options.resolved_truth();
  res.preset = options.preset;
  res.truth_mode = options.truth_mode;
  res.box = options.estimators.three_phase.box;
  res.prior = options.estimators.three_phase.prior;
  res.indicator = options.estimators.three_phase.indicator;
  res.mode = options.estimators.three_phase.mode;
  res.runs = options.runs;
  res.seed = options.seed;
  res.scenario = options.scenario;
  res.scenario.truth = res.truth;

  // Observability and bound on the noise-free data of the scenario.
  StaticSimOptions clean = res.scenario;
  clean.noise = GyroNoiseOptions::none();
  clean.samples = false;
  const StaticPositions clean_data = simulate_static(clean).positions;
  res.observability = analyse_observability(clean_data, res.truth);
  require_observable(res.observability, "scenario attitude set");
  EstimatorSettings settings = options.estimators;
  settings.lm.noise = options.scenario.noise;  // the bound's and the simulator's model
  settings.lm.check_observability = false;     // checked once above, on the attitude set
  res.crlb = cramer_rao_bound(clean_data, res.truth, settings.lm.noise);

  MonteCarloSource src;
  src.scenario = res.scenario;
  src.truth = res.truth;
  MonteCarloOptions mo{options.runs, options.seed, options.threads};

  for (const std::string& method : options.methods) {
    McsMethodResult mr;
    mr.name = method;
    const Estimator est = make_estimator(method, res.preset, settings);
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
      ThreePhaseOptions tp = settings.three_phase;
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
