#include "fogcal/report/judge_report.hpp"

#include <cmath>

#include <fmt/format.h>

#include "fogcal/geo/earth.hpp"
#include "fogcal/geo/units.hpp"
#include "fogcal/report/figure_style.hpp"
#include "fogcal/report/nav_report.hpp"

namespace fogcal::report {

namespace {

nlohmann::ordered_json distribution_json(const judge::Distribution& d) {
  return {{"mean", d.mean}, {"std", d.std}, {"p5", d.p5}, {"p50", d.p50}, {"p95", d.p95}};
}

std::string fixed(double v, double unit) {
  const double x = v / unit;
  const double a = std::abs(x);
  if (a >= 100.0) return fmt::format("{:.0f}", x);
  return a >= 10.0 ? fmt::format("{:.1f}", x) : fmt::format("{:.2f}", x);
}

std::string pm(double mean, double std, double unit) {
  return fixed(mean, unit) + " ± " + fixed(std, unit);
}

constexpr double kBandOpacity = 0.25;

Series line_of(const judge::SetVerdict& s, const std::vector<double>& x,
               const std::vector<double>& y, double unit) {
  Series l;
  l.name = method_style(s.name).label;
  l.x = x;
  for (double v : y) l.y.push_back(v / unit);
  apply_style(l, s.name);
  l.line_width = 2.0;
  return l;
}

Series band_of(const judge::SetVerdict& s, const std::vector<double>& x, const judge::Band& b,
               double unit) {
  Series band;
  band.name = method_style(s.name).label + " 5-95 %";
  band.x = x;
  for (double v : b.p5) band.y_low.push_back(v / unit);
  for (double v : b.p95) band.y_high.push_back(v / unit);
  apply_style(band, s.name);
  band.fill_opacity = kBandOpacity;
  band.in_key = false;
  return band;
}

constexpr std::size_t kMaxPoints = 400;  // per plotted series: enough for a smooth curve

// Every k-th index so that at most kMaxPoints remain (the last one always kept).
std::vector<std::size_t> decimated(std::size_t n) {
  std::vector<std::size_t> idx;
  const std::size_t step = std::max<std::size_t>(1, (n + kMaxPoints - 1) / kMaxPoints);
  for (std::size_t k = 0; k < n; k += step) idx.push_back(k);
  if (n > 0 && idx.back() != n - 1) idx.push_back(n - 1);
  return idx;
}

// The x of a set's band points: time after alignment (h or min) or distance travelled (km).
std::vector<double> band_x(const judge::SetVerdict& s, bool by_distance, bool hours,
                           const std::vector<std::size_t>& idx) {
  std::vector<double> x;
  for (std::size_t k : idx) {
    const double t = s.bands.t_s[k] - s.bands.t_s.front();
    x.push_back(by_distance ? s.bands.distance_m[k] / 1000.0 : t / (hours ? units::kHour : 60.0));
  }
  return x;
}

std::vector<double> pick(const std::vector<double>& v, const std::vector<std::size_t>& idx) {
  std::vector<double> out;
  for (std::size_t k : idx) out.push_back(v[k]);
  return out;
}

judge::Band pick(const judge::Band& b, const std::vector<std::size_t>& idx) {
  return {pick(b.p5, idx), pick(b.p50, idx), pick(b.p95, idx)};
}

struct Axis {
  std::string label;
  bool by_distance = false;
};

Axis time_axis(const judge::JudgeResult& r) {
  return {
      r.duration_s > 3.0 * units::kHour ? "time after alignment (h)" : "time after alignment (min)",
      false};
}

// One error component: the truth's 5-95 % band (the noise floor) and every set's median.
Figure component_panel(const judge::JudgeResult& r, const std::string& title, const Axis& axis,
                       const std::string& ylabel, const judge::Band judge::ErrorBands::*component,
                       double unit) {
  Figure f;
  f.title = title;
  f.xlabel = axis.label;
  f.ylabel = ylabel;
  f.key = "off";
  const bool hours = r.duration_s > 3.0 * units::kHour;
  if (const judge::SetVerdict* truth = r.find("truth")) {
    const auto idx = decimated(truth->bands.t_s.size());
    Series band = band_of(*truth, band_x(*truth, axis.by_distance, hours, idx),
                          pick(truth->bands.*component, idx), unit);
    band.name = "noise floor: truth, 5-95 % of the realisations";
    band.color = "#888888";
    band.fill_opacity = 0.3;
    band.in_key = true;
    f.series.push_back(band);
  }
  for (const auto& s : r.sets) {
    const auto idx = decimated(s.bands.t_s.size());
    Series l = line_of(s, band_x(s, axis.by_distance, hours, idx),
                       pick((s.bands.*component).p50, idx), unit);
    l.name += " (median)";
    f.series.push_back(l);
  }
  return f;
}

// One set's own band and median, with the truth's median for reference.
Figure set_panel(const judge::JudgeResult& r, const judge::SetVerdict& s, const Axis& axis,
                 const std::string& ylabel, double unit, double y_max) {
  Figure f;
  f.title = method_style(s.name).label;
  f.xlabel = axis.label;
  f.ylabel = ylabel;
  f.key = "top left";
  f.y_min = 0.0;
  f.y_max = y_max;
  const bool hours = r.duration_s > 3.0 * units::kHour;
  const auto idx = decimated(s.bands.t_s.size());
  const auto x = band_x(s, axis.by_distance, hours, idx);
  Series band = band_of(s, x, pick(s.bands.horizontal_m, idx), unit);
  band.name = "5-95 % of the realisations";
  band.in_key = true;
  band.fill_opacity = 0.3;
  f.series.push_back(band);
  Series med = line_of(s, x, pick(s.bands.horizontal_m.p50, idx), unit);
  med.name = "median";
  f.series.push_back(med);
  if (const judge::SetVerdict* truth = r.find("truth"); truth != nullptr && truth != &s) {
    const auto ti = decimated(truth->bands.t_s.size());
    Series t = line_of(*truth, band_x(*truth, axis.by_distance, hours, ti),
                       pick(truth->bands.horizontal_m.p50, ti), unit);
    t.name = "truth median";
    t.dash = 2;
    t.line_width = 1.5;
    f.series.push_back(t);
  }
  return f;
}

// Final horizontal errors: a box plot per set beside its realisations.
Figure final_panel(const judge::JudgeResult& r, const LengthUnit& u) {
  Figure f;
  f.title = fmt::format("final horizontal error over {} realisations", r.runs);
  f.ylabel = fmt::format("final horizontal error ({})", u.name);
  f.key = "off";
  f.x_min = 0.4;
  f.x_max = static_cast<double>(r.sets.size()) + 0.6;
  f.y_min = 0.0;
  for (std::size_t k = 0; k < r.sets.size(); ++k) {
    const auto& s = r.sets[k];
    const double slot = static_cast<double>(k + 1);
    f.xtics.push_back({slot, method_style(s.name).short_label});
    std::vector<double> v;
    Series pts;
    pts.name = s.name;
    pts.style = "points";
    pts.point_size = 0.6;
    pts.in_key = false;
    apply_style(pts, s.name);
    for (std::size_t i = 0; i < s.final_m.size(); ++i) {
      v.push_back(s.final_m[i] / u.metres);
      const double jitter = std::fmod((static_cast<double>(i) + 1.0) * 0.6180339887, 1.0) - 0.5;
      pts.x.push_back(slot + 0.17 + 0.26 * jitter);
      pts.y.push_back(v.back());
    }
    Series box;
    box.name = s.name;
    box.in_key = false;
    apply_style(box, s.name);
    box.x = {slot - 0.17};
    box.boxes = {box_summary(v)};
    box.box_width = 0.28;
    f.series.push_back(box);
    f.series.push_back(pts);
    // The linear model's prediction (coefficient error alone) as a short black line.
    const double p = s.predicted.mean_m / u.metres;
    f.lines.push_back({slot - 0.4, p, slot + 0.4, p, "#000000", 3, 2.0});
  }
  f.labels.push_back({"dashed: linear-model prediction (coefficients alone)", 0.02, 0.96, "",
                      "left", 0.0, 0.0, true});
  return f;
}

// The DGPS track with the start and the end.
Figure track_panel(const judge::JudgeResult& r) {
  Figure f;
  f.title = "track (DGPS reference, position truth)";
  f.xlabel = "East (km)";
  f.ylabel = "North (km)";
  f.equal_axes = true;
  f.key = "off";
  const double c = std::cos(r.origin.lat_rad);
  Series s;
  s.name = "DGPS reference";
  apply_style(s, "reference");
  for (std::size_t k : decimated(r.truth_track.size())) {
    const auto& p = r.truth_track[k];
    s.x.push_back(wgs84::kA * (p.pos.lon_rad - r.origin.lon_rad) * c / 1000.0);
    s.y.push_back(wgs84::kA * (p.pos.lat_rad - r.origin.lat_rad) / 1000.0);
  }
  if (!s.x.empty()) {
    f.labels.push_back({"start", s.x.front(), s.y.front(), "", "left", 0.5, 0.5, false});
    f.labels.push_back({"end", s.x.back(), s.y.back(), "", "left", 0.5, -0.5, false});
  }
  f.series.push_back(std::move(s));
  return f;
}

}  // namespace

LengthUnit judge_unit(const judge::JudgeResult& r) {
  if (r.error_reference == "start position") return {units::kNauticalMile, "nmi"};
  return {1.0, "m"};
}

nlohmann::ordered_json judge_json(const judge::JudgeResult& r) {
  nlohmann::ordered_json j;
  j["trajectory"] = r.trajectory;
  j["duration_s"] = r.duration_s;
  j["rate_hz"] = r.rate_hz;
  j["runs"] = r.runs;
  j["seed"] = r.seed;
  j["alignment"] = r.alignment;
  j["error_reference"] = r.error_reference;
  j["wall_s"] = r.wall_s;
  auto sets = nlohmann::ordered_json::array();
  for (const auto& s : r.sets) {
    nlohmann::ordered_json o;
    o["name"] = s.name;
    o["source"] = s.source;
    o["coefficients"] = s.coefficients.gyro;
    o["covariance_from"] = s.covariance_from;
    o["final_error_m"] = distribution_json(s.final_error_m);
    o["max_error_m"] = distribution_json(s.max_error_m);
    o["final_north_m"] = distribution_json(s.final_north);
    o["final_east_m"] = distribution_json(s.final_east);
    o["predicted_final_error_m"] = {{"mean", s.predicted.mean_m}, {"std", s.predicted.std_m}};
    o["noise_free_final_error_m"] = s.noise_free.errors.final_m;
    o["noise_free_final_north_m"] = s.noise_free.errors.final_north_m;
    o["noise_free_final_east_m"] = s.noise_free.errors.final_east_m;
    o["runs_final_error_m"] = s.final_m;
    sets.push_back(o);
  }
  j["sets"] = sets;
  auto pairs = nlohmann::ordered_json::array();
  for (const auto& p : r.pairwise) {
    pairs.push_back({{"a", p.a},
                     {"b", p.b},
                     {"p_a_better", p.p_a_better},
                     {"ci95", {p.ci_low, p.ci_high}},
                     {"median_difference_m", p.median_difference_m}});
  }
  j["pairwise"] = pairs;
  j["linear_model"] = sensitivity_json(
      r.sensitivity,
      "final (North, East) error per unit of each coefficient, measured at the truth on the "
      "noise-free realisation by forward differences");
  return j;
}

Table judge_table(const judge::JudgeResult& r) {
  const LengthUnit u = judge_unit(r);
  Table t;
  t.header = {"set",
              fmt::format("final error, mean ± std ({})", u.name),
              fmt::format("5 / 50 / 95 % ({})", u.name),
              fmt::format("max error, median ({})", u.name),
              fmt::format("linear model ± propagated ({})", u.name),
              fmt::format("noise-free run ({})", u.name)};
  for (const auto& s : r.sets) {
    const auto& d = s.final_error_m;
    t.rows.push_back(
        {s.name, pm(d.mean, d.std, u.metres),
         fixed(d.p5, u.metres) + " / " + fixed(d.p50, u.metres) + " / " + fixed(d.p95, u.metres),
         fixed(s.max_error_m.p50, u.metres), pm(s.predicted.mean_m, s.predicted.std_m, u.metres),
         fixed(s.noise_free.errors.final_m, u.metres)});
  }
  return t;
}

Table judge_north_east_table(const judge::JudgeResult& r) {
  Table t;
  t.header = {"set", "final North, mean ± std (m)", "final East, mean ± std (m)",
              "noise-free North / East (m)"};
  for (const auto& s : r.sets) {
    t.rows.push_back({s.name, pm(s.final_north.mean, s.final_north.std, 1.0),
                      pm(s.final_east.mean, s.final_east.std, 1.0),
                      fixed(s.noise_free.errors.final_north_m, 1.0) + " / " +
                          fixed(s.noise_free.errors.final_east_m, 1.0)});
  }
  return t;
}

Table judge_pairwise_table(const judge::JudgeResult& r) {
  Table t;
  t.header = {"P(row ends closer than column) [95 %]"};
  for (const auto& s : r.sets) t.header.push_back(s.name);
  for (const auto& a : r.sets) {
    std::vector<std::string> row = {a.name};
    for (const auto& b : r.sets) {
      if (a.name == b.name) {
        row.emplace_back("—");
        continue;
      }
      const judge::PairwiseVerdict* p = r.pair(a.name, b.name);
      if (p != nullptr) {
        row.push_back(fmt::format("{:.2f} [{:.2f}, {:.2f}]", p->p_a_better, p->ci_low, p->ci_high));
      } else {
        p = r.pair(b.name, a.name);
        row.push_back(fmt::format("{:.2f} [{:.2f}, {:.2f}]", 1.0 - p->p_a_better, 1.0 - p->ci_high,
                                  1.0 - p->ci_low));
      }
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

std::string judge_text(const judge::JudgeResult& r) {
  const LengthUnit u = judge_unit(r);
  std::string s = fmt::format(
      "judge '{}': {} realisations, {:.2f} h navigated at {} Hz after {} alignment, errors vs {} "
      "({:.1f} s)\n",
      r.trajectory, r.runs, r.duration_s / units::kHour, r.rate_hz, r.alignment, r.error_reference,
      r.wall_s);
  for (const auto& v : r.sets) {
    const auto& d = v.final_error_m;
    s += fmt::format("  {:<16} final {} {} (5-95 %: {} .. {}), linear model {} {}, noise-free {}\n",
                     v.name, pm(d.mean, d.std, u.metres), u.name, fixed(d.p5, u.metres),
                     fixed(d.p95, u.metres), pm(v.predicted.mean_m, v.predicted.std_m, u.metres),
                     u.name, fixed(v.noise_free.errors.final_m, u.metres));
  }
  for (const auto& p : r.pairwise) {
    s += fmt::format("  P({} ends closer than {}) = {:.2f} [95 %: {:.2f} .. {:.2f}]\n", p.a, p.b,
                     p.p_a_better, p.ci_low, p.ci_high);
  }
  return s;
}

FigurePage judge_figure(const judge::JudgeResult& r, const std::string& title) {
  const LengthUnit u = judge_unit(r);
  const bool moving = u.name == "m";
  const Axis t = time_axis(r);
  FigurePage page;
  page.title = title;
  page.columns = 2;
  if (moving) page.panels.push_back(track_panel(r));
  Figure h = component_panel(
      r, "horizontal error", moving ? Axis{"distance travelled (km)", true} : t,
      fmt::format("horizontal error ({})", u.name), &judge::ErrorBands::horizontal_m, u.metres);
  h.key = "top left";  // the one legend: the sets' medians and the noise floor
  page.panels.push_back(std::move(h));
  page.panels.push_back(component_panel(r, "North error", t,
                                        fmt::format("North error ({})", u.name),
                                        &judge::ErrorBands::north_m, u.metres));
  page.panels.push_back(component_panel(r, "East error", t, fmt::format("East error ({})", u.name),
                                        &judge::ErrorBands::east_m, u.metres));
  page.panels.push_back(final_panel(r, u));
  if (moving) {
    Figure m = final_panel(r, u);
    m.title = "maximum horizontal error over the run";
    m.ylabel = fmt::format("maximum horizontal error ({})", u.name);
    for (std::size_t k = 0; k < r.sets.size(); ++k) {
      std::vector<double> v;
      for (double x : r.sets[k].max_m) v.push_back(x / u.metres);
      m.series[2 * k].boxes = {box_summary(v)};
      m.series[2 * k + 1].y = v;
    }
    m.lines.clear();
    m.labels.clear();
    page.panels.push_back(std::move(m));
  }
  for (auto& p : page.panels) {
    p.width_px = 760;
    p.height_px = 520;
  }
  page.width_px = 2 * 760;
  page.height_px = static_cast<int>((page.panels.size() + 1) / 2) * 520 + 40;
  return page;
}

FigurePage judge_sets_figure(const judge::JudgeResult& r, const std::string& title) {
  const LengthUnit u = judge_unit(r);
  const bool moving = u.name == "m";
  const Axis axis = moving ? Axis{"distance travelled (km)", true} : time_axis(r);
  double y_max = 0.0;
  for (const auto& s : r.sets) {
    for (double v : s.bands.horizontal_m.p95) y_max = std::max(y_max, 1.05 * v / u.metres);
  }
  FigurePage page;
  page.title = title;
  page.columns = 3;
  for (const auto& s : r.sets) {
    page.panels.push_back(
        set_panel(r, s, axis, fmt::format("horizontal error ({})", u.name), u.metres, y_max));
    page.panels.back().width_px = 520;
    page.panels.back().height_px = 400;
  }
  page.width_px = 3 * 520;
  page.height_px = static_cast<int>((page.panels.size() + 2) / 3) * 400 + 40;
  return page;
}

}  // namespace fogcal::report
