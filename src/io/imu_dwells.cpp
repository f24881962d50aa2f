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

// A kept dwell and the run (label or detected segment) it comes from.
struct Piece {
  StaticSegment segment;
  std::string label;
  std::size_t run = 0;
};

// Splits each run at the time steps longer than max_gap; warns for every split run.
std::vector<Piece> split_at_gaps(const ImuSamples& log, const std::vector<Run>& runs,
                                 double max_gap, std::vector<std::string>& warnings) {
  std::vector<Piece> out;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const Run& run = runs[r];
    std::vector<std::size_t> cuts;  // first sample after each gap
    for (std::size_t i = run.segment.begin + 1; i < run.segment.end; ++i) {
      if (log.t_s[i] - log.t_s[i - 1] > max_gap) cuts.push_back(i);
    }
    if (cuts.empty()) {
      out.push_back({run.segment, run.label, r});
      continue;
    }
    std::string where;
    std::size_t begin = run.segment.begin;
    cuts.push_back(run.segment.end);
    for (std::size_t p = 0; p < cuts.size(); ++p) {
      out.push_back({{begin, cuts[p]}, fmt::format("{}.{}", run.label, p + 1), r});
      if (p + 1 < cuts.size()) {
        const std::size_t i = cuts[p];
        where += fmt::format("{}{:.3g} s at t = {:.6g} s", where.empty() ? "" : ", ",
                             log.t_s[i] - log.t_s[i - 1], log.t_s[i - 1] - log.t_s.front());
      }
      begin = cuts[p];
    }
    warnings.push_back(fmt::format(
        "dwell {} (t = {:.6g} s) has {} gap(s) longer than --max-gap {:.3g} s ({}): split into "
        "{}.1 .. {}.{}, each used on its own when long enough",
        run.label, log.t_s[run.segment.begin] - log.t_s.front(), cuts.size() - 1, max_gap, where,
        run.label, run.label, cuts.size()));
  }
  return out;
}

// The transition between kept dwells k and k + 1, or nothing (and why) when a time step in it is
// not the nominal interval.
std::optional<ImuTransition> cut_transition(const ImuSamples& log, const ImuDwellData& d, int k,
                                            const DwellExtractionOptions& o, std::string& why) {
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
      why = fmt::format(
          "the turn from dwell {} to dwell {} has a time step of {:.6g} s at t = {:.10g} s where "
          "the sample interval is {:.6g} s (a gap or a sample-rate change): its rotation cannot "
          "be integrated, and the rotation source goes without this turn",
          a.label, b.label, step, log.t_s[i - 1] - log.t_s.front(), log.dt_s);
      return std::nullopt;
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
  if (transitions.size() + 1 > std::max<std::size_t>(dwells.size(), 1)) {
    throw_input_error(source, 0,
                      fmt::format("{} dwells but {} transitions (expected at most one between "
                                  "each consecutive pair)",
                                  dwells.size(), transitions.size()));
  }
  for (std::size_t k = 0; k < transitions.size(); ++k) {
    const ImuTransition& t = transitions[k];
    const bool ordered = k == 0 || t.from > transitions[k - 1].from;
    if (!ordered || t.from < 0 || t.from + 1 >= size() || t.samples() < 1 || !(t.dt_s > 0.0)) {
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
  require_in_range("dwells.max_gap_s", max_gap_s, 0.0, 1e6);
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
  // Missing rows: a warning when some fall inside a dwell; when all are in the motion between
  // dwells only the rotation source cares (and the dropped turns are named below).
  if (const std::vector<TimeGap> gaps = find_time_gaps(log.t_s, log.dt_s); !gaps.empty()) {
    const bool in_dwell = std::any_of(gaps.begin(), gaps.end(), [&](const TimeGap& g) {
      return std::any_of(runs.begin(), runs.end(), [&](const Run& r) {
        return g.index > r.segment.begin && g.index < r.segment.end;
      });
    });
    (in_dwell ? d.warnings : d.transition_warnings).push_back(describe_time_gaps(gaps));
  }
  const double max_gap = o.max_gap_for(log.dt_s);
  std::vector<std::size_t> run_of;  // per kept dwell
  std::size_t dropped = 0;
  for (const Piece& r : split_at_gaps(log, runs, max_gap, d.warnings)) {
    ImuDwell w;
    w.label = r.label;
    w.begin = r.segment.begin;
    w.end = r.segment.end;
    w.start_s = log.t_s[w.begin] - log.t_s.front();
    w.dwell_s = static_cast<double>(w.end - w.begin) * log.dt_s;
    if (w.dwell_s < o.min_dwell_s) {
      d.warnings.push_back(fmt::format(
          "dwell {} at t = {:.6g} s holds {:.3g} s of static data, less than --min-dwell {:.3g} "
          "s: dropped (the turns on both sides are joined through it)",
          w.label, w.start_s, w.dwell_s, o.min_dwell_s));
      ++dropped;
      continue;
    }
    w.gyro = robust_mean(log.gyro, w.begin, w.end, o.segments.reject_sigma);
    if (d.has_accel) w.accel = robust_mean(log.accel, w.begin, w.end, o.segments.reject_sigma);
    if (log.temp_c && log.temp_c->size() == log.size()) {
      double sum = 0.0;
      for (std::size_t i = w.begin; i < w.end; ++i) sum += (*log.temp_c)[i];
      w.temp_c = sum / static_cast<double>(w.end - w.begin);
    }
    d.dwells.push_back(std::move(w));
    run_of.push_back(r.run);
  }
  if (d.size() < o.min_dwells) {
    throw_input_error(
        log.source, 0,
        fmt::format(
            "{} usable static dwell(s) found{}; at least {} are needed (a dwell is a "
            "static part of at least {:.3g} s{}, --min-dwell; a longer gap than --max-gap "
            "{:.3g} s splits one)",
            d.size(), dropped > 0 ? fmt::format(" ({} shorter one(s) dropped)", dropped) : "",
            o.min_dwells, std::max(o.min_dwell_s, o.segments.min_duration_s),
            log.labels ? ", by the position labels" : ", found by the static detector", max_gap));
  }
  for (int k = 0; k + 1 < d.size(); ++k) {
    std::string why;
    if (auto t = cut_transition(log, d, k, o, why)) {
      d.transitions.push_back(std::move(*t));
    } else if (run_of[static_cast<std::size_t>(k)] != run_of[static_cast<std::size_t>(k + 1)]) {
      d.transition_warnings.push_back(std::move(why));  // a split dwell is reported already
    }
  }
  return d;
}

}  // namespace fogcal
