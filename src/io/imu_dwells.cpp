#include "fogcal/io/imu_dwells.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "fogcal/core/error.hpp"
#include "fogcal/geo/units.hpp"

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
    std::vector<std::size_t> cuts = gap_cuts(log.t_s, run.segment.begin, run.segment.end, max_gap);
    if (cuts.empty()) {
      out.push_back({run.segment, run.label, r});
      continue;
    }
    warnings.push_back(describe_gap_split(log.t_s, run.label, run.segment.begin, cuts, max_gap));
    std::size_t begin = run.segment.begin;
    cuts.push_back(run.segment.end);
    for (std::size_t p = 0; p < cuts.size(); ++p) {
      out.push_back({{begin, cuts[p]}, fmt::format("{}.{}", run.label, p + 1), r});
      begin = cuts[p];
    }
  }
  return out;
}

// The transition from kept dwell k to kept dwell k + 1, between the static parts `from` and `to`
// (the dwells themselves, or a short piece of the same dwell split off at a gap: same attitude),
// or nothing (and why) when a time step in it is not the nominal interval.
std::optional<ImuTransition> cut_transition(const ImuSamples& log, const ImuDwellData& d, int k,
                                            const StaticSegment& from, const StaticSegment& to,
                                            const DwellExtractionOptions& o, std::string& why) {
  const ImuDwell& a = d.dwells[static_cast<std::size_t>(k)];
  const ImuDwell& b = d.dwells[static_cast<std::size_t>(k + 1)];
  // Start and end inside the averaged (static) parts, at most half a dwell deep.
  const auto margin = static_cast<std::size_t>(o.margin_samples);
  const std::size_t m_a = std::min(margin, (from.end - from.begin) / 2);
  const std::size_t m_b = std::min(margin, (to.end - to.begin) / 2);
  const std::size_t begin = std::max<std::size_t>(from.end - m_a, 1);
  const std::size_t end = to.begin + m_b;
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

// One turn between kept dwells as planned: the pieces it starts and ends in, whether it was kept.
struct Turn {
  std::string from, to;  // labels of the kept dwells
  std::size_t start = 0, end = 0;
  bool kept = false;
  std::string refused;  // why a short piece could not anchor it (tilted from its dwell)
};

// The angle between the mean specific forces of two static parts, rad.
double tilt_between(const ImuSamples& log, const StaticSegment& a, const StaticSegment& b,
                    double reject_sigma) {
  const Eigen::Vector3d fa = robust_mean(log.accel, a.begin, a.end, reject_sigma);
  const Eigen::Vector3d fb = robust_mean(log.accel, b.begin, b.end, reject_sigma);
  return std::atan2(fa.cross(fb).norm(), fa.dot(fb));
}

// What happens to the turns around the dropped piece p (of all the pieces), for its warning.
std::string dropped_piece_role(const std::vector<Piece>& pieces, std::size_t p,
                               const std::vector<Turn>& turns, bool kept_before, bool kept_after) {
  std::vector<std::string> parts;
  for (const Turn& t : turns) {
    if (pieces[t.start].run == pieces[t.end].run) continue;  // pieces of one dwell: no turn
    const std::string name = fmt::format("the turn from dwell {} to dwell {}", t.from, t.to);
    if (!t.kept && t.start <= p && p <= t.end) {
      parts.push_back(name + " is dropped for a gap (see its warning)" + t.refused);
    } else if (t.start == p) {
      parts.push_back(
          fmt::format("it remains the static start of {} (same attitude as {})", name, t.from));
    } else if (t.end == p) {
      parts.push_back(
          fmt::format("it remains the static end of {} (same attitude as {})", name, t.to));
    } else if (t.start < p && p < t.end) {
      parts.push_back(name + " is integrated through it");
    }
  }
  if (parts.empty()) {
    const bool split = pieces[p].label.find('.') != std::string::npos;
    const std::string what = split ? "the last static part" : "the last dwell";
    if (!kept_after) parts.push_back(what + ": no turn follows it");
    if (!kept_before)
      parts.push_back(split ? "the first static part: no turn precedes it"
                            : "the first dwell: no turn precedes it");
    if (parts.empty()) parts.push_back("no turn needs it");
  }
  std::string s;
  for (const std::string& x : parts) s += (s.empty() ? "" : "; ") + x;
  return s;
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
  require_in_range("dwells.anchor_tilt_rad", anchor_tilt_rad, 0.0, 0.1);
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
  const std::vector<Piece> pieces = split_at_gaps(log, runs, max_gap, d.warnings);
  std::vector<std::size_t> piece_of;  // per kept dwell, its index in pieces
  std::vector<double> dropped_s(pieces.size(), 0.0);
  for (std::size_t p = 0; p < pieces.size(); ++p) {
    const Piece& r = pieces[p];
    ImuDwell w;
    w.label = r.label;
    w.begin = r.segment.begin;
    w.end = r.segment.end;
    w.start_s = log.t_s[w.begin] - log.t_s.front();
    w.dwell_s = static_cast<double>(w.end - w.begin) * log.dt_s;
    if (w.dwell_s < o.min_dwell_s) {
      dropped_s[p] = w.dwell_s;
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
    piece_of.push_back(p);
  }
  const auto dropped = static_cast<std::size_t>(
      std::count_if(dropped_s.begin(), dropped_s.end(), [](double s) { return s > 0.0; }));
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
  // Each turn starts in the last static part of its first dwell's run before the next kept
  // dwell and ends in the first part of that dwell's run: a short piece split off at a gap has
  // its dwell's attitude and anchors the turn, so that the gap stays outside it, unless its
  // specific force shows a tilt from the kept piece (the unit moved during the gap).
  std::vector<Turn> turns;
  const auto anchors = [&](std::size_t kept, std::size_t piece, Turn& turn) {
    if (!d.has_accel || kept == piece) return true;
    const double tilt =
        tilt_between(log, pieces[kept].segment, pieces[piece].segment, o.segments.reject_sigma);
    if (tilt <= o.anchor_tilt_rad) return true;
    turn.refused = fmt::format("; {} is tilted {:.3g}\" from {}, so it cannot stand in for it",
                               pieces[piece].label, tilt / units::kArcsec, pieces[kept].label);
    return false;
  };
  for (int k = 0; k + 1 < d.size(); ++k) {
    const std::size_t pa = piece_of[static_cast<std::size_t>(k)];
    const std::size_t pb = piece_of[static_cast<std::size_t>(k + 1)];
    Turn turn{d.dwells[static_cast<std::size_t>(k)].label,
              d.dwells[static_cast<std::size_t>(k + 1)].label,
              pa,
              pb,
              false,
              {}};
    if (pieces[pa].run != pieces[pb].run) {
      while (turn.start + 1 < pb && pieces[turn.start + 1].run == pieces[pa].run) ++turn.start;
      while (turn.end > pa + 1 && pieces[turn.end - 1].run == pieces[pb].run) --turn.end;
      if (!anchors(pa, turn.start, turn)) turn.start = pa;
      if (!anchors(pb, turn.end, turn)) turn.end = pb;
    }
    std::string why;
    if (auto t = cut_transition(log, d, k, pieces[turn.start].segment, pieces[turn.end].segment, o,
                                why)) {
      d.transitions.push_back(std::move(*t));
      turn.kept = true;
    } else if (pieces[pa].run != pieces[pb].run) {
      d.transition_warnings.push_back(std::move(why));  // a split dwell is reported already
    }
    turns.push_back(std::move(turn));
  }
  for (std::size_t p = 0; p < pieces.size(); ++p) {
    if (!(dropped_s[p] > 0.0)) continue;
    const bool before = !piece_of.empty() && piece_of.front() < p;
    const bool after = !piece_of.empty() && piece_of.back() > p;
    d.warnings.push_back(fmt::format(
        "dwell {} at t = {:.6g} s holds {:.3g} s of static data, less than --min-dwell {:.3g} "
        "s: dropped ({})",
        pieces[p].label, log.t_s[pieces[p].segment.begin] - log.t_s.front(), dropped_s[p],
        o.min_dwell_s, dropped_piece_role(pieces, p, turns, before, after)));
  }
  return d;
}

}  // namespace fogcal
