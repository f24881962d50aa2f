#include "fogcal/report/nav_figures.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "fogcal/geo/earth.hpp"
#include "fogcal/geo/units.hpp"
#include "fogcal/report/figure_style.hpp"

namespace fogcal::report {

namespace {

constexpr double kLongRunS = 3.0 * units::kHour;  // beyond: hours and nautical miles
constexpr double kKmBeyondM = 5000.0;             // tracks wider than this in km

}  // namespace

FigurePage position_error_figure(const std::vector<std::string>& names,
                                 const std::vector<const nav::PositionErrors*>& errors) {
  double span = 0.0;
  for (const auto* e : errors) {
    if (!e->t_s.empty()) span = std::max(span, e->t_s.back() - e->t_s.front());
  }
  const bool long_run = span > kLongRunS;
  const double t_unit = long_run ? units::kHour : 60.0;
  const double len_unit = long_run ? units::kNauticalMile : 1.0;
  const std::string len = long_run ? "nmi" : "m";
  struct Component {
    const char* title;
    std::vector<double> nav::PositionErrors::*values;
  };
  const Component components[3] = {
      {"horizontal error (paper eq. 15)", &nav::PositionErrors::horizontal_m},
      {"North error", &nav::PositionErrors::north_m},
      {"East error", &nav::PositionErrors::east_m}};
  FigurePage page;
  page.columns = 1;
  for (const Component& c : components) {
    Figure f;
    f.title = c.title;
    f.xlabel = long_run ? "time after alignment (h)" : "time after alignment (min)";
    f.ylabel = fmt::format("{} ({})", c.title, len);
    f.key = c.values == &nav::PositionErrors::horizontal_m ? "outside right top" : "off";
    f.width_px = 1000;
    f.height_px = 330;
    for (std::size_t i = 0; i < errors.size(); ++i) {
      Series s;
      const std::string name = i < names.size() ? names[i] : "run";
      s.name = method_style(name).label;
      apply_style(s, name);
      const nav::PositionErrors& e = *errors[i];
      for (std::size_t k = 0; k < e.t_s.size(); ++k) {
        s.x.push_back((e.t_s[k] - e.t_s.front()) / t_unit);
        s.y.push_back((e.*c.values)[k] / len_unit);
      }
      f.series.push_back(std::move(s));
    }
    page.panels.push_back(std::move(f));
  }
  return page;
}

Figure trajectory_figure(const std::vector<std::string>& names,
                         const std::vector<const TrajectoryLog*>& runs,
                         const TrajectoryLog* reference, const Geodetic& origin) {
  Figure f;
  f.title = "Trajectory";
  f.equal_axes = true;
  f.width_px = 800;
  f.height_px = 800;
  const double c = std::cos(origin.lat_rad);
  double x_lo = 0.0, x_hi = 0.0, y_lo = 0.0, y_hi = 0.0;
  auto add = [&](const TrajectoryLog& log, const std::string& name) {
    Series s;
    s.name = name == "reference" ? "reference (position truth)" : method_style(name).label;
    apply_style(s, name);
    for (const auto& p : log.points()) {
      s.x.push_back(wgs84::kA * (p.pos.lon_rad - origin.lon_rad) * c);
      s.y.push_back(wgs84::kA * (p.pos.lat_rad - origin.lat_rad));
      x_lo = std::min(x_lo, s.x.back());
      x_hi = std::max(x_hi, s.x.back());
      y_lo = std::min(y_lo, s.y.back());
      y_hi = std::max(y_hi, s.y.back());
    }
    f.series.push_back(std::move(s));
  };
  if (reference != nullptr && !reference->empty()) add(*reference, "reference");
  for (std::size_t i = 0; i < runs.size(); ++i) add(*runs[i], i < names.size() ? names[i] : "run");
  // A square window: the shorter extent padded to the longer one.
  const double half = 0.55 * std::max({x_hi - x_lo, y_hi - y_lo, 1.0});
  const bool km = 2.0 * half > kKmBeyondM;
  const double unit = km ? 1000.0 : 1.0;
  for (auto& s : f.series) {
    for (double& v : s.x) v /= unit;
    for (double& v : s.y) v /= unit;
  }
  const double xc = 0.5 * (x_lo + x_hi) / unit, yc = 0.5 * (y_lo + y_hi) / unit;
  f.x_min = xc - half / unit;
  f.x_max = xc + half / unit;
  f.y_min = yc - half / unit;
  f.y_max = yc + half / unit;
  f.xlabel = km ? "East of the start (km)" : "East of the start (m)";
  f.ylabel = km ? "North of the start (km)" : "North of the start (m)";
  f.key = "outside bottom center horizontal";
  return f;
}

std::vector<std::string> NavigatePlotPaths::images(bool with_trajectory) const {
  std::vector<std::string> out{errors.string()};
  if (with_trajectory) out.push_back(trajectory.string());
  return out;
}

NavigatePlotPaths navigate_plot_paths(const std::filesystem::path& plot) {
  const FigureFiles f = figure_files(plot);
  NavigatePlotPaths p;
  p.errors = f.image;
  std::filesystem::path stem = f.image;
  stem.replace_extension();
  p.trajectory = stem.string() + "_trajectory" + f.image.extension().string();
  return p;
}

std::vector<std::filesystem::path> write_navigate_figures(
    const judge::LogVerdict& v, const std::vector<judge::CoefficientSet>& sets,
    const TrajectoryLog* reference, const NavigatePlotPaths& paths, bool force) {
  std::vector<std::string> names;
  std::vector<const nav::PositionErrors*> errors;
  std::vector<const TrajectoryLog*> tracks;
  for (std::size_t i = 0; i < v.runs.size(); ++i) {
    names.push_back(i < sets.size() ? sets[i].name : "identity");
    errors.push_back(&v.runs[i].errors);
    tracks.push_back(&v.runs[i].trajectory);
  }
  write_figure(position_error_figure(names, errors), paths.errors, force);
  std::vector<std::filesystem::path> written{paths.errors};
  if (reference != nullptr && !v.runs.empty()) {
    write_figure(trajectory_figure(names, tracks, reference, v.runs.front().initial_position),
                 paths.trajectory, force);
    written.push_back(paths.trajectory);
  }
  return written;
}

}  // namespace fogcal::report
