// report.md, report.html, results.json and the figures of `fogcal reproduce`: one Document
// (report/document.hpp) built section by section, rendered as Markdown and as HTML.
#include <cmath>
#include <filesystem>
#include <functional>

#include <fmt/format.h>
#include <tbb/parallel_for.h>
#include <nlohmann/json.hpp>

#include "fogcal/core/error.hpp"
#include "fogcal/core/output_file.hpp"
#include "fogcal/geo/earth.hpp"
#include "fogcal/geo/units.hpp"
#include "fogcal/report/build_info.hpp"
#include "fogcal/report/document.hpp"
#include "fogcal/report/figure.hpp"
#include "fogcal/report/judge_report.hpp"
#include "fogcal/report/mcs_report.hpp"
#include "fogcal/report/paper_values.hpp"
#include "fogcal/report/reproduce.hpp"

namespace fogcal::report {

namespace fs = std::filesystem;

namespace {

constexpr const char* kStaticFigure = "fig6_static.png";
constexpr const char* kStaticSetsFigure = "fig6b_static_sets.png";
constexpr const char* kLakeFigure = "fig7_lake.png";
constexpr const char* kLakeSetsFigure = "fig7b_lake_sets.png";
constexpr const char* kDriftedSuffix = "_drifted";
constexpr double kDaySeconds = 86400.0;
constexpr double kRateTolerance = 0.01;  // the "< 1 %"

// navigation.md's linear model: a polar-axis rate error of 1 deg/h moves a self-aligned static
// run by R cos L per radian of Earth-axis rotation: this many nmi per 24 h.
double polar_nmi_per_dph_per_day(double lat_rad) {
  return wgs84::kA * std::cos(lat_rad) * units::kDph * kDaySeconds / units::kNauticalMile;
}

double ppm_of(double v, double ref) {
  return 1e6 * v / std::abs(ref);
}

std::string g3(double v) {
  return std::isfinite(v) ? fmt::format("{:.3g}", v) : std::string("—");
}

double nmi(double m) {
  return m / units::kNauticalMile;
}

// "0.62 [0.44, 0.77]" for P(a ends closer than b).
std::string p_text(const judge::JudgeResult& r, const std::string& a, const std::string& b) {
  if (const auto* p = r.pair(a, b)) {
    return fmt::format("{:.2f} [95 %: {:.2f}, {:.2f}]", p->p_a_better, p->ci_low, p->ci_high);
  }
  if (const auto* p = r.pair(b, a)) {
    return fmt::format("{:.2f} [95 %: {:.2f}, {:.2f}]", 1.0 - p->p_a_better, 1.0 - p->ci_high,
                       1.0 - p->ci_low);
  }
  return "—";
}

std::string quick_flag(const ReproduceResult& r) {
  return r.options.quick ? " (--quick: fewer runs, no sample-rate check)" : "";
}

// --- Sections -------------------------------------------------------------------------------

void section_stamp(Document& doc, const ReproduceResult& r) {
  doc.paragraph(fmt::format(
      "**{}**; command `{}`; master seed {}; {} Table 3 runs per study, {} navigation "
      "realisations per experiment; {:.1f} s wall{}.",
      version_line(), r.options.command_line.empty() ? "fogcal reproduce" : r.options.command_line,
      r.options.seed, r.table3.runs, r.static24h.runs, r.wall_s, quick_flag(r)));
  doc.paragraph(
      "Paper: *A Novel Artificial Fish Swarm Algorithm for Recalibration of Fiber Optic "
      "Gyroscope Error Parameters*, Sensors 2015, 15(5):10547. Every number below was measured "
      "by the command above; the paper's printed numbers stand beside ours and are never used as "
      "targets. Names follow the paper: *conventional* is the turntable calibration; the stale "
      "presets of the last calibration are a set of their own.");
}

void section_summary(Document& doc, const ReproduceResult& r) {
  doc.heading(2, "Summary");
  std::vector<std::string> items;
  const calib::McsStudyResult& d = r.table3_drifted;
  const auto* lm = d.find("lm");
  const auto* nafsa = d.find("nafsa");
  if (lm != nullptr && nafsa != nullptr) {
    items.push_back(fmt::format(
        "**Least squares reaches the Cramér-Rao bound; the swarms do not.** With a drifted truth "
        "(the box not centred on it), LM's RMSE is {:.2f}, {:.2f} and {:.2f} times the bound for "
        "Kgx, wxo and Egxy+Egyx; NAFSA's {:.2f}, {:.2f} and {:.2f} (Figs. 1-3 drifted, [tables]"
        "(#monte-carlo-identification-drifted-truth)).",
        lm->mc.stats.rmse[Kgx] / d.crlb.std_coefficients[Kgx],
        lm->mc.stats.rmse[wxo] / d.crlb.std_coefficients[wxo],
        lm->observable.rmse[6] / d.crlb.std_observable[6],
        nafsa->mc.stats.rmse[Kgx] / d.crlb.std_coefficients[Kgx],
        nafsa->mc.stats.rmse[wxo] / d.crlb.std_coefficients[wxo],
        nafsa->observable.rmse[6] / d.crlb.std_observable[6]));
  }
  if (const auto* n = r.table3.find("nafsa")) {
    int held = 0;
    for (double f : n->mc.stats.at_bound_fraction) held += f > 0.5 ? 1 : 0;
    items.push_back(fmt::format(
        "**In the paper's set-up the swarms are held by their boxes.** With the truth at the "
        "centre of the paper's Table 1 box, NAFSA ends within 1 % of a box edge in more than "
        "half of the runs for {} of the 12 coefficients (wzo: {:.0f} % of the runs); its spread "
        "there is the box's (open markers in Figs. 1-3).",
        held, 100.0 * n->mc.stats.at_bound_fraction[wzo]));
  }
  const double k_paper_ppm = ppm_of(paper::kTable3Std[Kgx], r.preset[Kgx]);
  const double k_crlb_ppm = ppm_of(r.table3.crlb.std_coefficients[Kgx], r.table3.truth[Kgx]);
  items.push_back(fmt::format(
      "**The paper's scale-factor spread is below what its data allow.** Its Kgx spread of "
      "{:.0f} ppm is {:.1f} times smaller than the Cramér-Rao bound ({:.0f} ppm) of Earth-rate "
      "data from its own sensor (24 × {:.0f} s).",
      k_paper_ppm, k_crlb_ppm / k_paper_ppm, k_crlb_ppm, r.table3.scenario.dwell_s));
  items.push_back(fmt::format(
      "**Only {} combinations are observable**: the Earth-rate norm cannot see a rotation of "
      "the triad, so the three antisymmetric misalignment differences are not determined.",
      r.table3.observability.rank));
  const judge::JudgeResult& s = r.static24h;
  if (const auto* truth = s.find("truth")) {
    items.push_back(fmt::format(
        "**One 24 h run cannot decide which set navigates better.** With the exact "
        "coefficients the 24 h static error ranges over {:.2f}-{:.2f} nmi (5-95 % of {} noise "
        "realisations) — the noise floor of the flicker bias instability. Over the realisations "
        "P(NAFSA ends closer than conventional) = {}, P(NAFSA closer than the stale preset) = {} "
        "([Table 5](#table-5-24-h-static-navigation)).",
        nmi(truth->final_error_m.p5), nmi(truth->final_error_m.p95), s.runs,
        p_text(s, "NAFSA", "conventional"), p_text(s, "NAFSA", "stale preset")));
  }
  const judge::JudgeResult& l = r.lake;
  if (const auto* truth = l.find("truth")) {
    items.push_back(fmt::format(
        "**The lake run**: with the exact coefficients the end-point error is {:.0f} m median "
        "({:.0f}-{:.0f} m); P(NAFSA ends closer than conventional) = {} "
        "([Table 6](#table-6-lake-run-against-dgps)).",
        truth->final_error_m.p50, truth->final_error_m.p5, truth->final_error_m.p95,
        p_text(l, "NAFSA", "conventional")));
  }
  doc.list(items);
}

void section_scenario(Document& doc, const ReproduceResult& r) {
  const calib::McsStudyResult& t3 = r.table3;
  doc.heading(2, "Scenario");
  doc.paragraph(fmt::format(
      "{} static positions (cube: 6 faces up × 4 headings) at {:.1f}° N, {:.0f} s each; sensor of "
      "the paper's Table 4: {}. Study 1 (the paper's set-up): truth = the preset column of Table "
      "3, the paper's Table 1 search box and sigma indicator. Study 2: the same with the truth "
      "drawn from the prior, so that it is not at the centre of the box.",
      t3.observability.positions, t3.scenario.site.lat_deg(), t3.scenario.dwell_s,
      noise_text(t3.scenario.noise)));
}

void section_table3_paper(Document& doc, const ReproduceResult& r) {
  const calib::McsStudyResult& t3 = r.table3;
  doc.heading(2, "Table 3 beside the paper");
  doc.paragraph(fmt::format(
      "The paper's MCS-NAFSA means and standard deviations over {} runs beside fogcal's NAFSA "
      "and LM in the paper's set-up (truth = preset), each coefficient in its own unit.",
      paper::kTable3Runs));
  const auto* nafsa = t3.find("nafsa");
  const auto* lm = t3.find("lm");
  Table t;
  t.header = {"coefficient",      "unit",           "preset = truth",
              "paper mean",       "paper std",      "fogcal NAFSA mean",
              "fogcal NAFSA std", "fogcal LM RMSE", "CRLB"};
  for (int i = 0; i < kNumCoefficients; ++i) {
    const auto u = static_cast<std::size_t>(i);
    t.rows.push_back(
        {std::string(kCoefficientNames[u]), i <= Kgz ? "bit·h/°" : std::string(coefficient_unit(i)),
         fmt::format("{:.10g}", t3.truth[i]), fmt::format("{:.10g}", paper::kTable3Mean[u]),
         g3(paper::kTable3Std[u]), nafsa ? fmt::format("{:.10g}", nafsa->mc.stats.mean[u]) : "—",
         nafsa ? g3(nafsa->mc.stats.std[u]) : "—", lm ? g3(lm->mc.stats.rmse[u]) : "—",
         g3(t3.crlb.std_coefficients[u])});
  }
  doc.table(std::move(t));
}

void section_study(Document& doc, const calib::McsStudyResult& study, const std::string& title,
                   const std::string& suffix) {
  doc.heading(2, title);
  add_mcs_tables(doc, study, 3);
  const char* captions[3] = {"scale factors", "biases", "misalignments"};
  const char* stems[3] = {"fig1_scale_factors", "fig2_biases", "fig3_misalignments"};
  for (int g = 0; g < 3; ++g) {
    doc.figure(
        std::string(stems[g]) + suffix + ".png",
        fmt::format("Fig. {} ({}): {} estimate errors. Box plot (quartiles, whiskers 1.5 IQR) "
                    "and the runs beside it per method; grey: Cramér-Rao bound ±1σ; short "
                    "lines: ±RMSE; dashed: search-box edges; open markers: runs held by the "
                    "box.",
                    g + 1, title, captions[g]));
  }
}

void section_observability(Document& doc, const ReproduceResult& r) {
  const calib::McsStudyResult& t3 = r.table3;
  doc.heading(2, "What the Earth-rate norm can observe");
  doc.paragraph(fmt::format(
      "The norm depends on A = K·E only through A·Aᵀ, so a rotation of the triad is invisible: "
      "the Jacobian of the residuals over the 12 coefficients has rank {} on this attitude set "
      "(condition number of the observable part {:.3g}). The 3 antisymmetric misalignment "
      "differences Egij−Egji are not determined; every method here holds them at the preset, "
      "so their \"estimates\" in the paper's Table 3 reflect the preset and the search box.",
      t3.observability.rank, t3.observability.condition_number));
}

void section_figure4(Document& doc, const ReproduceResult& r) {
  const calib::McsStudyResult& t3 = r.table3;
  doc.heading(2, "Figure 4 — indicator vs iteration identifying K");
  doc.figure("fig4_indicator.png",
             "Fig. 4: phase-1 indicator of the current swarm's best vs iteration, realisation 0.");
  std::vector<std::string> items;
  for (const auto& tr : t3.traces) {
    if (tr.log.empty()) continue;
    items.push_back(fmt::format(
        "{}: current-swarm best {:.4g} (°/h)² after initialisation, {:.4g} at the end, best ever "
        "{:.4g} ({} evaluations).",
        tr.method, tr.log.front().current_best, tr.log.back().current_best, tr.log.back().best_ever,
        tr.log.back().evaluations));
  }
  if (!items.empty()) doc.list(items);
  doc.paragraph(fmt::format(
      "The paper quotes SAFSA settling at {} (°/h)². Our indicator floor is set by the sensor "
      "noise the paper states (Table 4): with position means scattering by a few 0.001 °/h, "
      "d_k = |w|² − w_ie² scatters by ≈ 2·w_ie·δw ≈ 0.1 (°/h)², so no optimiser can reach the "
      "paper's stopping rule sigma < 1e-8 on such data.",
      paper::kFigure4SafsaFinal));
}

void section_sets(Document& doc, const ReproduceResult& r) {
  doc.heading(2, "Coefficient sets judged by navigation");
  doc.paragraph(
      "The triad's coefficients drifted from the turntable presets (\"now\" = presets + scale "
      "+25/−15/+35 ppm, biases +0.004/−0.003/+0.002 °/h, misalignments ~1e-5). One fresh "
      "simulated 24-position data set of the drifted triad is calibrated by the conventional "
      "turntable method (it knows the attitudes) and recalibrated by OAFSA, NAFSA and LM; the "
      "stale presets are kept as they were; *truth* navigates with the exact now values. Each "
      "set's uncertainty (propagated by the linear model below) is its method's error "
      "covariance over the drifted-truth study.");
  Table t;
  t.header = {"set",
              "how",
              "K error vs now (ppm)",
              "bias error vs now (°/h)",
              "rms indicator ((°/h)²)",
              "uncertainty"};
  for (const auto& s : r.sets) {
    const Coefficients& c = s.set.coefficients.gyro;
    std::string k, b;
    for (int i = 0; i < 3; ++i) {
      k += fmt::format("{}{:+.1f}", i ? " / " : "",
                       ppm_of(c[Kgx + i] - r.now[Kgx + i], r.now[Kgx + i]));
      b += fmt::format("{}{:+.4f}", i ? " / " : "", c[wxo + i] - r.now[wxo + i]);
    }
    t.rows.push_back(
        {s.set.name, s.how, k, b, g3(s.indicator_rms),
         s.set.covariance ? "method's Monte Carlo error covariance" : "none (a fixed set)"});
  }
  doc.table(std::move(t));
}

// The judge's table with the paper's column for each set it has.
Table with_paper_column(Table t, const std::string& header,
                        const std::function<std::string(const paper::NavigationRow&)>& value) {
  t.header.push_back(header);
  for (auto& row : t.rows) {
    const paper::NavigationRow* p = paper::navigation_row(row.front());
    row.push_back(p != nullptr ? value(*p) : "—");
  }
  return t;
}

void section_table5(Document& doc, const ReproduceResult& r) {
  const judge::JudgeResult& s = r.static24h;
  doc.heading(2, "Table 5 — 24 h static navigation", "table-5-24-h-static-navigation");
  doc.paragraph(fmt::format(
      "`fogcal judge` on the static bench: {} noise realisations of {:.1f} h navigation at {:.0f} "
      "Hz after a {:.0f} s {} alignment, every realisation navigated with every set; errors "
      "against the start position. The linear model (nav/error_sensitivity.hpp) predicts the "
      "coefficients' part alone from each set's coefficient error and propagates its "
      "covariance; the noise-free column navigates the same trajectory simulated without "
      "sensor noise.",
      s.runs, s.duration_s / units::kHour, s.rate_hz, judge::kAlignS, s.alignment));
  doc.table(with_paper_column(judge_table(s), "paper (nmi)", [](const paper::NavigationRow& p) {
    return fmt::format("{:.4f}", p.table5_nmi);
  }));
  doc.paragraph(
      "How often each set ends closer to the start than each other, over the same "
      "realisations (paired), with the 95 % Wilson interval:");
  doc.table(judge_pairwise_table(s));
  doc.figure(kStaticFigure,
             "Fig. 6: static positioning error per coefficient set: the median over the noise "
             "realisations (horizontal, North, East) in front of the truth's 5-95 % band (the "
             "noise floor), and the final errors per set (box plot and realisations; dashed: the "
             "linear model's prediction from the coefficients alone).");
  doc.figure(kStaticSetsFigure,
             "Fig. 6b: each set's own 5-95 % band and median of the horizontal error, the truth's "
             "median dashed; one scale.");
  const double per_day = polar_nmi_per_dph_per_day(s.origin.lat_rad);
  doc.paragraph(fmt::format(
      "Scale of the linear model (navigation.md): a polar-axis rate error of 1 °/h moves a "
      "self-aligned static run by R·cos L·t = {:.0f} nmi per 24 h at {:.1f}° N; the bias "
      "instability {:.3g} °/h alone is then {:.1f} nmi per day, and it does not average out.",
      per_day, s.origin.lat_deg(), r.table3.scenario.noise.bias_instability_dph(),
      per_day * r.table3.scenario.noise.bias_instability_dph()));
}

void section_rate_check(Document& doc, const ReproduceResult& r) {
  const RateCheck& c = r.rate_check;
  doc.heading(2, "Sample rate of the static Monte Carlo");
  if (!c.done) {
    doc.paragraph(fmt::format(
        "The static Monte Carlo ran at {:.0f} Hz; the check against the bench's own rate was "
        "skipped (--quick).",
        r.static24h.rate_hz));
    return;
  }
  doc.paragraph(fmt::format(
      "The static Monte Carlo runs at {:.0f} Hz instead of the bench's {:.0f} Hz ({:.0f} times "
      "fewer samples). On a static bench the rate only changes the integration of constant "
      "rates; the noise-free 24 h errors of every set at both rates differ by at most {:.3f} % "
      "({:.1f} m), {} the 1 % allowed ({:.1f} s for the check).",
      c.reduced_rate_hz, c.full_rate_hz, c.full_rate_hz / c.reduced_rate_hz, 100.0 * c.max_relative,
      c.max_absolute_m, c.max_relative < kRateTolerance ? "within" : "NOT within", c.wall_s));
  Table t;
  t.header = {"set", fmt::format("noise-free error at {:.0f} Hz (nmi)", c.full_rate_hz),
              fmt::format("at {:.0f} Hz (nmi)", c.reduced_rate_hz), "difference (%)"};
  for (std::size_t i = 0; i < c.sets.size(); ++i) {
    t.rows.push_back(
        {c.sets[i], fmt::format("{:.4f}", nmi(c.full_m[i])),
         fmt::format("{:.4f}", nmi(c.reduced_m[i])),
         fmt::format("{:+.3f}", 100.0 * (c.reduced_m[i] - c.full_m[i]) / c.full_m[i])});
  }
  doc.table(std::move(t));
}

void section_table6(Document& doc, const ReproduceResult& r) {
  const judge::JudgeResult& l = r.lake;
  doc.heading(2, "Table 6 — lake run against DGPS", "table-6-lake-run-against-dgps");
  doc.paragraph(fmt::format(
      "`fogcal judge` on the lake run: {} noise realisations of {:.2f} h at {:.0f} Hz after a "
      "{:.0f} s moored alignment; errors against each realisation's simulated DGPS (1 Hz, "
      "0.5 m). The noisy runs include the accelerometer errors of a navigation-grade triad "
      "(biases 20-40 µg, 10 µg/√Hz), common to every set.",
      l.runs, l.duration_s / units::kHour, l.rate_hz, judge::kAlignS));
  doc.table(judge_table(l));
  doc.table(with_paper_column(
      judge_north_east_table(l), "paper North / East (m)", [](const paper::NavigationRow& p) {
        return fmt::format("{:.4f} / {:.4f}", p.table6_north_m, p.table6_east_m);
      }));
  doc.table(judge_pairwise_table(l));
  doc.figure(kLakeFigure,
             "Fig. 7: lake run. The DGPS track (the position truth), the horizontal error against "
             "the distance travelled, North and East errors against time (median per coefficient "
             "set in front of the truth's 5-95 % band), the final and maximum errors per set.");
  doc.figure(kLakeSetsFigure,
             "Fig. 7b: each set's own 5-95 % band and median of the horizontal error against the "
             "distance travelled, the truth's median dashed; one scale.");
}

void section_differences(Document& doc, const ReproduceResult& r) {
  const calib::McsStudyResult& t3 = r.table3;
  doc.heading(2, "Where fogcal differs from the paper, and why");
  std::vector<std::string> items;
  const double k_paper_ppm = ppm_of(paper::kTable3Std[Kgx], r.preset[Kgx]);
  const double k_crlb_ppm = ppm_of(t3.crlb.std_coefficients[Kgx], t3.truth[Kgx]);
  const auto* lm = t3.find("lm");
  items.push_back(fmt::format(
      "**Scale-factor and bias precision from Earth rate alone.** The paper reports a K spread "
      "of {:.4g} bit·h/° ({:.0f} ppm) together with a bias spread of {:.4g} °/h. For its own "
      "sensor and a 24 × {:.0f} s schedule the Cramér-Rao bound is {:.3g} bit·h/° ({:.0f} ppm) "
      "for Kgx and {:.3g} °/h for wxo: the Earth rate (15 °/h) is a small lever on a scale "
      "factor, so a {:.0f} ppm spread needs {:.1f}x less noise than the stated sensor has{}.",
      paper::kTable3Std[Kgx], k_paper_ppm, paper::kTable3Std[wxo], t3.scenario.dwell_s,
      t3.crlb.std_coefficients[Kgx], k_crlb_ppm, t3.crlb.std_coefficients[wxo], k_paper_ppm,
      k_crlb_ppm / k_paper_ppm,
      lm ? fmt::format(" (LM measures an RMSE of {:.3g} bit·h/°)", lm->mc.stats.rmse[Kgx]) : ""));
  if (const auto* nafsa = t3.find("nafsa")) {
    items.push_back(fmt::format(
        "**The swarms' answer is bounded by the search box, not by the data.** In the paper's "
        "set-up the box (preset ± Visual0) is centred on the truth because the preset equals the "
        "truth; with CF ~ U(0,1) Visual shrinks by ≈ e per iteration, so the fish stop moving "
        "after a few iterations (Fig. 4). Where the box is narrower than the bound (wzo ± 1e-4 "
        "°/h: NAFSA held in {:.0f} % of the runs) the swarms return the box, which in this "
        "set-up is the answer; with a drifted truth the same boxes cost them (RMSE/CRLB in the "
        "drifted tables).",
        100.0 * nafsa->mc.stats.at_bound_fraction[wzo]));
  }
  const double agree_ppm = 1e6 * std::abs(paper::kTable3Mean[Kgx] / t3.truth[Kgx] - 1.0);
  const double se_ppm = k_paper_ppm / std::sqrt(static_cast<double>(paper::kTable3Runs));
  items.push_back(fmt::format(
      "**A mean that agrees to {:.4f} ppm cannot be established by {} runs of {:.0f} ppm "
      "spread**: the standard error of the paper's Kgx mean is {:.2f} ppm, {:.0f}x the agreement "
      "it reports.",
      agree_ppm, paper::kTable3Runs, k_paper_ppm, se_ppm, se_ppm / agree_ppm));
  items.push_back(
      "**The sigma indicator (eq. 14) ignores a common offset of the d_k**: scaling every K by λ "
      "and the biases by 1/λ divides sigma by λ², so its minimum runs to the box edge; fogcal "
      "offers `--indicator rms` (default for real recalibration) and LM on r_k = |w_hat| − w_ie.");
  items.push_back(
      "**Six misalignments from the norm**: only the 3 symmetric sums Egij+Egji are observable; "
      "the paper's six separate values and spreads are not determined by its data.");
  items.push_back(
      "**Recalibrating from the 24 h static navigation log** (paper §5.1.1) is impossible: the "
      "log has one attitude, i.e. one norm equation for 9 unknowns. fogcal recalibrates from a "
      "separate multi-position set and refuses single-attitude data.");
  const judge::JudgeResult& s = r.static24h;
  const double per_day = polar_nmi_per_dph_per_day(s.origin.lat_rad);
  const auto* conv = paper::navigation_row("conventional");
  const auto* pn = paper::navigation_row("NAFSA");
  const double paper_gain = conv->table5_nmi - pn->table5_nmi;
  const double bias_instability = t3.scenario.noise.bias_instability_dph();
  if (const auto* truth = s.find("truth")) {
    items.push_back(fmt::format(
        "**Table 5 differences.** The paper's NAFSA gain of {:.2f} nmi in 24 h corresponds to "
        "≈ {:.5f} °/h of polar-axis rate by the linear model, {:.0f}x below the sensor's bias "
        "instability ({:.3g} °/h). fogcal's exact coefficients end at {:.2f} ± {:.2f} nmi "
        "(mean ± std over {} realisations): the paper's single-run differences are inside the "
        "noise floor.",
        paper_gain, paper_gain / per_day, bias_instability / (paper_gain / per_day),
        bias_instability, nmi(truth->final_error_m.mean), nmi(truth->final_error_m.std), s.runs));
  }
  if (const auto* lm_set = s.find("LM")) {
    const double k_err = ppm_of(lm_set->coefficients.gyro[Kgx] - r.now[Kgx], r.now[Kgx]);
    items.push_back(fmt::format(
        "**Recalibration from Earth rate cannot correct a tens-of-ppm scale-factor drift.** The "
        "scale-factor bound is ~{:.0f} ppm, larger than the drift it should correct: LM, which "
        "reaches the bound, lands {:+.0f} ppm from the true Kgx. The recalibrated sets improve "
        "the biases but not K; the paper's {:.0f} ppm spread is what would make its navigation "
        "gains possible.",
        k_crlb_ppm, k_err, k_paper_ppm));
  }
  if (const auto* truth = r.lake.find("truth")) {
    items.push_back(fmt::format(
        "**Table 6**: end-point errors after {:.1f} h are {:.0f} m (median) even with the exact "
        "coefficients: free-inertial errors of a {:.3g} °/h triad with 20-40 µg accelerometers "
        "after a moored alignment. The paper's 5-20 m end-point errors are far below what this "
        "sensor class delivers unaided; it does not say whether its SINS was damped or aided, "
        "so we report the free-inertial figure.",
        r.lake.duration_s / units::kHour, truth->final_error_m.p50, bias_instability));
  }
  doc.list(items, true);
}

void section_timing(Document& doc, const ReproduceResult& r) {
  doc.heading(2, "Run time");
  Table t;
  t.header = {"stage", "wall (s)"};
  for (const auto& [stage, s] : r.stage_wall_s) t.rows.push_back({stage, fmt::format("{:.1f}", s)});
  t.rows.push_back({"total", fmt::format("{:.1f}", r.wall_s)});
  doc.table(std::move(t));
}

Document reproduction_document(const ReproduceResult& r) {
  Document doc("fogcal reproduction of the MCS-NAFSA FOG recalibration study");
  section_stamp(doc, r);
  section_summary(doc, r);
  section_scenario(doc, r);
  section_table3_paper(doc, r);
  section_study(doc, r.table3, "Monte Carlo identification, paper set-up", "");
  section_study(doc, r.table3_drifted, "Monte Carlo identification, drifted truth", kDriftedSuffix);
  section_observability(doc, r);
  section_figure4(doc, r);
  section_sets(doc, r);
  section_table5(doc, r);
  section_rate_check(doc, r);
  section_table6(doc, r);
  section_differences(doc, r);
  r.full_imu.add_to(doc);
  section_timing(doc, r);
  return doc;
}

}  // namespace

std::vector<fs::path> reproduction_outputs(const fs::path& dir) {
  std::vector<fs::path> out = mcs_figure_paths(dir, true);
  for (const auto& p : mcs_figure_paths(dir, false, kDriftedSuffix)) out.push_back(p);
  for (const char* png : {kStaticFigure, kStaticSetsFigure, kLakeFigure, kLakeSetsFigure}) {
    const FigureFiles f = figure_files(dir / png);
    out.insert(out.end(), {f.image, f.csv, f.script});
  }
  for (const char* name : {"results.json", "report.md", "report.html"}) out.push_back(dir / name);
  return out;
}

nlohmann::ordered_json reproduction_json(const ReproduceResult& r) {
  nlohmann::ordered_json j;
  j["fogcal_version"] = std::string(fogcal_version());
  j["git_commit"] = std::string(git_commit());
  j["command_line"] = r.options.command_line;
  j["seed"] = r.options.seed;
  j["runs"] = r.table3.runs;
  j["nav_runs"] = r.static24h.runs;
  j["quick"] = r.options.quick;
  j["wall_s"] = r.wall_s;
  j["table3"] = mcs_study_json(r.table3);
  j["table3_drifted"] = mcs_study_json(r.table3_drifted);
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
  j["preset"] = r.preset;
  j["now"] = r.now;
  auto sets = nlohmann::ordered_json::array();
  for (const auto& s : r.sets) {
    sets.push_back({{"name", s.set.name},
                    {"how", s.how},
                    {"parameters", s.set.coefficients.gyro},
                    {"covariance_from", s.set.covariance_from},
                    {"indicator_rms", s.indicator_rms},
                    {"evaluations", s.evaluations}});
  }
  j["coefficient_sets"] = sets;
  auto table = [](const judge::JudgeResult& v, bool table5) {
    nlohmann::ordered_json t = judge_json(v);
    auto rows = nlohmann::ordered_json::array();
    for (const auto& s : v.sets) {
      nlohmann::ordered_json row = {
          {"method", s.name},
          {"final_position_error_nmi", s.final_error_m.mean / units::kNauticalMile},
          {"final_position_error_m", s.final_error_m.mean},
          {"final_north_error_m", s.final_north.mean},
          {"final_east_error_m", s.final_east.mean}};
      if (const auto* p = paper::navigation_row(s.name)) {
        if (table5) {
          row["paper_nmi"] = p->table5_nmi;
        } else {
          row["paper_north_m"] = p->table6_north_m;
          row["paper_east_m"] = p->table6_east_m;
        }
      }
      rows.push_back(row);
    }
    t["rows"] = rows;
    return t;
  };
  j["table5"] = table(r.static24h, true);
  j["table6"] = table(r.lake, false);
  const RateCheck& c = r.rate_check;
  j["rate_check"] = {{"done", c.done},
                     {"full_rate_hz", c.full_rate_hz},
                     {"reduced_rate_hz", c.reduced_rate_hz},
                     {"sets", c.sets},
                     {"noise_free_final_error_full_m", c.full_m},
                     {"noise_free_final_error_reduced_m", c.reduced_m},
                     {"max_relative_difference", c.max_relative}};
  j["scenario"] = {{"lat_deg", r.table3.scenario.site.lat_deg()},
                   {"dwell_s", r.table3.scenario.dwell_s},
                   {"positions", r.table3.observability.positions},
                   {"noise", noise_json(r.table3.scenario.noise)}};
  auto stages = nlohmann::ordered_json::object();
  for (const auto& [stage, s] : r.stage_wall_s) stages[stage] = s;
  j["stage_wall_s"] = stages;
  j["full_imu"] = r.full_imu.json;
  return j;
}

std::string reproduction_markdown(const ReproduceResult& r) {
  return reproduction_document(r).markdown();
}

std::string reproduction_html(const ReproduceResult& r, const fs::path& dir) {
  return reproduction_document(r).html(dir);
}

void write_reproduction(const ReproduceResult& r, const fs::path& dir, bool force) {
  create_output_folder(dir);
  for (const auto& p : reproduction_outputs(dir)) check_output_path(p, force);
  // Every figure, then gnuplot on two of them at a time.
  std::vector<std::pair<fs::path, FigurePage>> pages;
  for (auto& [stem, page] : mcs_figures(r.table3, "", "paper set-up")) {
    pages.emplace_back(dir / (stem + ".png"), std::move(page));
  }
  calib::McsStudyResult drifted = r.table3_drifted;
  drifted.traces.clear();
  for (auto& [stem, page] : mcs_figures(drifted, kDriftedSuffix, "drifted truth")) {
    pages.emplace_back(dir / (stem + ".png"), std::move(page));
  }
  const std::string hours = fmt::format("{:.0f} h", r.static24h.duration_s / units::kHour);
  pages.emplace_back(dir / kStaticFigure,
                     judge_figure(r.static24h, fmt::format("Fig. 6: {} static navigation, {} "
                                                           "realisations per set",
                                                           hours, r.static24h.runs)));
  pages.emplace_back(dir / kStaticSetsFigure,
                     judge_sets_figure(r.static24h, fmt::format("Fig. 6b: {} static navigation "
                                                                "per coefficient set",
                                                                hours)));
  pages.emplace_back(dir / kLakeFigure,
                     judge_figure(r.lake, fmt::format("Fig. 7: lake run against DGPS, {} "
                                                      "realisations per set",
                                                      r.lake.runs)));
  pages.emplace_back(dir / kLakeSetsFigure,
                     judge_sets_figure(r.lake, "Fig. 7b: lake run per coefficient set"));
  tbb::parallel_for(std::size_t{0}, pages.size(),
                    [&](std::size_t i) { write_figure(pages[i].second, pages[i].first, force); });
  write_text_file(dir / "results.json", reproduction_json(r).dump(2) + "\n", force);
  write_text_file(dir / "report.md", reproduction_markdown(r), force);
  write_text_file(dir / "report.html", reproduction_html(r, dir), force);
}

}  // namespace fogcal::report
