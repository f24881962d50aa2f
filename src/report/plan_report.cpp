#include "fogcal/report/plan_report.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "fogcal/model/coefficients.hpp"
#include "fogcal/noise/noise_model_file.hpp"

namespace fogcal::report {

namespace {

std::string duration_text(double s) {
  if (s < 120.0) return fmt::format("{:.0f} s", s);
  if (s < 7200.0) return fmt::format("{:.1f} min", s / 60.0);
  return fmt::format("{:.2f} h", s / 3600.0);
}

// "24 attitudes" for a count spec, "name (N attitudes)" otherwise.
std::string set_label(const calib::AttitudeSet& set) {
  const bool count = !set.name.empty() && std::all_of(set.name.begin(), set.name.end(),
                                                      [](char c) { return c >= '0' && c <= '9'; });
  return count ? fmt::format("{} attitudes", set.attitudes.size())
               : fmt::format("{} ({} attitudes)", set.name, set.attitudes.size());
}

std::string wander_header(double horizon_h) {
  return fmt::format("wander {:g} h", horizon_h);
}

// What the three bias columns are (calib/gyro_bias_figures.hpp).
std::string bias_note(double horizon_h) {
  return fmt::format(
      "  (gyro bias, deg/h: const = against one constant bias for ever, the bound's std, which "
      "under flicker includes the bias' own wander and depends on the band's longest "
      "correlation time; avg = against the bias averaged over the experiment, what the "
      "calibration achieves, and what the bias target is judged on; wander {:g} h = the bias "
      "averaged over the {:g} h after the experiment against that average, the noise model "
      "alone)\n",
      horizon_h, horizon_h);
}

// With sources beyond the norm: K ppm, bias and misalignment of every rung side by side.
std::string ladder_table(const calib::SetPlan& sp, const calib::PlanTarget& t, double horizon_h) {
  const auto& rungs = sp.points.front().ladder;
  std::string s = fmt::format(
      "attitude set {} ({} attitudes), hand-rotated (single-axis turns), bound per source set:\n",
      sp.set.name, sp.set.attitudes.size());
  // Columns as wide as their headers: K, bias against a constant, misalignment per rung, then
  // the bias against the experiment's average and the wander of the requested sources.
  std::vector<std::string> heads;
  for (const char* g : {"K ppm", "bias const deg/h", "misal arcsec"}) {
    for (const calib::PlanRung& r : rungs) heads.push_back(fmt::format("{} {}", g, r.sources));
  }
  heads.push_back("bias avg deg/h");
  heads.push_back(wander_header(horizon_h));
  std::string head = fmt::format("  {:>10}  {:>10}", "dwell", "experiment");
  for (const std::string& h : heads) head += fmt::format("  {}", h);
  s += head + (t.any() ? "  target\n" : "\n");
  for (const calib::PlanPoint& p : sp.points) {
    std::vector<double> v;
    for (const calib::PlanRung& r : p.ladder) v.push_back(r.scale_factor_ppm);
    for (const calib::PlanRung& r : p.ladder) v.push_back(r.bias_dph);
    for (const calib::PlanRung& r : p.ladder) v.push_back(r.misalignment_arcsec);
    v.push_back(p.bias_vs_experiment_dph);
    v.push_back(p.bias_wander_dph);
    s += fmt::format("  {:>10}  {:>10}", duration_text(p.dwell_s), duration_text(p.experiment_s));
    for (std::size_t c = 0; c < v.size() && c < heads.size(); ++c)
      s += fmt::format("  {:>{}.3g}", v[c], heads[c].size());
    s += t.any() ? (p.meets_target ? "  met\n" : "  -\n") : "\n";
  }
  s += "  (worst axis per group; misal: under the norm alone the individual misalignments are "
       "not determined and the gauge-fixed std(Egij+Egji)/2 is shown, with the vertical or the "
       "rotations the individual ones relative to the accelerometer frame; the 24 cube "
       "attitudes are toured by 90 deg turns about body axes; bias avg and wander of " +
       sp.points.front().ladder.back().sources + ")\n";
  s += bias_note(horizon_h);
  return s;
}

}  // namespace

std::string plan_table(const calib::PlanResult& r) {
  const calib::PlanTarget& t = r.options.target;
  std::string s;
  for (const calib::SetPlan& sp : r.sets) {
    if (!sp.points.empty() && !sp.points.front().ladder.empty()) {
      s += ladder_table(sp, t, r.options.horizon_h);
      continue;
    }
    s += fmt::format("attitude set {} ({} attitudes), {:.0f} s between dwells:\n", sp.set.name,
                     sp.set.attitudes.size(), r.options.transition_s);
    s += fmt::format("  {:>10}  {:>10}  {:>10}  {:>16}  {:>14}  {:>12}  {:>12}{}\n", "dwell",
                     "experiment", "K ppm", "bias const deg/h", "bias avg deg/h",
                     wander_header(r.options.horizon_h), "misal arcsec", t.any() ? "  target" : "");
    for (const calib::PlanPoint& p : sp.points) {
      s +=
          fmt::format("  {:>10}  {:>10}  {:>10.3g}  {:>16.3g}  {:>14.3g}  {:>12.3g}  {:>12.3g}{}\n",
                      duration_text(p.dwell_s), duration_text(p.experiment_s), p.scale_factor_ppm,
                      p.bias_dph, p.bias_vs_experiment_dph, p.bias_wander_dph,
                      p.misalignment_arcsec, t.any() ? (p.meets_target ? "  met" : "  -") : "");
    }
    s += bias_note(r.options.horizon_h);
  }
  return s;
}

nlohmann::ordered_json plan_json(const calib::PlanResult& r) {
  const calib::PlanOptions& o = r.options;
  nlohmann::ordered_json j;
  j["site"] = {{"lat_deg", o.site.lat_deg()}, {"lon_deg", o.site.lon_deg()}, {"h_m", o.site.h_m}};
  j["preset"] = o.preset;
  j["noise"] = noise::to_json(o.noise.model());
  j["sf_jitter_ppm"] = o.noise.sf_jitter_ppm;
  j["transition_s"] = o.transition_s;
  j["sources"] = o.sources.name();
  j["target"] = {{"scale_factor_ppm", o.target.scale_factor_ppm},
                 {"bias_dph", o.target.bias_dph},
                 {"misalignment_arcsec", o.target.misalignment_arcsec}};
  j["horizon_h"] = o.horizon_h;
  j["bound_note"] =
      "Cramer-Rao bound, 1-sigma; scale factor and bias the worst axis, misalignment the worst "
      "of the six with the antisymmetric parts gauge-fixed (std(Egij) = std(Egij+Egji)/2); "
      "bias_dph against one constant bias for ever, bias_vs_experiment_dph against the bias "
      "averaged over the experiment (what the calibration achieves; the bias target is judged "
      "on it), bias_wander_dph the bias averaged over the horizon_h hours after the experiment "
      "against that average (gyro_bias: per axis)";
  nlohmann::ordered_json sets = nlohmann::ordered_json::array();
  for (const calib::SetPlan& sp : r.sets) {
    nlohmann::ordered_json js;
    js["name"] = sp.set.name;
    js["attitudes"] = sp.set.attitudes.size();
    nlohmann::ordered_json pts = nlohmann::ordered_json::array();
    for (const calib::PlanPoint& p : sp.points) {
      nlohmann::ordered_json jp;
      jp["dwell_s"] = p.dwell_s;
      jp["experiment_h"] = p.experiment_s / 3600.0;
      jp["scale_factor_ppm"] = p.scale_factor_ppm;
      jp["bias_dph"] = p.bias_dph;
      jp["misalignment_arcsec"] = p.misalignment_arcsec;
      jp["bias_vs_experiment_dph"] = p.bias_vs_experiment_dph;
      jp["bias_wander_dph"] = p.bias_wander_dph;
      jp["gyro_bias"] = calib::gyro_bias_json(p.gyro_bias);
      if (!p.ladder.empty()) {
        nlohmann::ordered_json lj = nlohmann::ordered_json::array();
        for (const calib::PlanRung& g : p.ladder) {
          lj.push_back({{"sources", g.sources},
                        {"scale_factor_ppm", g.scale_factor_ppm},
                        {"bias_dph", g.bias_dph},
                        {"misalignment_arcsec", g.misalignment_arcsec}});
        }
        jp["ladder"] = lj;
      }
      jp["meets_target"] = p.meets_target;
      jp["std"] = coefficient_object(p.bound.std_coefficients);
      pts.push_back(std::move(jp));
    }
    js["points"] = std::move(pts);
    js["dwell_reaching_target_s"] = sp.dwell_reaching_target_s
                                        ? nlohmann::ordered_json(*sp.dwell_reaching_target_s)
                                        : nlohmann::ordered_json(nullptr);
    js["limiting_term"] = sp.limiting_term;
    sets.push_back(std::move(js));
  }
  j["sets"] = std::move(sets);
  j["summary"] = r.summary();
  return j;
}

std::string plan_csv(const calib::PlanResult& r) {
  std::string s = "set,dwell_s,experiment_s";
  for (int i = 0; i < kNumCoefficients; ++i)
    s += fmt::format(",{}", kCoefficientNames[static_cast<std::size_t>(i)]);
  s += ",bias_vs_experiment_dph,bias_wander_dph\n";
  for (const calib::SetPlan& sp : r.sets) {
    for (const calib::PlanPoint& p : sp.points) {
      s += fmt::format("{},{},{}", sp.set.name, p.dwell_s, p.experiment_s);
      for (double v : p.bound.std_coefficients) s += fmt::format(",{:.9g}", v);
      s += fmt::format(",{:.9g},{:.9g}\n", p.bias_vs_experiment_dph, p.bias_wander_dph);
    }
  }
  return s;
}

FigurePage plan_figure(const calib::PlanResult& r) {
  struct Group {
    const char* label;
    double calib::PlanPoint::*value;
    double target;
    double calib::PlanPoint::*dashed = nullptr;  ///< a second figure per set, dashed
  };
  const calib::PlanTarget& t = r.options.target;
  const Group groups[] = {
      {"scale factor, ppm (worst axis)", &calib::PlanPoint::scale_factor_ppm, t.scale_factor_ppm},
      {"bias, deg/h: vs average, dashed vs constant", &calib::PlanPoint::bias_vs_experiment_dph,
       t.bias_dph, &calib::PlanPoint::bias_dph},
      {"misalignment, arcsec (worst)", &calib::PlanPoint::misalignment_arcsec,
       t.misalignment_arcsec}};
  FigurePage page;
  page.title = "Cramer-Rao bound (1 sigma) against dwell time per attitude";
  for (const Group& g : groups) {
    Figure f;
    f.xlabel = "dwell per attitude, s";
    f.ylabel = g.label;
    f.log_x = true;
    f.log_y = true;
    f.height_px = 360;
    f.key = "top right";
    for (std::size_t k = 0; k < r.sets.size(); ++k) {
      for (auto value : {g.value, g.dashed}) {
        if (value == nullptr) continue;
        Series s;
        s.name = set_label(r.sets[k].set) + (value == g.value ? "" : " vs constant");
        s.in_key = value == g.value;
        s.style = "linespoints";
        s.color = std::string(kOkabeIto[(k + 5) % kOkabeIto.size()]);
        s.dash = value == g.value ? 0 : 2;
        s.point_type = 7;
        s.point_size = 0.7;
        for (const calib::PlanPoint& p : r.sets[k].points) {
          s.x.push_back(p.dwell_s);
          s.y.push_back(p.*value);
        }
        f.series.push_back(std::move(s));
      }
    }
    if (g.target > 0.0 && !r.sets.empty()) {
      Series s;
      s.name = "target";
      s.color = std::string(kOkabeIto[0]);
      s.dash = 2;
      s.x = {r.sets[0].points.front().dwell_s, r.sets[0].points.back().dwell_s};
      s.y = {g.target, g.target};
      f.series.push_back(std::move(s));
    }
    // The range shows the target too, with some room (gnuplot would put it on the frame).
    double lo = g.target > 0.0 ? g.target : HUGE_VAL, hi = g.target > 0.0 ? g.target : 0.0;
    for (const Series& s : f.series) {
      for (double y : s.y) {
        lo = std::min(lo, y);
        hi = std::max(hi, y);
      }
    }
    if (hi > 0.0 && lo > 0.0) {
      f.y_min = std::pow(10.0, std::floor(std::log10(lo / 1.5)));
      f.y_max = std::pow(10.0, std::ceil(std::log10(hi * 1.5)));
    }
    page.panels.push_back(std::move(f));
  }
  return page;
}

}  // namespace fogcal::report
