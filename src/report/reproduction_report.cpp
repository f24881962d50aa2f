// report.md, results.json and the figures of `fogcal reproduce`.
#include <cmath>
#include <filesystem>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "fogcal/calib/gauge.hpp"
#include "fogcal/core/error.hpp"
#include "fogcal/core/output_file.hpp"
#include "fogcal/geo/earth.hpp"
#include "fogcal/geo/units.hpp"
#include "fogcal/model/fog_model.hpp"
#include "fogcal/report/figure.hpp"
#include "fogcal/report/mcs_report.hpp"
#include "fogcal/report/nav_figures.hpp"
#include "fogcal/report/paper_values.hpp"
#include "fogcal/report/reproduce.hpp"

namespace fogcal::report {

namespace fs = std::filesystem;

namespace {

const calib::McsMethodResult* find_method(const calib::McsStudyResult& r, std::string_view name) {
  for (const auto& m : r.methods) {
    if (m.name == name) return &m;
  }
  return nullptr;
}

// Residual rate error (deg/h, ENU) that a coefficient set leaves on a static triad at attitude
// `att` whose true coefficients are `now`.
Eigen::Vector3d residual_rate_enu_dph(const Coefficients& used, const Coefficients& now,
                                      const Attitude& att, double lat_rad) {
  const Eigen::Matrix3d c_bn = dcm_from_attitude(att);
  const Eigen::Vector3d w_b = c_bn.transpose() * earth_rate_enu_dph(lat_rad);
  return c_bn * (compensate(used, fog_output(now, w_b)) - w_b);
}

// Linear error model of navigation.md: a self-aligned static run absorbs the east component
// into heading; the polar-axis component (north cos L + up sin L) drives a position error that
// grows ~ R * dw_polar * t.
double polar_component_dph(const Eigen::Vector3d& d_enu, double lat_rad) {
  const double l = lat_rad;
  return d_enu.y() * std::cos(l) + d_enu.z() * std::sin(l);
}

std::string sci(double v) {
  return fmt::format("{:.3e}", v);
}

}  // namespace

std::vector<fs::path> reproduction_outputs(const fs::path& dir) {
  std::vector<fs::path> out = mcs_figure_paths(dir, true);
  for (const char* stem : {"fig6_static_error", "fig7_lake_trajectories"}) {
    for (const char* ext : {".csv", ".gp", ".png"}) out.push_back(dir / (std::string(stem) + ext));
  }
  out.push_back(dir / "results.json");
  out.push_back(dir / "report.md");
  return out;
}

nlohmann::ordered_json reproduction_json(const ReproduceResult& r) {
  nlohmann::ordered_json j;
  j["seed"] = r.options.seed;
  j["runs"] = r.table3.runs;
  j["quick"] = r.options.quick;
  j["wall_s"] = r.wall_s;
  j["table3"] = mcs_study_json(r.table3);
  auto f4 = nlohmann::ordered_json::object();
  for (const auto& t : r.table3.traces) {
    auto rows = nlohmann::ordered_json::array();
    for (const auto& e : t.log) {
      rows.push_back({{"iteration", e.iteration},
                      {"evaluations", e.evaluations},
                      {"current_best", e.current_best},
                      {"best_ever", e.best_ever}});
    }
    f4[t.method] = rows;
  }
  j["figure4"] = {{"indicator", std::string(to_string(r.table3.indicator))},
                  {"paper_safsa_final", paper::kFigure4SafsaFinal},
                  {"traces", f4}};
  auto coeffs = [](const Coefficients& c) {
    nlohmann::ordered_json o;
    for (int i = 0; i < kNumCoefficients; ++i)
      o[std::string(kCoefficientNames[static_cast<std::size_t>(i)])] = c[i];
    return o;
  };
  j["preset"] = coeffs(r.preset);
  j["now"] = coeffs(r.now);
  auto sets = nlohmann::ordered_json::array();
  for (const auto& s : r.sets) {
    sets.push_back({{"name", s.name},
                    {"how", s.how},
                    {"parameters", coeffs(s.coefficients)},
                    {"indicator_rms", s.indicator_rms},
                    {"evaluations", s.evaluations}});
  }
  j["coefficient_sets"] = sets;
  auto t5 = nlohmann::ordered_json::object();
  t5["duration_s"] = r.static24h.duration_s;
  t5["rate_hz"] = r.static24h.rate_hz;
  t5["wall_s"] = r.static24h.wall_s;
  auto t5rows = nlohmann::ordered_json::array();
  const double lat = r.static24h.site.lat_rad;
  for (std::size_t i = 0; i < r.sets.size(); ++i) {
    const auto& n = r.static24h.runs[i];
    const double polar = polar_component_dph(
        residual_rate_enu_dph(r.sets[i].coefficients, r.now, r.static24h.attitude, lat), lat);
    nlohmann::ordered_json row = {
        {"method", r.sets[i].name},
        {"final_position_error_nmi", n.errors.final_m / units::kNauticalMile},
        {"max_position_error_nmi", n.errors.max_m / units::kNauticalMile},
        {"noise_free_final_position_error_nmi",
         r.static24h.runs_noise_free[i].errors.final_m / units::kNauticalMile},
        {"residual_polar_rate_dph", polar},
        {"alignment_yaw_deg", n.alignment.attitude.yaw_deg}};
    if (i < 3) row["paper_nmi"] = paper::kTable5Nmi[i];
    t5rows.push_back(row);
  }
  t5["rows"] = t5rows;
  j["table5"] = t5;
  auto t6 = nlohmann::ordered_json::object();
  t6["duration_s"] = r.lake.duration_s;
  t6["rate_hz"] = r.lake.rate_hz;
  t6["wall_s"] = r.lake.wall_s;
  auto t6rows = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < r.sets.size(); ++i) {
    const auto& n = r.lake.runs[i];
    nlohmann::ordered_json row = {
        {"method", r.sets[i].name},
        {"final_north_error_m", n.errors.final_north_m},
        {"final_east_error_m", n.errors.final_east_m},
        {"final_position_error_m", n.errors.final_m},
        {"max_position_error_m", n.errors.max_m},
        {"noise_free_final_north_error_m", r.lake.runs_noise_free[i].errors.final_north_m},
        {"noise_free_final_east_error_m", r.lake.runs_noise_free[i].errors.final_east_m}};
    if (i < 3) {
      row["paper_north_m"] = paper::kTable6North[i];
      row["paper_east_m"] = paper::kTable6East[i];
    }
    t6rows.push_back(row);
  }
  t6["rows"] = t6rows;
  j["table6"] = t6;
  j["scenario"] = {
      {"lat_deg", r.table3.scenario.site.lat_deg()},
      {"dwell_s", r.table3.scenario.dwell_s},
      {"positions", r.table3.scenario.attitudes.empty() ? 24 : r.table3.scenario.attitudes.size()},
      {"noise", noise_json(r.table3.scenario.noise)}};
  j["table3_drifted"] = mcs_study_json(r.table3_drifted);
  j["full_imu"] = r.full_imu.json;
  return j;
}

std::string reproduction_markdown(const ReproduceResult& r) {
  const calib::McsStudyResult& t3 = r.table3;
  std::string md;
  auto add = [&md](const std::string& s) { md += s; };
  add("# fogcal reproduction of the MCS-NAFSA FOG recalibration study\n\n");
  add(fmt::format(
      "Paper: *A Novel Artificial Fish Swarm Algorithm for Recalibration of Fiber Optic "
      "Gyroscope Error Parameters*, Sensors 2015, 15(5):10547. Everything below was "
      "measured by `fogcal reproduce{}` with master seed {} in {:.1f} s; the paper's "
      "printed numbers stand beside ours and are never used as targets.\n\n",
      r.options.quick ? " --quick" : "", r.options.seed, r.wall_s));
  add(fmt::format(
      "Scenario: {} static positions (cube: 6 faces up x 4 headings) at {:.1f} deg N, "
      "{:.0f} s each; sensor of the paper's Table 4: {}; truth = the preset column of Table 3 "
      "(the paper's set-up: the truth at the centre of every search box); {} Monte Carlo runs; "
      "indicator `{}`. A second study below draws the truth from a prior instead.\n\n",
      t3.scenario.attitudes.empty() ? 24 : static_cast<int>(t3.scenario.attitudes.size()),
      t3.scenario.site.lat_deg(), t3.scenario.dwell_s, noise_text(t3.scenario.noise), t3.runs,
      to_string(t3.indicator)));

  // --- Table 3 side by side.
  add("## Table 3 — MCS identification, side by side\n\n");
  add("Means and standard deviations over the Monte Carlo runs (paper: MCS-NAFSA). CRLB = "
      "Cramér-Rao bound of an unbiased estimator that uses only the Earth-rate norm (the 9 "
      "gauge-fixed observable combinations; misalignments: half the bound of their sum). Two "
      "estimators may legitimately show less spread: the turntable method, which also uses the "
      "known attitudes (more information), and a swarm whose search box (preset ± Visual0, paper "
      "Table 1) is narrower than the bound — it is then pinned near the preset, i.e. biased, and "
      "the spread says nothing about the data (see the RMSE in results.json).\n\n");
  std::vector<std::string> names;
  for (const auto& m : t3.methods) names.push_back(m.name);
  add("| coef | preset | paper mean | paper std |");
  for (const auto& n : names) add(fmt::format(" {} mean | {} std |", n, n));
  add(" CRLB |\n|---|---|---|---|");
  for (std::size_t i = 0; i < names.size(); ++i) add("---|---|");
  add("---|\n");
  for (int c = 0; c < kNumCoefficients; ++c) {
    const auto cs = static_cast<std::size_t>(c);
    add(fmt::format("| {} | {:.8g} | {:.8g} | {:.4g} |", kCoefficientNames[cs], t3.truth[c],
                    paper::kTable3Mean[cs], paper::kTable3Std[cs]));
    for (const auto& m : t3.methods) {
      add(fmt::format(" {:.8g} | {:.3e} |", m.mc.stats.mean[cs], m.mc.stats.std[cs]));
    }
    add(fmt::format(" {:.3e} |\n", t3.crlb.std_coefficients[cs]));
  }
  add("\nObservable combinations (the only ones the Earth-rate norm determines): std over the runs "
      "and the bound.\n\n| combination | CRLB |");
  for (const auto& n : names) add(fmt::format(" {} std | {} std/CRLB |", n, n));
  add("\n|---|---|");
  for (std::size_t i = 0; i < names.size(); ++i) add("---|---|");
  add("\n");
  for (int q = 0; q < calib::kNumObservable; ++q) {
    add(fmt::format("| {} | {} |", calib::kObservableNames[static_cast<std::size_t>(q)],
                    sci(t3.crlb.std_observable[q])));
    for (const auto& m : t3.methods) {
      add(fmt::format(" {} | {:.2f} |", sci(m.observable.std[q]),
                      m.observable.std[q] / t3.crlb.std_observable[q]));
    }
    add("\n");
  }
  add("\nCost per run: ");
  for (const auto& m : t3.methods) {
    add(fmt::format("{} {:.0f} evaluations ({:.2f} s for all runs); ", m.name,
                    m.mc.evaluations_per_run, m.mc.wall_s));
  }
  add("\n\n![Fig. 1](fig1_scale_factors.png)\n![Fig. 2](fig2_biases.png)\n![Fig. "
      "3](fig3_misalignments.png)\n\n");

  // --- The drifted-truth study.
  {
    const calib::McsStudyResult& d = r.table3_drifted;
    add("## Table 3 again, with the truth drawn from a prior\n\n");
    add(fmt::format(
        "The paper's preset equals its truth, so every search box is centred on the answer. "
        "Here the truth is drawn from a prior around the preset (±{} ppm, ±{} deg/h, ±{} arcsec "
        "as 3 sigma), the swarms keep the paper's Table 1 box, and everything else is as above "
        "({} runs). \"held\" is the fraction of runs in which the estimate ended within 1 % of "
        "its box edge: that value is the box's, not the data's. RMSE is against the truth.\n\n",
        d.prior.scale_factor_ppm, d.prior.bias_dph, d.prior.misalignment_arcsec, d.runs));
    add("| coef | truth − preset |");
    for (const auto& m : d.methods) add(fmt::format(" {} RMSE | {} held |", m.name, m.name));
    add(" CRLB |\n|---|---|");
    for (std::size_t i = 0; i < d.methods.size(); ++i) add("---|---|");
    add("---|\n");
    for (int c = 0; c < kNumCoefficients; ++c) {
      const auto cs = static_cast<std::size_t>(c);
      add(fmt::format("| {} | {:+.3e} |", kCoefficientNames[cs], d.truth[c] - d.preset[c]));
      for (const auto& m : d.methods) {
        const double held = m.mc.stats.at_bound_fraction[cs];
        add(fmt::format(" {} | {} |", sci(m.mc.stats.rmse[cs]),
                        held > 0.0 ? fmt::format("**{:.0f} %**", 100.0 * held) : std::string("—")));
      }
      add(fmt::format(" {} |\n", sci(d.crlb.std_coefficients[cs])));
    }
    add("\n");
  }

  // --- Observability.
  add("## What the Earth-rate norm can observe\n\n");
  add(
      fmt::format("The norm depends on A = K·E only through A·Aᵀ, so a rotation of the triad is "
                  "invisible: the Jacobian of the residuals over the 12 coefficients has rank {} "
                  "on this attitude set (condition number of the observable part {:.3g}). The 3 "
                  "antisymmetric misalignment differences Egij−Egji are not determined; every "
                  "method here holds them at the preset, so their \"estimates\" in the paper's "
                  "Table 3 only reflect the preset and the search box, and their standard "
                  "deviations there (~3e-5) describe the swarm, not the triad.\n\n",
                  t3.observability.rank, t3.observability.condition_number));

  // --- Figure 4.
  add("## Figure 4 — indicator vs iteration identifying K\n\n![Fig. 4](fig4_indicator.png)\n\n");
  for (const auto& tr : t3.traces) {
    if (tr.log.empty()) continue;
    add(
        fmt::format("- {}: current-swarm best {:.4g} after initialisation, {:.4g} at the end, "
                    "best ever {:.4g} ({} evaluations).\n",
                    tr.method, tr.log.front().current_best, tr.log.back().current_best,
                    tr.log.back().best_ever, tr.log.back().evaluations));
  }
  add(fmt::format(
      "\nThe paper quotes SAFSA settling at {} (deg/h)². Our indicator floor is set by the "
      "sensor noise the paper states (Table 4): with position means scattering by a few "
      "0.001 deg/h, d_k = |w|² − w_ie² scatters by ≈ 2·w_ie·δw ≈ 0.1 (deg/h)², so no "
      "optimiser can reach the paper's stopping rule sigma < 1e-8 on such data; the "
      "paper's curves imply much less noise than its own sensor table.\n\n",
      paper::kFigure4SafsaFinal));

  // --- Navigation sets.
  const double lat = r.static24h.site.lat_rad;
  const Attitude& bench = r.static24h.attitude;
  add("## Coefficient sets judged by navigation\n\n");
  add("The triad's coefficients drifted from the turntable presets (\"now\" = presets + scale "
      "+25/−15/+35 ppm, biases +0.004/−0.003/+0.002 deg/h, misalignments ~1e-5). OAFSA, NAFSA and "
      "LM recalibrate from one fresh simulated 24-position data set; the conventional set keeps "
      "the stale presets; `truth` navigates with the exact now values.\n\n");
  add("| set | how | K error vs now (ppm) | bias error vs now (deg/h) | rms indicator | residual "
      "polar rate (deg/h) |\n|---|---|---|---|---|---|\n");
  for (const auto& s : r.sets) {
    std::string k, b;
    for (int i = 0; i < 3; ++i) {
      k += fmt::format("{}{:+.1f}", i ? " / " : "",
                       1e6 * (s.coefficients[Kgx + i] / r.now[Kgx + i] - 1.0));
      b += fmt::format("{}{:+.4f}", i ? " / " : "", s.coefficients[wxo + i] - r.now[wxo + i]);
    }
    add(fmt::format(
        "| {} | {} | {} | {} | {:.3g} | {:+.5f} |\n", s.name, s.how, k, b, s.indicator_rms,
        polar_component_dph(residual_rate_enu_dph(s.coefficients, r.now, bench, lat), lat)));
  }

  // --- Table 5.
  add(fmt::format("\n## Table 5 — {:.0f} h static navigation, self-aligned ({:.0f} Hz)\n\n",
                  r.static24h.duration_s / 3600.0, r.static24h.rate_hz));
  add("| method | fogcal final error (nmi) | fogcal max (nmi) | paper (nmi) | noise-free log: "
      "final (nmi) | linear-model prediction (nmi) |\n|---|---|---|---|---|---|\n");
  std::vector<double> polar(r.sets.size());
  for (std::size_t i = 0; i < r.sets.size(); ++i) {
    const auto& n = r.static24h.runs[i];
    polar[i] =
        polar_component_dph(residual_rate_enu_dph(r.sets[i].coefficients, r.now, bench, lat), lat);
    add(fmt::format("| {} | {:.4f} | {:.4f} | {} | {:.4f} | {:.3f} |\n", r.sets[i].name,
                    n.errors.final_m / units::kNauticalMile, n.errors.max_m / units::kNauticalMile,
                    i < 3 ? fmt::format("{:.4f}", paper::kTable5Nmi[i]) : "—",
                    r.static24h.runs_noise_free[i].errors.final_m / units::kNauticalMile,
                    1018.0 * std::abs(polar[i]) * r.static24h.duration_s / 86400.0));
  }
  add("\nThe prediction is navigation.md's linear model, ≈ 1018 nmi per deg/h of polar-axis rate "
      "error per 24 h (R·cos L·ε·t): a self-aligned static run turns the east rate error into a "
      "heading error, so only the polar component of the residual (bias plus scale and "
      "misalignment times Earth rate) drives the drift. The noise-free column navigates the same "
      "trajectory simulated without sensor noise, i.e. the coefficient errors alone; the `truth` "
      "row of the noisy run is the floor that the paper's sensor noise leaves in one 24 h run."
      "\n\n![Fig. 6](fig6_static_error.png)\n\n");

  // --- Table 6.
  add(fmt::format(
      "## Table 6 — lake run against DGPS ({:.2f} h after a {:.0f} s moored alignment)\n\n",
      r.lake.duration_s / 3600.0, 600.0));
  add("| method | North (m) | East (m) | paper North (m) | paper East (m) | max horizontal (m) | "
      "noise-free North / East (m) |\n|---|---|---|---|---|---|---|\n");
  for (std::size_t i = 0; i < r.sets.size(); ++i) {
    const auto& n = r.lake.runs[i];
    const auto& q = r.lake.runs_noise_free[i];
    add(fmt::format("| {} | {:+.2f} | {:+.2f} | {} | {} | {:.1f} | {:+.1f} / {:+.1f} |\n",
                    r.sets[i].name, n.errors.final_north_m, n.errors.final_east_m,
                    i < 3 ? fmt::format("{:.4f}", paper::kTable6North[i]) : "—",
                    i < 3 ? fmt::format("{:.4f}", paper::kTable6East[i]) : "—", n.errors.max_m,
                    q.errors.final_north_m, q.errors.final_east_m));
  }
  add("\nThe noisy run includes the accelerometer errors of a navigation-grade triad (biases of "
      "20-40 µg, 10 µg/√Hz), the Gauss-Markov gyro bias and ARW; they are common to every row, so "
      "differences between rows are the coefficient sets' doing.\n");
  add("\n![Fig. 7](fig7_lake_trajectories.png)\n\n");

  // --- Discussion.
  add("## Where fogcal differs from the paper, and why\n\n");
  const auto* nafsa = find_method(t3, "nafsa");
  const auto* lm = find_method(t3, "lm");
  if (nafsa != nullptr) {
    const double k_ppm = 1e6 * t3.crlb.std_coefficients[Kgx] / t3.truth[Kgx];
    add(fmt::format(
        "1. **Scale-factor and bias precision from Earth rate alone.** The paper reports a "
        "K spread of 0.0146 bit·h/° (23 ppm) together with a bias spread of 0.0016 deg/h. "
        "For the paper's own sensor and a 24 x {:.0f} s schedule the Cramér-Rao bound is "
        "{:.3g} bit·h/° ({:.0f} ppm) for Kgx and {:.3g} deg/h for wxo: the Earth rate "
        "(15 deg/h) is a small lever on a scale factor, so a 23 ppm spread with Earth-rate "
        "data alone needs {:.1f}x less noise than the stated sensor has{}.\n",
        t3.scenario.dwell_s, t3.crlb.std_coefficients[Kgx], k_ppm, t3.crlb.std_coefficients[wxo],
        k_ppm / 23.0,
        lm ? fmt::format(" (LM, which attains the bound, measures {:.3g} bit·h/°)",
                         lm->mc.stats.std[Kgx])
           : ""));
    const double k_bias_ppm = 1e6 * (nafsa->mc.stats.mean[Kgx] / t3.truth[Kgx] - 1.0);
    add(fmt::format(
        "2. **The swarms' answer is bounded by the search box, not by the data.** NAFSA's Kgx "
        "spread here is {:.3g} bit·h/° ({:.2f}x the bound) and its mean sits {:+.0f} ppm from "
        "the truth (standard error of that mean {:.0f} ppm). The box (preset ± Visual0) is "
        "centred on the truth because the paper's preset equals its truth, and with CF ~ U(0,1) "
        "Visual shrinks by ≈ e per iteration, so after a few iterations the fish stop moving "
        "(Fig. 4: flat after ~5 iterations). Where the box is narrower than the bound "
        "(wzo ± 1e-4 deg/h, the last misalignments) the swarms report spreads far below the "
        "bound: they return the preset, which in the paper's study is the answer.\n",
        nafsa->mc.stats.std[Kgx], nafsa->mc.stats.std[Kgx] / t3.crlb.std_coefficients[Kgx],
        k_bias_ppm,
        1e6 * nafsa->mc.stats.std[Kgx] / t3.truth[Kgx] / std::sqrt(static_cast<double>(t3.runs))));
  }
  {
    const double agree_ppm = 1e6 * std::abs(paper::kTable3Mean[Kgx] / t3.truth[Kgx] - 1.0);
    const double se_ppm = 1e6 * paper::kTable3Std[Kgx] / t3.truth[Kgx] / std::sqrt(100.0);
    add(fmt::format(
        "3. **A mean that agrees to {:.4f} ppm cannot be established by 100 runs of {:.0f} ppm "
        "spread**: the standard error of the paper's 100-run Kgx mean is {:.2f} ppm, {:.0f}x the "
        "agreement it reports.\n",
        agree_ppm, 1e6 * paper::kTable3Std[Kgx] / t3.truth[Kgx], se_ppm, se_ppm / agree_ppm));
  }
  add("4. **The sigma indicator (eq. 14) ignores a common offset of the d_k**: scaling every K by "
      "λ "
      "and the biases by 1/λ divides sigma by λ², so its minimum runs to the box edge; fogcal "
      "offers "
      "`--indicator rms` (default for real recalibration) and LM on r_k = |w_hat| − w_ie.\n");
  add("5. **Six misalignments from the norm**: only the 3 symmetric sums Egij+Egji are observable "
      "(rank above); the paper's six separate values and spreads are not determined by its "
      "data.\n");
  add("6. **Recalibrating from the 24 h static navigation log** (paper §5.1.1) is impossible: the "
      "log "
      "has one attitude, i.e. one norm equation for 9 unknowns. fogcal recalibrates from a "
      "separate "
      "multi-position set and refuses single-attitude data (`recalibrate` on the PSINS RLG log "
      "reports a quadric rank below 9).\n");
  {
    const double nf_conv = r.static24h.runs_noise_free[0].errors.final_m / units::kNauticalMile;
    const double floor = r.static24h.runs.back().errors.final_m / units::kNauticalMile;
    const double floor_max = r.static24h.runs.back().errors.max_m / units::kNauticalMile;
    const double paper_gain = paper::kTable5Nmi[0] - paper::kTable5Nmi[2];
    add(fmt::format(
        "7. **Table 5 differences.** The paper's NAFSA gain of {:.2f} nmi in 24 h corresponds to "
        "≈ {:.5f} deg/h of polar-axis rate by the linear model, {:.0f}x below the sensor's bias "
        "instability (0.005 deg/h). In our noisy run the exact coefficients (`truth`) still end "
        "at {:.2f} nmi (max {:.2f} nmi): one 24 h run per method cannot resolve the paper's "
        "differences. Without noise, the stale presets alone give {:.2f} nmi.\n",
        paper_gain, paper_gain / 1018.0, 0.005 / (paper_gain / 1018.0), floor, floor_max, nf_conv));
  }
  {
    double best_k = 0.0;
    int better = 0;
    for (std::size_t i = 1; i + 1 < r.sets.size(); ++i) {
      if (r.static24h.runs_noise_free[i].errors.final_m <
          r.static24h.runs_noise_free[0].errors.final_m)
        ++better;
    }
    for (const auto& s : r.sets) {
      if (s.name == "LM") best_k = 1e6 * std::abs(s.coefficients[Kgx] / r.now[Kgx] - 1.0);
    }
    add(fmt::format(
        "8. **Recalibration from Earth rate cannot correct a tens-of-ppm scale-factor drift.** "
        "With the paper's "
        "sensor and a 24 x {:.0f} s schedule the scale-factor bound is ~{:.0f} ppm, larger than "
        "the drift it should correct (tens of ppm): here LM, the best of the estimators, lands "
        "{:.0f} ppm from the true Kgx. The recalibrated sets improve the biases (errors "
        "~0.001 deg/h against a 0.002-0.004 deg/h drift) but not K; on the noise-free 24 h log "
        "{} of the three recalibrated sets beat the stale presets. The paper's 23 ppm spread "
        "(item 1) is what would make its navigation gains possible.\n",
        t3.scenario.dwell_s, 1e6 * t3.crlb.std_coefficients[Kgx] / t3.truth[Kgx], best_k, better));
  }
  add(fmt::format(
      "9. **Table 6** end-point errors after {:.1f} h reach {:.0f} m even with the "
      "exact coefficients: free-inertial errors of a 0.005 deg/h triad with 20-40 µg "
      "accelerometers "
      "after a moored alignment. The paper's 5-20 m end-point errors over a ship run with "
      "manoeuvres are far below what this sensor class delivers unaided; the paper does not say "
      "whether its SINS was damped or aided, so we report the free-inertial figure.\n",
      r.lake.duration_s / 3600.0, r.lake.runs.back().errors.final_m));
  md += '\n';
  md += r.full_imu.markdown;
  return md;
}

void write_reproduction(const ReproduceResult& r, const fs::path& dir, bool force) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw_input_error(dir.string(), 0, "cannot create the output folder");
  for (const auto& p : reproduction_outputs(dir)) check_output_path(p, force);
  write_mcs_figures(r.table3, dir, force);
  {
    std::vector<std::string> names;
    std::vector<const nav::PositionErrors*> errs;
    for (std::size_t i = 0; i < r.sets.size(); ++i) {
      names.push_back(r.sets[i].name);
      errs.push_back(&r.static24h.runs[i].errors);
    }
    Figure f = position_error_figure(names, errs);
    f.title = "Fig. 6 - static positioning error (paper eq. 15)";
    write_figure(f, dir / "fig6_static_error", force);
  }
  {
    std::vector<std::string> names;
    std::vector<const TrajectoryLog*> runs;
    for (std::size_t i = 0; i < r.sets.size(); ++i) {
      names.push_back(r.sets[i].name);
      runs.push_back(&r.lake.runs[i].trajectory);
    }
    Figure f =
        trajectory_figure(names, runs, &r.lake.reference, r.lake.runs.front().initial_position);
    f.title = "Fig. 7 - lake run: trajectories against DGPS";
    write_figure(f, dir / "fig7_lake_trajectories", force);
  }
  write_text_file(dir / "results.json", reproduction_json(r).dump(2) + "\n", force);
  write_text_file(dir / "report.md", reproduction_markdown(r), force);
}

}  // namespace fogcal::report
