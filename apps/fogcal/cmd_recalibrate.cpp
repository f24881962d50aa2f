// fogcal recalibrate: the 12 coefficients of a FOG triad from one multi-position static data set
// (positions CSV, samples CSV or PSINS .imu log), by three-phase swarm identification
// (calib/three_phase.hpp), Levenberg-Marquardt (calib/least_squares.hpp) or, with known
// attitudes, the conventional turntable least squares (calib/turntable.hpp).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "fogcal/calib/cramer_rao.hpp"
#include "fogcal/calib/gauge.hpp"
#include "fogcal/calib/least_squares.hpp"
#include "fogcal/calib/mcs_study.hpp"
#include "fogcal/calib/monte_carlo.hpp"
#include "fogcal/calib/observability.hpp"
#include "fogcal/calib/three_phase.hpp"
#include "fogcal/calib/turntable.hpp"
#include "fogcal/core/error.hpp"
#include "fogcal/core/output_file.hpp"
#include "fogcal/geo/earth.hpp"
#include "fogcal/geo/units.hpp"
#include "fogcal/io/static_data.hpp"
#include "fogcal/model/indicator.hpp"
#include "fogcal/report/progress_bar.hpp"

namespace fogcal::cli {

namespace {

struct RecalibrateArgs {
  std::string file;
  std::string preset;
  std::string method = "nafsa";
  std::string indicator = "rms";  // algorithms.md §2: rms for real recalibration
  std::string phases = "paper";
  int runs = 1;
  std::uint64_t seed = 1;
  int threads = 0;
  int max_cycles = 3;
  bool bootstrap = false;
  double arw_deg_rth = 0.0005;
  double bias_instability_dph = 0.005;
  double lat_deg = std::nan("");
  std::string json;
  std::string table;
  std::string out;
  bool force = false;
};

// Default preset without --preset: an ideal triad whose common scale factor makes the mean
// norm of the outputs equal to the Earth rate (no bias, no misalignment). It sets the units of K
// (bit*h/deg for the paper's data, 1 for PSINS logs in deg/h).
Coefficients default_preset(const StaticPositions& data) {
  const double mean_norm = data.N.rowwise().norm().mean();
  return Coefficients::ideal(mean_norm / wgs84::kEarthRateDph);
}

nlohmann::ordered_json coef_json(const std::array<double, kNumCoefficients>& v) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (std::size_t i = 0; i < kNumCoefficients; ++i) j[std::string(kCoefficientNames[i])] = v[i];
  return j;
}

nlohmann::ordered_json obs_json(const calib::ObservableVector& v) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (int i = 0; i < calib::kNumObservable; ++i) {
    j[std::string(calib::kObservableNames[static_cast<std::size_t>(i)])] = v[i];
  }
  return j;
}

std::string coefficient_table(const Coefficients& preset,
                              const std::array<double, kNumCoefficients>& value,
                              const std::array<double, kNumCoefficients>& sd,
                              const std::string& title) {
  std::string s =
      "# " + title + "\n\n| coef | unit | preset | estimate | std |\n|---|---|---|---|---|\n";
  for (int i = 0; i < kNumCoefficients; ++i) {
    const auto u = static_cast<std::size_t>(i);
    s += fmt::format("| {} | {} | {:.10g} | {:.10g} | {:.4g} |\n", kCoefficientNames[u],
                     coefficient_unit(i), preset[i], value[u], sd[u]);
  }
  return s;
}

void run(const RecalibrateArgs& a) {
  // Validate options and output paths before any long computation.
  const IndicatorKind indicator = parse_indicator(a.indicator, "--indicator");
  const calib::PhaseMode mode = calib::parse_phase_mode(a.phases, "--phases");
  if (a.runs < 1) throw_option_error("--runs", "must be at least 1");
  if (a.threads < 0) throw_option_error("--threads", "must be >= 0");
  for (const std::string& p : {a.json, a.table, a.out}) {
    if (!p.empty()) check_output_path(p, a.force);
  }
  StaticPositions data = load_static_data(a.file);
  if (!std::isnan(a.lat_deg)) {
    require_in_range("--lat", a.lat_deg, -90.0, 90.0);
    data.site = Geodetic::from_degrees(a.lat_deg, 0.0);
  }
  const Coefficients preset = a.preset.empty() ? default_preset(data) : read_coefficients(a.preset);
  if (a.preset.empty()) {
    fmt::print(
        stderr,
        "note: no --preset; starting from an ideal triad with K = {:.6g} (mean output norm / "
        "Earth rate), no bias, no misalignment\n",
        preset[Kgx]);
  }
  calib::ThreePhaseOptions tp;
  tp.indicator = indicator;
  tp.mode = mode;
  tp.max_cycles = a.max_cycles;
  calib::LeastSquaresOptions lm;
  lm.noise.arw_deg_rth = a.arw_deg_rth;
  lm.noise.bias_instability_dph = a.bias_instability_dph;
  if (a.method != "lm" && a.method != "turntable") {
    tp.method = a.method;
    tp.validate();
  }
  lm.validate();

  const calib::ObservabilityReport obs = calib::analyse_observability(data, preset);
  for (const auto& w : obs.warnings) fmt::print(stderr, "warning: {}\n", w);
  // Every norm-based method needs the 9 combinations determined; a swarm would otherwise return
  // its search box as an answer. The turntable method checks its own (attitude) rank.
  if (a.method != "turntable") {
    data.check_determinable(a.file);  // outputs must pin one ellipsoid (quadric rank 9)
    calib::require_observable(obs, a.file);
  }

  nlohmann::ordered_json j;
  j["method"] = a.method;
  j["indicator"] = std::string(to_string(indicator));
  j["phases"] = a.method == "lm" || a.method == "turntable" ? "none" : std::string(to_string(mode));
  j["runs"] = a.runs;
  j["seed"] = a.seed;
  j["input"] = a.file;
  j["positions"] = data.size();
  j["preset"] = coef_json(preset.v);

  Coefficients estimate;
  std::array<double, kNumCoefficients> sd{};
  double evaluations_per_run = 0.0, wall_s = 0.0;
  const auto t0 = std::chrono::steady_clock::now();
  if (a.runs == 1) {
    if (a.method == "lm") {
      const calib::LeastSquaresResult r = calib::recalibrate_least_squares(data, preset, lm);
      estimate = r.coefficients;
      sd = r.std_coefficients;
      evaluations_per_run = static_cast<double>(r.evaluations);
      fmt::print(stderr, "{}\n", r.summary());
      nlohmann::ordered_json cov = nlohmann::ordered_json::array();
      for (int i = 0; i < calib::kNumObservable; ++i) {
        std::vector<double> row(calib::kNumObservable);
        for (int k = 0; k < calib::kNumObservable; ++k)
          row[static_cast<std::size_t>(k)] = r.covariance(i, k);
        cov.push_back(row);
      }
      j["covariance"] = {{"order", std::vector<std::string>(calib::kObservableNames.begin(),
                                                            calib::kObservableNames.end())},
                         {"matrix", cov},
                         {"note", "(J^T W J)^-1 at the solution, sigma_k from the noise model"}};
      const calib::CramerRaoBound b = calib::cramer_rao_bound(data, estimate, lm.noise);
      j["bound"] = {{"observable", obs_json(b.std_observable)},
                    {"coefficients", coef_json(b.std_coefficients)},
                    {"noise",
                     {{"arw_deg_rth", lm.noise.arw_deg_rth},
                      {"bias_instability_dph", lm.noise.bias_instability_dph},
                      {"bias_corr_s", lm.noise.bias_corr_s},
                      {"sf_jitter_ppm", lm.noise.sf_jitter_ppm}}}};
      j["lm"] = {{"iterations", r.iterations}, {"initial_cost", r.initial_cost},
                 {"final_cost", r.final_cost}, {"reduced_chi2", r.reduced_chi2},
                 {"converged", r.converged},   {"termination", r.termination}};
    } else if (a.method == "turntable") {
      const calib::TurntableResult r = calib::calibrate_turntable(data);
      estimate = r.coefficients;
      sd.fill(std::nan(""));
      evaluations_per_run = 1.0;
      fmt::print(stderr, "{}\n", r.summary());
      j["turntable"] = {{"residual_rms", r.residual_rms}, {"condition_number", r.condition_number}};
    } else {
      tp.seed = a.seed;
      const calib::ThreePhaseResult r = calib::recalibrate_three_phase(data, preset, tp);
      estimate = r.coefficients;
      sd.fill(std::nan(""));
      evaluations_per_run = static_cast<double>(r.evaluations);
      fmt::print(stderr, "{}\n", r.summary());
      j["cycles"] = r.cycles;
      j["stop"] = r.stop;
    }
  } else {
    if (!a.bootstrap && (a.method == "lm" || a.method == "turntable")) {
      fmt::print(stderr,
                 "warning: {} is deterministic: without --bootstrap every run gives the same "
                 "estimate (std 0)\n",
                 a.method);
    }
    calib::MonteCarloSource src;
    src.data = data;
    src.bootstrap = a.bootstrap;
    calib::MonteCarloOptions mo{a.runs, a.seed, a.threads};
    lm.check_observability = false;  // checked above on the full set
    const calib::Estimator est = calib::make_estimator(a.method, preset, tp, lm);
    report::ProgressBar bar(a.method);
    const calib::MonteCarloResult mc =
        calib::run_monte_carlo(src, est, mo, [&](int done, int total) {
          const std::string s = bar.update(done, total);
          if (!s.empty()) std::fputs(s.c_str(), stderr);
        });
    std::fputs(bar.finish().c_str(), stderr);
    estimate.v = mc.stats.mean;
    sd = mc.stats.std;
    evaluations_per_run = mc.evaluations_per_run;
    j["bootstrap"] = a.bootstrap;
  }
  wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  j["parameters"] = coef_json(estimate.v);
  j["std"] = coef_json(sd);
  j["observable"] = {{"estimated", obs_json(calib::observable_part(estimate))},
                     {"unobservable", std::vector<std::string>(calib::kGaugeNames.begin(),
                                                               calib::kGaugeNames.end())},
                     {"rank", obs.rank},
                     {"condition_number", obs.condition_number},
                     {"warnings", obs.warnings}};
  j["indicator_value"] = evaluate_indicator(indicator, estimate.data(), data.N);
  j["indicator_preset"] = evaluate_indicator(indicator, preset.data(), data.N);
  j["evaluations_per_run"] = evaluations_per_run;
  j["wall_s"] = wall_s;

  const std::string table =
      coefficient_table(preset, estimate.v, sd,
                        fmt::format("fogcal recalibrate {} - {} ({} runs, indicator {})", a.file,
                                    a.method, a.runs, to_string(indicator)));
  fmt::print("{}", table);
  fmt::print(
      "\nindicator {}: {:.6g} at the preset, {:.6g} at the estimate; {:.0f} evaluations per "
      "run, {:.3f} s\n",
      to_string(indicator), j["indicator_preset"].get<double>(), j["indicator_value"].get<double>(),
      evaluations_per_run, wall_s);
  if (!a.json.empty()) write_text_file(a.json, j.dump(2) + "\n", a.force);
  if (!a.table.empty()) write_text_file(a.table, table, a.force);
  if (!a.out.empty()) {
    estimate.validate("estimate");
    write_coefficients(a.out, estimate, a.force);
  }
}

}  // namespace

void register_recalibrate(CLI::App& app) {
  auto args = std::make_shared<RecalibrateArgs>();
  auto* sub = app.add_subcommand(
      "recalibrate",
      "Recalibrate the 12 coefficients from multi-position static data (positions CSV, samples "
      "CSV or PSINS .imu log)");
  sub->add_option("FILE", args->file, "Static data file")->required()->check(CLI::ExistingFile);
  sub->add_option("--preset", args->preset,
                  "Preset coefficients JSON (starting point, box centre, held gauge). Default: an "
                  "ideal triad scaled to the data (K = mean output norm / Earth rate)")
      ->check(CLI::ExistingFile);
  sub->add_option(
         "--method", args->method,
         "nafsa | oafsa | safsa | lm | turntable | pso | de | sade | cmaes | abc | gwo | xnes")
      ->capture_default_str();
  sub->add_option("--indicator", args->indicator, "sigma (paper eq. 14) | rms (well-posed)")
      ->capture_default_str();
  sub->add_option("--phases", args->phases,
                  "paper (K, w0, E cyclic) | joint (one swarm, 9 observable)")
      ->capture_default_str();
  sub->add_option("--runs", args->runs, "Monte Carlo runs (fresh swarm seeds; see --bootstrap)")
      ->capture_default_str();
  sub->add_option("--seed", args->seed, "Master seed")->capture_default_str();
  sub->add_option("--threads", args->threads, "Worker threads (0 = all cores)")
      ->capture_default_str();
  sub->add_option("--max-cycles", args->max_cycles, "Three-phase cycle cap")->capture_default_str();
  sub->add_flag("--bootstrap", args->bootstrap, "With --runs > 1: resample the positions per run");
  sub->add_option("--arw", args->arw_deg_rth, "lm: angle random walk for the weights, deg/sqrt(h)")
      ->capture_default_str();
  sub->add_option("--bias-instability", args->bias_instability_dph,
                  "lm: bias instability for the weights, deg/h")
      ->capture_default_str();
  sub->add_option("--lat", args->lat_deg,
                  "Latitude, deg (turntable: needed when the file has none)");
  sub->add_option("--json", args->json, "Write the result JSON here");
  sub->add_option("--table", args->table, "Write the markdown table here");
  sub->add_option("--out", args->out, "Write the estimated coefficients JSON here");
  sub->add_flag("--force", args->force, "Overwrite existing output files");
  sub->callback([args] { run(*args); });
}

}  // namespace fogcal::cli
