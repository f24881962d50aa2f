#include "fogcal/io/imu_dwells.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "fogcal/core/error.hpp"

namespace fogcal {

namespace {

struct Run {
  StaticSegment segment;
  std::string label;
};

// Contiguous runs of one label; "" and "transition" mark motion.
std::vector<Run> label_runs(const std::vector<std::string>& labels) {
  std::vector<Run> runs;
  bool open = false;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const std::string& l = labels[i];
    const bool motion = l.empty() || l == "transition";
    if (open && (motion || l != runs.back().label)) {
      runs.back().segment.end = i;
      open = false;
    }
    if (!motion && !open) {
      runs.push_back({{i, i}, l});
      open = true;
    }
  }
  if (open) runs.back().segment.end = labels.size();
  return runs;
}

std::vector<Run> detected_runs(const ImuSamples& log, const StaticSegmentOptions& o) {
  std::vector<Run> runs;
  for (const StaticSegment& s : detect_static_segments(log.gyro, log.dt_s, o)) {
    runs.push_back({s, fmt::format("S{:02d}", runs.size() + 1)});
  }
  return runs;
}

ImuTransition cut_transition(const ImuSamples& log, const ImuDwellData& d, int k,
                             const DwellExtractionOptions& o) {
  const ImuDwell& a = d.dwells[static_cast<std::size_t>(k)];
  const ImuDwell& b = d.dwells[static_cast<std::size_t>(k + 1)];
  // Start and end inside the averaged (static) parts, at most half a dwell deep.
  const auto margin = static_cast<std::size_t>(o.margin_samples);
  const std::size_t m_a = std::min(margin, (a.end - a.begin) / 2);
  const std::size_t m_b = std::min(margin, (b.end - b.begin) / 2);
  const std::size_t begin = std::max<std::size_t>(a.end - m_a, 1);
  const std::size_t end = b.begin + m_b;
  for (std::size_t i = begin; i < end; ++i) {
    const double step = log.t_s[i] - log.t_s[i - 1];
    if (std::abs(step - log.dt_s) > o.step_tolerance * log.dt_s) {
      throw_input_error(
          log.source, 0,
          fmt::format("the transition from dwell {} to dwell {} has a time step of {:.6g} s at "
                      "t = {:.10g} s where the sample interval is {:.6g} s (a gap or a "
                      "sample-rate change): the rotation between the dwells cannot be "
                      "integrated; uninterrupted samples at one rate are expected through every "
                      "transition",
                      a.label, b.label, step, log.t_s[i], log.dt_s));
    }
  }
  ImuTransition t;
  t.from = k;
  t.dt_s = log.dt_s;
  t.start_s = log.t_s[begin - 1] - log.t_s.front();
  const auto first = static_cast<Eigen::Index>(begin - 1);
  const auto cols = static_cast<Eigen::Index>(end - begin + 1);
  t.gyro = log.gyro.middleRows(first, cols).transpose();
  return t;
}

}  // namespace

void ImuDwellData::check_consistent() const {
  if (!transitions.empty() && transitions.size() + 1 != dwells.size()) {
    throw_input_error(source, 0,
                      fmt::format("{} dwells but {} transitions (expected one between each "
                                  "consecutive pair)",
                                  dwells.size(), transitions.size()));
  }
  for (std::size_t k = 0; k < transitions.size(); ++k) {
    const ImuTransition& t = transitions[k];
    if (t.from != static_cast<int>(k) || t.samples() < 1 || !(t.dt_s > 0.0)) {
      throw_input_error(source, 0, fmt::format("transition {} is malformed", k + 1));
    }
  }
  for (std::size_t k = 0; k < dwells.size(); ++k) {
    const ImuDwell& w = dwells[k];
    if (!(w.dwell_s > 0.0) || !w.gyro.allFinite() || !w.accel.allFinite()) {
      throw_input_error(source, 0, fmt::format("dwell {} is malformed", w.label));
    }
  }
}

void DwellExtractionOptions::validate() const {
  segments.validate();
  require_positive("dwells.min_dwell_s", min_dwell_s);
  if (min_dwells < 1) throw_option_error("dwells.min_dwells", "must be at least 1");
  require_in_range("dwells.margin_samples", margin_samples, 1, 100000);
  require_in_range("dwells.step_tolerance", step_tolerance, 1e-6, 0.5);
}

ImuDwellData extract_imu_dwells(const ImuSamples& log, const DwellExtractionOptions& o) {
  o.validate();
  if (log.size() < 2) throw_input_error(log.source, 0, "fewer than 2 samples");
  ImuDwellData d;
  d.source = log.source;
  d.gyro_unit = log.gyro_unit;
  d.has_accel = log.has_accel();
  d.dt_s = log.dt_s;
  d.site = log.site;
  const std::vector<Run> runs =
      log.labels ? label_runs(*log.labels) : detected_runs(log, o.segments);
  for (const Run& r : runs) {
    ImuDwell w;
    w.label = r.label;
    w.begin = r.segment.begin;
    w.end = r.segment.end;
    w.start_s = log.t_s[w.begin] - log.t_s.front();
    w.dwell_s = static_cast<double>(w.end - w.begin) * log.dt_s;
    if (w.dwell_s < o.min_dwell_s) {
      throw_input_error(log.source, 0,
                        fmt::format("dwell {} at t = {:.6g} s holds {:.3g} s of static data; at "
                                    "least {:.3g} s are needed to average a dwell (longer dwells, "
                                    "or a lower --min-dwell)",
                                    w.label, w.start_s, w.dwell_s, o.min_dwell_s));
    }
    w.gyro = robust_mean(log.gyro, w.begin, w.end, o.segments.reject_sigma);
    if (d.has_accel) w.accel = robust_mean(log.accel, w.begin, w.end, o.segments.reject_sigma);
    d.dwells.push_back(std::move(w));
  }
  if (d.size() < o.min_dwells) {
    throw_input_error(
        log.source, 0,
        fmt::format("{} static dwell(s) found; at least {} are needed (a dwell is a static part "
                    "of at least {:.3g} s{})",
                    d.size(), o.min_dwells, std::max(o.min_dwell_s, o.segments.min_duration_s),
                    log.labels ? ", by the position labels" : ", found by the static detector"));
  }
  for (int k = 0; k + 1 < d.size(); ++k) d.transitions.push_back(cut_transition(log, d, k, o));
  return d;
}

}  // namespace fogcal
