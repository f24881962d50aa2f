#include "fogcal/report/mcs_report.hpp"

#include <cmath>

#include <fmt/format.h>

#include "fogcal/calib/prior.hpp"
#include "fogcal/core/error.hpp"
#include "fogcal/report/figure_style.hpp"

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
    mj["parameters"] = Coefficients{m.mc.stats.mean};  // the mean estimate: a coefficient set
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

DisplayUnit display_unit(int i, const Coefficients& truth) {
  if (i <= Kgz) return {1e6 / std::abs(truth[i]), "ppm"};
  if (i <= wzo) return {1.0, "°/h"};
  return {1e6, "µrad"};
}

namespace {

// Numbers in tables: 3 significant digits, no exponent for everyday magnitudes.
std::string num(double v) {
  if (!std::isfinite(v)) return "—";
  const double a = std::abs(v);
  if (a != 0.0 && (a < 1e-3 || a >= 1e5)) return fmt::format("{:.2e}", v);
  return fmt::format("{:.3g}", v);
}

std::string held_text(double f) {
  return f > 0.0 ? fmt::format("**{:.0f} %**", 100.0 * f) : std::string("—");
}

struct Group {
  const char* stem;
  const char* topic;
  int first, last;
};
constexpr Group kGroups[3] = {{"fig1_scale_factors", "Scale factors", Kgx, Kgz},
                              {"fig2_biases", "Biases", wxo, wzo},
                              {"fig3_misalignments", "Misalignments", Egxy, Egzy}};

std::string study_line(const McsStudyResult& r) {
  std::string s = fmt::format(
      "{} Monte Carlo runs (seed {}), indicator `{}`, phases `{}`, search box `{}`; {} positions "
      "at {:.1f}° N, {:.0f} s each; sensor: {}. Observability: rank {} of 12 (condition "
      "{:.3g}); Egxy−Egyx, Egxz−Egzx, Egyz−Egzy are unobservable. ",
      r.runs, r.seed, to_string(r.indicator), to_string(r.mode), enum_name(kBoxKindNames, r.box),
      r.observability.positions, r.scenario.site.lat_deg(), r.scenario.dwell_s,
      noise_text(r.scenario.noise), r.observability.rank, r.observability.condition_number);
  s += r.truth_mode == TruthMode::preset
           ? "Truth = preset (the paper's set-up): the truth sits at the centre of every search "
             "box, so a swarm's small spread may be the box's, not the data's."
           : fmt::format(
                 "Truth {} the preset (prior ±{} ppm, ±{} °/h, ±{} arcsec): not at the "
                 "centre of the box.",
                 r.truth_mode == TruthMode::prior ? "drawn from the prior around" : "given, not",
                 r.prior.scale_factor_ppm, r.prior.bias_dph, r.prior.misalignment_arcsec);
  return s;
}

}  // namespace

void add_mcs_tables(Document& doc, const McsStudyResult& r, int level) {
  doc.paragraph(study_line(r));
  doc.paragraph(
      "Per coefficient and method: the mean error (mean − truth), the standard deviation over "
      "the runs, the RMSE against the truth (what a user of one estimate can expect: bias and "
      "spread together), the Cramér-Rao bound (CRLB) of an unbiased estimator that sees only "
      "the Earth-rate norm, RMSE/CRLB, and the share of runs held by the search box (within 1 % "
      "of its edge: that value is the box's, not the data's). The turntable method also uses "
      "the known attitudes and may beat the bound; a box narrower than the bound can show a "
      "spread below it, but not a smaller RMSE unless the box is centred on the truth.");
  for (const Group& g : kGroups) {
    const DisplayUnit du = display_unit(g.first, r.truth);
    doc.heading(
        level, fmt::format("{} ({})", g.topic, du.unit),
        slug(fmt::format("{} {} {}", g.topic, enum_name(kTruthModeNames, r.truth_mode), r.seed)));
    Table t;
    t.header = {"coefficient",
                "method",
                fmt::format("mean − truth ({})", du.unit),
                fmt::format("std ({})", du.unit),
                fmt::format("RMSE ({})", du.unit),
                fmt::format("CRLB ({})", du.unit),
                "RMSE / CRLB",
                "held by box"};
    for (int i = g.first; i <= g.last; ++i) {
      const auto u = static_cast<std::size_t>(i);
      const double scale = display_unit(i, r.truth).scale;
      for (const auto& m : r.methods) {
        const auto& st = m.mc.stats;
        const double crlb = r.crlb.std_coefficients[u];
        t.rows.push_back({std::string(kCoefficientNames[u]), m.name,
                          num((st.mean[u] - r.truth[i]) * scale), num(st.std[u] * scale),
                          num(st.rmse[u] * scale), num(crlb * scale), num(st.rmse[u] / crlb),
                          held_text(st.at_bound_fraction[u])});
      }
    }
    if (g.first == Egxy) {
      // The observable sums, which the data determine (the individual values are gauge).
      const ObservableVector q_true = observable_part(r.truth);
      for (int q = 6; q < kNumObservable; ++q) {
        const double crlb = r.crlb.std_observable[q];
        for (const auto& m : r.methods) {
          t.rows.push_back({std::string(kObservableNames[static_cast<std::size_t>(q)]), m.name,
                            num((m.observable.mean[q] - q_true[q]) * 1e6),
                            num(m.observable.std[q] * 1e6), num(m.observable.rmse[q] * 1e6),
                            num(crlb * 1e6), num(m.observable.rmse[q] / crlb), "—"});
        }
      }
    }
    doc.table(std::move(t));
  }
}

std::string table3_markdown(const McsStudyResult& r) {
  Document doc(
      fmt::format("Table 3 — Monte Carlo identification ({} runs, seed {})", r.runs, r.seed));
  add_mcs_tables(doc, r, 2);
  return doc.markdown();
}

namespace {

constexpr double kSlotHalf = 0.42;     // half of a method's slot on the x axis
constexpr double kBoxOffset = 0.17;    // box plot left of the slot centre, strip right of it
constexpr double kStripSpread = 0.13;  // half-width of the strip's jitter
constexpr double kGolden = 0.6180339887498949;
constexpr double kOffScale = 3.0;  // a box edge further than this many data ranges: a label

// A legend entry only: one point left of the x range (clipped, but listed in the key).
Series key_entry(const std::string& name, const std::string& style, const std::string& color,
                 double outside_x) {
  Series s;
  s.name = name;
  s.style = style;
  s.color = color;
  s.x = {outside_x};
  s.y = {0.0};
  return s;
}

// One coefficient's panel (see the file comment).
Figure coefficient_panel(const McsStudyResult& r, int i,
                         const std::array<double, kNumCoefficients>& half_widths) {
  const auto u = static_cast<std::size_t>(i);
  const DisplayUnit du = display_unit(i, r.truth);
  const double crlb = r.crlb.std_coefficients[u] * du.scale;
  const auto n = static_cast<double>(r.methods.size());
  Figure f;
  f.title = std::string(kCoefficientNames[u]);
  f.ylabel = fmt::format("estimate − truth ({})", du.unit);
  f.x_min = 1.0 - 2.0 * kSlotHalf;
  f.x_max = n + 2.0 * kSlotHalf;
  f.key = "outside bottom center horizontal";
  f.width_px = 560;
  f.height_px = 520;
  double lo = -2.0 * crlb, hi = 2.0 * crlb;
  for (const auto& m : r.methods) {
    for (const auto& run : m.mc.runs) {
      const double e = (run.estimate[i] - r.truth[i]) * du.scale;
      lo = std::min(lo, e);
      hi = std::max(hi, e);
    }
  }
  const double range = hi - lo;
  // Box edges (swarms share the box): drawn when near the data, else named.
  const double edge_lo = (r.preset[i] - half_widths[u] - r.truth[i]) * du.scale;
  const double edge_hi = (r.preset[i] + half_widths[u] - r.truth[i]) * du.scale;
  const bool edges_on_scale = edge_lo > lo - kOffScale * range && edge_hi < hi + kOffScale * range;
  if (edges_on_scale) {
    lo = std::min(lo, edge_lo);
    hi = std::max(hi, edge_hi);
  }
  const double pad = 0.08 * (hi - lo);
  f.y_min = lo - 2.0 * pad;
  f.y_max = hi + 2.0 * pad;

  Series band;
  band.name = "Cramér-Rao bound ±1σ";
  band.x = {f.x_min, f.x_max};
  band.y_low = {-crlb, -crlb};
  band.y_high = {crlb, crlb};
  band.color = "#888888";
  band.fill_opacity = 0.3;
  f.series.push_back(band);
  const double outside = f.x_min - 10.0;
  f.series.push_back(key_entry("±RMSE", "lines", "#000000", outside));
  f.series.back().line_width = 2.5;
  f.series.push_back(key_entry("held by the box (open)", "points", "#000000", outside));
  f.series.back().point_type = 6;
  Series edge_key = key_entry("search-box edge", "lines", "#555555", outside);
  edge_key.dash = 2;
  f.series.push_back(edge_key);

  for (std::size_t k = 0; k < r.methods.size(); ++k) {
    const auto& m = r.methods[k];
    const double slot = static_cast<double>(k + 1);
    const MethodStyle st = method_style(m.name);
    f.xtics.push_back({slot, st.short_label});
    std::vector<double> errs;
    Series filled, open;
    filled.name = m.name;
    filled.style = open.style = "points";
    filled.point_size = open.point_size = 0.6;
    filled.in_key = open.in_key = false;
    apply_style(filled, m.name);
    apply_style(open, m.name, true);
    for (std::size_t run = 0; run < m.mc.runs.size(); ++run) {
      const double e = (m.mc.runs[run].estimate[i] - r.truth[i]) * du.scale;
      errs.push_back(e);
      const double jitter = std::fmod((static_cast<double>(run) + 1.0) * kGolden, 1.0) - 0.5;
      Series& s = m.mc.runs[run].at_bound[u] ? open : filled;
      s.x.push_back(slot + kBoxOffset + 2.0 * kStripSpread * jitter);
      s.y.push_back(e);
    }
    Series box;
    box.name = m.name;
    box.in_key = false;
    apply_style(box, m.name);
    box.x = {slot - kBoxOffset};
    box.boxes = {box_summary(errs)};
    box.box_width = 0.28;
    f.series.push_back(box);
    if (!filled.x.empty()) f.series.push_back(filled);
    if (!open.x.empty()) f.series.push_back(open);
    const double rmse = m.mc.stats.rmse[u] * du.scale;
    for (double y : {-rmse, rmse}) {
      f.lines.push_back({slot - kSlotHalf, y, slot + kSlotHalf, y, st.color, 0, 2.5});
    }
    f.labels.push_back({fmt::format("RMSE {:.2f}×", rmse / crlb), slot, f.y_min + pad, "#000000",
                        "center", 0.0, 0.0, false, 8.0});
    const double held = m.mc.stats.at_bound_fraction[u];
    if (held > 0.0) {
      f.labels.push_back({fmt::format("held {:.0f} %", 100.0 * held), slot, f.y_max - pad, st.color,
                          "center", 0.0, 0.0, false, 8.0});
    }
    if (find_estimator(m.name).searches_box && edges_on_scale) {
      for (double y : {edge_lo, edge_hi}) {
        f.lines.push_back({slot - kSlotHalf, y, slot + kSlotHalf, y, "#555555", 2, 1.5});
      }
    }
  }
  if (!edges_on_scale) {
    f.labels.push_back(
        {fmt::format("search box ±{:.3g} {} (off scale)", half_widths[u] * du.scale, du.unit), 0.02,
         0.97, "#555555", "left", 0.0, 0.0, true});
  }
  return f;
}

}  // namespace

std::vector<std::pair<std::string, FigurePage>> mcs_figures(const McsStudyResult& r,
                                                            const std::string& suffix,
                                                            const std::string& study) {
  std::vector<std::pair<std::string, FigurePage>> figs;
  const auto half_widths = box_half_widths(r.preset, r.box, r.prior);
  for (std::size_t g = 0; g < 3; ++g) {
    const Group& group = kGroups[g];
    FigurePage page;
    page.title = fmt::format(
        "Fig. {}: {} — estimate errors over {} Monte Carlo runs{}; \"RMSE n.nn×\": n.nn times "
        "the Cramér-Rao bound",
        g + 1, group.topic, r.runs, study.empty() ? "" : " (" + study + ")");
    page.columns = 3;
    for (int i = group.first; i <= group.last; ++i)
      page.panels.push_back(coefficient_panel(r, i, half_widths));
    page.width_px = 3 * page.panels.front().width_px;
    page.height_px =
        static_cast<int>((page.panels.size() + 2) / 3) * page.panels.front().height_px + 40;
    figs.emplace_back(group.stem + suffix, std::move(page));
  }
  if (!r.traces.empty()) {
    Figure f;
    f.title = fmt::format("Fig. 4: indicator ({}) vs iteration, phase 1 (K), current-swarm best",
                          to_string(r.indicator));
    f.xlabel = "iteration";
    f.ylabel = fmt::format("{} ((°/h)²)", to_string(r.indicator));
    f.key = "top right";
    for (const auto& t : r.traces) {
      Series s;
      s.name = method_style(t.method).label;
      s.style = "linespoints";
      apply_style(s, t.method);
      for (const auto& e : t.log) {
        s.x.push_back(e.iteration);
        s.y.push_back(e.current_best);
      }
      f.series.push_back(std::move(s));
    }
    FigurePage page;
    page.panels.push_back(std::move(f));
    figs.emplace_back("fig4_indicator" + suffix, std::move(page));
  }
  return figs;
}

std::vector<std::filesystem::path> mcs_figure_paths(const std::filesystem::path& dir,
                                                    bool with_traces, const std::string& suffix) {
  std::vector<std::filesystem::path> p;
  std::vector<std::string> stems;
  for (const Group& g : kGroups) stems.push_back(g.stem + suffix);
  if (with_traces) stems.push_back("fig4_indicator" + suffix);
  for (const auto& s : stems) {
    for (const char* ext : {".csv", ".gp", ".png"}) p.push_back(dir / (s + ext));
  }
  return p;
}

void write_mcs_figures(const McsStudyResult& r, const std::filesystem::path& dir, bool force,
                       const std::string& suffix, const std::string& study) {
  for (const auto& [stem, page] : mcs_figures(r, suffix, study)) {
    write_figure(page, dir / (stem + ".png"), force);
  }
}

}  // namespace fogcal::report
