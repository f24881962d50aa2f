#include "fogcal/report/allan_static_check.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "fogcal/core/error.hpp"

namespace fogcal::report {

namespace {

double median_of(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  double m = *mid;
  if (v.size() % 2 == 0) m = 0.5 * (m + *std::max_element(v.begin(), mid));
  return m;
}

}  // namespace

void StaticCheckOptions::validate() const {
  require_positive("static.window_s", window_s);
  require_in_range("static.min_windows", min_windows, 3, 1e6);
  require_in_range("static.min_window_samples", min_window_samples, 2, 1e9);
  require_in_range("static.threshold_sigma", threshold_sigma, 1.0, 1e6);
}

std::size_t StaticCheckOptions::min_samples() const {
  return static_cast<std::size_t>(min_windows) * static_cast<std::size_t>(min_window_samples);
}

std::string StaticCheckResult::summary() const {
  std::string thresholds;
  for (int a = 0; a < 3; ++a) {
    if (!checked[static_cast<std::size_t>(a)]) continue;
    thresholds +=
        fmt::format("{}{} {:.3g}", thresholds.empty() ? "" : ", ",
                    to_string(static_cast<AllanAxis>(a)), threshold[static_cast<std::size_t>(a)]);
  }
  if (is_static()) {
    return fmt::format(
        "static: no window of {} x {:.4g} s departs from the median by more than "
        "the thresholds ({} {})",
        windows, window_s, thresholds, unit);
  }
  std::string where;
  for (std::size_t i = 0; i < departures.size() && i < 5; ++i) {
    const StaticDeparture& d = departures[i];
    where += fmt::format("{}[{:.6g}, {:.6g}] s ({}; up to {:.3g} {} on {})", i ? ", " : "",
                         d.t_begin_s, d.t_end_s, d.axes, d.largest_departure, unit, d.largest_axis);
  }
  if (departures.size() > 5) where += fmt::format(" and {} more", departures.size() - 5);
  return fmt::format(
      "moves at t = {:.6g} s: {} of {} windows of {:.4g} s depart from the median "
      "by more than the thresholds ({} {}): {}",
      departures.front().t_begin_s, departing_windows, windows, window_s, thresholds, unit, where);
}

StaticCheckResult check_static(const AllanInput& in, const StaticCheckOptions& o) {
  o.validate();
  if (in.samples < o.min_samples()) {
    throw_input_error(
        in.source, 0,
        fmt::format("{} samples ({:.6g} s) are too short for an Allan analysis: at least {} are "
                    "needed ({} windows of {} samples for the static check, and more than a "
                    "decade of cluster times)",
                    in.samples, in.duration_s, o.min_samples(), o.min_windows,
                    o.min_window_samples));
  }
  StaticCheckResult r;
  r.unit = std::string(in.gyro_unit());
  const bool any_gyro = in.analysed[0] || in.analysed[1] || in.analysed[2];
  for (std::size_t a = 0; a < 3; ++a) r.checked[a] = any_gyro ? in.analysed[a] : true;
  std::size_t w = static_cast<std::size_t>(std::llround(o.window_s / in.dt_s));
  w = std::max(w, static_cast<std::size_t>(o.min_window_samples));
  w = std::min(w, in.samples / static_cast<std::size_t>(o.min_windows));
  r.window_samples = w;
  r.window_s = static_cast<double>(w) * in.dt_s;
  r.windows = in.samples / w;
  std::vector<std::vector<double>> means(3);
  for (std::size_t a = 0; a < 3; ++a) {
    if (!r.checked[a]) continue;
    const std::vector<double>& y = in.rate[a];
    if (y.size() != in.samples) {
      throw_input_error(in.source, 0,
                        fmt::format("the {} series has {} of {} samples: the static check needs it",
                                    to_string(static_cast<AllanAxis>(a)), y.size(), in.samples));
    }
    means[a].resize(r.windows);
    for (std::size_t i = 0; i < r.windows; ++i) {
      const std::size_t b = i * w, e = i + 1 == r.windows ? in.samples : b + w;
      long double s = 0.0L;
      for (std::size_t k = b; k < e; ++k) s += y[k];
      means[a][i] = static_cast<double>(s / static_cast<long double>(e - b));
    }
    r.median[a] = median_of(means[a]);
    std::vector<double> dev(r.windows);
    for (std::size_t i = 0; i < r.windows; ++i) dev[i] = std::abs(means[a][i] - r.median[a]);
    r.spread[a] = std::max(1.4826 * median_of(std::move(dev)), 1e-9 * std::abs(r.median[a]));
    r.threshold[a] = o.threshold_sigma * r.spread[a];
  }
  StaticDeparture* open = nullptr;
  for (std::size_t i = 0; i < r.windows; ++i) {
    std::string axes;
    double largest = 0.0;
    std::string largest_axis;
    for (std::size_t a = 0; a < 3; ++a) {
      if (!r.checked[a]) continue;
      const double d = std::abs(means[a][i] - r.median[a]);
      if (d > r.threshold[a]) {
        const std::string name(to_string(static_cast<AllanAxis>(a)));
        axes += (axes.empty() ? "" : ",") + name;
        if (d > largest) largest = d, largest_axis = name;
      }
    }
    if (axes.empty()) {
      open = nullptr;
      continue;
    }
    ++r.departing_windows;
    const double tb = in.time_of(i * w);
    const double te = in.time_of(i + 1 == r.windows ? in.samples : (i + 1) * w);
    if (open == nullptr) {
      r.departures.push_back({tb, te, 0, "", 0.0, ""});
      open = &r.departures.back();
    }
    open->t_end_s = te;
    ++open->windows;
    for (std::size_t p = 0; p < axes.size();) {
      const std::size_t q = std::min(axes.find(',', p), axes.size());
      const std::string name = axes.substr(p, q - p);
      if (open->axes.find(name) == std::string::npos) {
        open->axes += (open->axes.empty() ? "" : ",") + name;
      }
      p = q + 1;
    }
    if (largest > open->largest_departure) {
      open->largest_departure = largest;
      open->largest_axis = largest_axis;
    }
  }
  return r;
}

}  // namespace fogcal::report
