#include "fogcal/report/mcs_report.hpp"

#include <cmath>

#include <fmt/format.h>

#include "fogcal/core/error.hpp"

namespace fogcal::report {

using namespace calib;  // this file renders calib results throughout

namespace {

nlohmann::ordered_json coef_object(const std::array<double, kNumCoefficients>& v) {
  return coefficient_object(v);
}

nlohmann::ordered_json obs_object(const ObservableVector& v) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (int i = 0; i < kNumObservable; ++i)
    j[std::string(kObservableNames[static_cast<std::size_t>(i)])] = v[i];
  return j;
}

// Relative error column: K in ppm, the rest as plain ratios.
std::string rel_text(int i, double rel) {
  if (!std::isfinite(rel)) return "-";
  return i <= Kgz ? fmt::format("{:.4g} ppm", rel * 1e6) : fmt::format("{:.3g}", rel);
}

std::string unit_suffix(int i) {
  if (i <= Kgz) return " (bit·h/°)";
  if (i <= wzo) return " (°/h)";
  return " (rad)";
}

}  // namespace

nlohmann::ordered_json noise_json(const GyroNoiseOptions& n) {
  nlohmann::ordered_json j = nlohmann::json::parse(noise::to_json(n.model()).dump());
  j["bias_model"] = std::string(enum_name(kBiasModelNames, n.bias_model()));
  j["sf_jitter_ppm"] = n.sf_jitter_ppm;
  j["quantisation"] = n.quantisation;
  return j;
}

std::string noise_text(const GyroNoiseOptions& n) {
  const noise::NoiseTerms& t = n.axes[0];
  std::string s = fmt::format("ARW {:.4g} deg/sqrt(h), bias instability {:.4g} deg/h ",
                              n.arw_deg_rth(), n.bias_instability_dph());
  s += n.bias_model() == BiasModel::flicker
           ? std::string("(flicker: Allan floor 0.664 B)")
           : fmt::format("(one Gauss-Markov process, tau {:.4g} s)", t.gauss_markov.tau_s);
  if (t.random_walk > 0.0) s += fmt::format(", RRW {:.4g} (deg/h)/sqrt(h)", 60.0 * t.random_walk);
  s += fmt::format(", scale-factor jitter {:.4g} ppm{}", n.sf_jitter_ppm,
                   n.uniform() ? "" : " (axis x; the axes differ)");
  return s;
}

nlohmann::ordered_json mcs_study_json(const McsStudyResult& r) {
  nlohmann::ordered_json j;
  j["indicator"] = std::string(to_string(r.indicator));
  j["phases"] = std::string(to_string(r.mode));
  j["runs"] = r.runs;
  j["seed"] = r.seed;
  j["scenario"] = {{"lat_deg", r.scenario.site.lat_deg()},
                   {"dwell_s", r.scenario.dwell_s},
                   {"positions", r.observability.positions},
                   {"noise", noise_json(r.scenario.noise)}};
  j["truth_mode"] = std::string(enum_name(kTruthModeNames, r.truth_mode));
  j["box"] = std::string(enum_name(kBoxKindNames, r.box));
  j["prior"] = {{"scale_factor_ppm", r.prior.scale_factor_ppm},
                {"bias_dph", r.prior.bias_dph},
                {"misalignment_arcsec", r.prior.misalignment_arcsec}};
  j["truth"] = r.truth;
  j["preset"] = r.preset;
  j["crlb"] = coef_object(r.crlb.std_coefficients);
  j["crlb_observable"] = obs_object(r.crlb.std_observable);
  j["crlb_note"] =
      "Cramer-Rao bound at the truth, gauge fixed (antisymmetric misalignment parts held); "
      "individual misalignments: std(Egij+Egji)/2";
  nlohmann::ordered_json obs;
  obs["rank"] = r.observability.rank;
  obs["condition_number"] = r.observability.condition_number;
  obs["antisymmetric_misfit"] = r.observability.antisymmetric_misfit;
  obs["singular_values"] = std::vector<double>(
      r.observability.singular_values.data(),
      r.observability.singular_values.data() + r.observability.singular_values.size());
  obs["observable"] = std::vector<std::string>(kObservableNames.begin(), kObservableNames.end());
  obs["unobservable"] = std::vector<std::string>(kGaugeNames.begin(), kGaugeNames.end());
  obs["warnings"] = r.observability.warnings;
  j["observability"] = obs;
  nlohmann::ordered_json methods = nlohmann::ordered_json::object();
  for (const auto& m : r.methods) {
    nlohmann::ordered_json mj;
    mj["parameters"] = coef_object(m.mc.stats.mean);
    mj["std"] = coef_object(m.mc.stats.std);
    mj["rmse"] = coef_object(m.mc.stats.rmse);
    mj["relative_error"] = coef_object(m.mc.stats.relative_error);
    mj["at_bound_fraction"] = coef_object(m.mc.stats.at_bound_fraction);
    std::array<double, kNumCoefficients> ratio{};
    for (std::size_t i = 0; i < kNumCoefficients; ++i) {
      ratio[i] = m.mc.stats.std[i] / r.crlb.std_coefficients[i];
    }
    mj["std_over_crlb"] = coef_object(ratio);
    mj["observable"] = {
        {"mean", obs_object(m.observable.mean)},
        {"std", obs_object(m.observable.std)},
        {"rmse", obs_object(m.observable.rmse)},
        {"std_over_crlb", obs_object(m.observable.std.cwiseQuotient(r.crlb.std_observable))}};
    mj["evaluations_per_run"] = m.mc.evaluations_per_run;
    mj["wall_s"] = m.mc.wall_s;
    methods[m.name] = mj;
  }
  j["methods"] = methods;
  return j;
}

std::string table3_markdown(const McsStudyResult& r) {
  std::string s;
  s += fmt::format(
      "# Table 3 - Monte Carlo identification ({} runs, seed {}, indicator {}, phases {})\n\n",
      r.runs, r.seed, to_string(r.indicator), to_string(r.mode));
  s += fmt::format(
      "Scenario: {} positions, {} deg N, {} s dwell, {}. Observability: rank {} of 12, "
      "condition {:.3g}; Egxy-Egyx, Egxz-Egzx, Egyz-Egzy are unobservable.\n\n",
      r.observability.positions, r.scenario.site.lat_deg(), r.scenario.dwell_s,
      noise_text(r.scenario.noise), r.observability.rank, r.observability.condition_number);
  s += r.truth_mode == TruthMode::preset
           ? "Truth = preset (the paper's set-up): the truth sits at the centre of every search "
             "box, so a swarm's small spread may be the box's, not the data's.\n\n"
           : fmt::format(
                 "Truth {} the preset (prior ±{} ppm, ±{} deg/h, ±{} arcsec; "
                 "search box: {}): the truth is not at the centre of the box.\n\n",
                 r.truth_mode == TruthMode::prior ? "drawn from the prior around" : "given, not",
                 r.prior.scale_factor_ppm, r.prior.bias_dph, r.prior.misalignment_arcsec,
                 enum_name(kBoxKindNames, r.box));
  s += "Relative error = |mean - truth| / |truth| (K in ppm, the rest as plain ratios). CRLB: "
       "Cramer-Rao bound at the truth with the gauge fixed; for the individual misalignments it "
       "is std(sum)/2 and holds only for gauge-fixed unbiased estimators (a box-limited swarm "
       "can scatter less in the unobservable direction, not in the sums). The bound is for "
       "estimators "
       "that see only the norm; the turntable method also uses the known attitudes and may beat "
       "it.\n\n";
  for (const auto& m : r.methods) {
    s += fmt::format("## {} - {:.0f} evaluations per run, {:.3f} s wall\n\n", m.name,
                     m.mc.evaluations_per_run, m.mc.wall_s);
    s += "| coef | truth | preset | mean | rel. error | std | RMSE | CRLB | std/CRLB | held by "
         "box |\n";
    s += "|---|---|---|---|---|---|---|---|---|---|\n";
    for (int i = 0; i < kNumCoefficients; ++i) {
      const auto u = static_cast<std::size_t>(i);
      const double held = m.mc.stats.at_bound_fraction[u];
      s += fmt::format(
          "| {}{} | {:.10g} | {:.10g} | {:.10g} | {} | {:.4g} | {:.4g} | {:.4g} | {:.3g} | {} |\n",
          kCoefficientNames[u], unit_suffix(i), r.truth[i], r.preset[i], m.mc.stats.mean[u],
          rel_text(i, m.mc.stats.relative_error[u]), m.mc.stats.std[u], m.mc.stats.rmse[u],
          r.crlb.std_coefficients[u], m.mc.stats.std[u] / r.crlb.std_coefficients[u],
          held > 0.0 ? fmt::format("**{:.0f} %**", 100.0 * held) : std::string("-"));
    }
    const ObservableVector q_true = observable_part(r.truth);
    const ObservableVector q_preset = observable_part(r.preset);
    for (int i = 6; i < kNumObservable; ++i) {
      const double rel = q_true[i] != 0.0
                             ? std::abs(m.observable.mean[i] - q_true[i]) / std::abs(q_true[i])
                             : std::nan("");
      s += fmt::format(
          "| {} (rad) | {:.10g} | {:.10g} | {:.10g} | {} | {:.4g} | {:.4g} | {:.4g} | {:.3g} | |\n",
          kObservableNames[static_cast<std::size_t>(i)], q_true[i], q_preset[i],
          m.observable.mean[i], rel_text(i, rel), m.observable.std[i], m.observable.rmse[i],
          r.crlb.std_observable[i], m.observable.std[i] / r.crlb.std_observable[i]);
    }
    s += "\n";
  }
  return s;
}

std::vector<std::pair<std::string, Figure>> mcs_figures(const McsStudyResult& r) {
  std::vector<std::pair<std::string, Figure>> figs;
  struct Group {
    const char* stem;
    const char* title;
    const char* ylabel;
    int first, last;
  };
  const Group groups[3] = {
      {"fig1_scale_factors", "Scale factors over the Monte Carlo runs (estimate - truth)",
       "bit*h/deg", Kgx, Kgz},
      {"fig2_biases", "Biases over the Monte Carlo runs (estimate - truth)", "deg/h", wxo, wzo},
      {"fig3_misalignments", "Misalignments over the Monte Carlo runs (estimate - truth)", "rad",
       Egxy, Egzy}};
  for (const Group& g : groups) {
    Figure f;
    f.title = g.title;
    f.xlabel = "Monte Carlo run";
    f.ylabel = g.ylabel;
    for (const auto& m : r.methods) {
      for (int i = g.first; i <= g.last; ++i) {
        Series s;
        s.name = fmt::format("{} {}", m.name, kCoefficientNames[static_cast<std::size_t>(i)]);
        s.style = "points";
        for (std::size_t k = 0; k < m.mc.runs.size(); ++k) {
          s.x.push_back(static_cast<double>(k + 1));
          s.y.push_back(m.mc.runs[k].estimate[i] - r.truth[i]);
        }
        f.series.push_back(std::move(s));
      }
    }
    figs.emplace_back(g.stem, std::move(f));
  }
  if (!r.traces.empty()) {
    Figure f;
    f.title = fmt::format("Indicator ({}) vs iteration, phase 1 (K), current-swarm best",
                          to_string(r.indicator));
    f.xlabel = "iteration";
    f.ylabel = r.indicator == IndicatorKind::sigma ? "sigma ((deg/h)^2)" : "rms ((deg/h)^2)";
    f.log_y = false;  // the swarms start at the preset, close to the noise floor
    for (const auto& t : r.traces) {
      Series s;
      s.name = t.method;
      s.style = "linespoints";
      for (const auto& e : t.log) {
        s.x.push_back(e.iteration);
        s.y.push_back(e.current_best);
      }
      f.series.push_back(std::move(s));
    }
    figs.emplace_back("fig4_indicator", std::move(f));
  }
  return figs;
}

std::vector<std::filesystem::path> mcs_figure_paths(const std::filesystem::path& dir,
                                                    bool with_traces) {
  std::vector<std::filesystem::path> p;
  std::vector<std::string> stems = {"fig1_scale_factors", "fig2_biases", "fig3_misalignments"};
  if (with_traces) stems.emplace_back("fig4_indicator");
  for (const auto& s : stems) {
    for (const char* ext : {".csv", ".gp", ".png"}) p.push_back(dir / (s + ext));
  }
  return p;
}

void write_mcs_figures(const McsStudyResult& r, const std::filesystem::path& dir, bool force) {
  for (const auto& [stem, fig] : mcs_figures(r)) write_figure(fig, dir / stem, force);
}

}  // namespace fogcal::report
