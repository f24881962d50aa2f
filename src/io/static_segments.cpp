#include "fogcal/io/static_segments.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include <fmt/format.h>

#include "fogcal/core/error.hpp"
#include "fogcal/io/imu_samples.hpp"

namespace fogcal {

void StaticSegmentOptions::validate() const {
  require_positive("segments.window_s", window_s);
  require_positive("segments.threshold_sigma", threshold_sigma);
  require_in_range("segments.min_threshold", min_threshold, 0.0, 1e12);
  require_positive("segments.min_duration_s", min_duration_s);
  require_in_range("segments.trim_windows", trim_windows, 0, 1000);
  require_positive("segments.reject_sigma", reject_sigma);
  require_in_range("segments.max_gap_s", max_gap_s, 0.0, 1e6);
}

namespace {

double median_of(std::vector<double>& v) {
  const std::size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid), v.end());
  double m = v[mid];
  if (v.size() % 2 == 0) {
    m = 0.5 * (m + *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid)));
  }
  return m;
}

double median_sample_interval(const std::vector<double>& t) {
  std::vector<double> d;
  d.reserve(t.size());
  for (std::size_t i = 1; i < t.size(); ++i) d.push_back(t[i] - t[i - 1]);
  return median_of(d);
}

}  // namespace

namespace {

// Reorders v so that [cut, n - cut) holds its central values (two selections, no sort).
void partition_central(std::vector<double>& v, std::size_t cut) {
  if (cut == 0) return;
  const auto b = v.begin(), e = v.end();
  const auto c = static_cast<std::ptrdiff_t>(cut);
  std::nth_element(b, b + c, e);
  std::nth_element(b + c, e - c, e);
}

// Mean of the central part of v (a fraction `trim` dropped at each end). Immune to a few
// spikes and, unlike the median, not quantised on integer-count data.
double trimmed_mean(std::vector<double>& v, double trim) {
  const auto cut = static_cast<std::size_t>(std::floor(trim * static_cast<double>(v.size())));
  partition_central(v, cut);
  double sum = 0.0;
  for (std::size_t i = cut; i < v.size() - cut; ++i) sum += v[i];
  return sum / static_cast<double>(v.size() - 2 * cut);
}

// Standard deviation of the central 98 % of the values (v is reordered).
double central_std(std::vector<double>& v) {
  const auto cut = static_cast<std::size_t>(std::floor(0.01 * static_cast<double>(v.size())));
  partition_central(v, cut);
  double s1 = 0.0, s2 = 0.0;
  const std::size_t n = v.size() - 2 * cut;
  for (std::size_t i = cut; i < v.size() - cut; ++i) s1 += v[i];
  const double mean = s1 / static_cast<double>(n);
  for (std::size_t i = cut; i < v.size() - cut; ++i) s2 += (v[i] - mean) * (v[i] - mean);
  return std::sqrt(s2 / static_cast<double>(n));
}

}  // namespace

Eigen::Vector3d robust_mean(const Eigen::Matrix<double, Eigen::Dynamic, 3>& X, std::size_t begin,
                            std::size_t end, double reject_sigma) {
  const std::size_t n = end - begin;
  Eigen::Vector3d med, scale;
  std::vector<double> buf(n);
  for (int a = 0; a < 3; ++a) {
    for (std::size_t i = 0; i < n; ++i) buf[i] = X(static_cast<Eigen::Index>(begin + i), a);
    med[a] = median_of(buf);
    const double spread = central_std(buf);
    // The resolution of the data near the median: the smallest non-zero distance of a sample
    // from it (quantised data: one count, or half of one; continuous data: tiny).
    double step = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      buf[i] = std::abs(X(static_cast<Eigen::Index>(begin + i), a) - med[a]);
      if (buf[i] > 0.0 && (step == 0.0 || buf[i] < step)) step = buf[i];
    }
    // Quantised (integer-count) data can have MAD = 0: the central spread is the floor; and a
    // sample one count from the median is never an outlier (with the remainder carried from
    // sample to sample, as in a PSINS log, those counts hold the sub-count part of the mean).
    scale[a] = std::max({1.4826 * median_of(buf), spread, step});
  }
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  std::size_t kept = 0;
  for (std::size_t i = begin; i < end; ++i) {
    const Eigen::Vector3d x = X.row(static_cast<Eigen::Index>(i)).transpose();
    bool ok = true;
    for (int a = 0; a < 3; ++a) {
      if (std::abs(x[a] - med[a]) > reject_sigma * scale[a] && scale[a] > 0.0) ok = false;
    }
    if (ok) {
      sum += x;
      ++kept;
    }
  }
  return kept > 0 ? Eigen::Vector3d(sum / static_cast<double>(kept)) : med;
}

std::vector<StaticSegment> detect_static_segments(const Eigen::Matrix<double, Eigen::Dynamic, 3>& N,
                                                  double dt_s, const StaticSegmentOptions& o) {
  o.validate();
  require_positive("dt_s", dt_s);
  const auto n = static_cast<std::size_t>(N.rows());
  const std::size_t w =
      std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(o.window_s / dt_s)));
  const std::size_t nw = n / w;
  std::vector<StaticSegment> out;
  if (nw < 2) return out;
  // Per-window 10 %-trimmed means (immune to spikes, not quantised).
  Eigen::Matrix<double, Eigen::Dynamic, 3> med(static_cast<Eigen::Index>(nw), 3);
  std::vector<double> buf(w);
  for (std::size_t j = 0; j < nw; ++j) {
    for (int a = 0; a < 3; ++a) {
      for (std::size_t i = 0; i < w; ++i) buf[i] = N(static_cast<Eigen::Index>(j * w + i), a);
      med(static_cast<Eigen::Index>(j), a) = trimmed_mean(buf, 0.1);
    }
  }
  // Robust noise of successive window medians, per axis. Quantised data (integer counts of a
  // few units per sample, as in a PSINS text log) can make most successive summaries equal and
  // that MAD 0; the floor is what the samples' own scatter predicts for the difference of two
  // window means, sqrt(2 / w) times the median within-window standard deviation.
  Eigen::Vector3d thr;
  std::vector<double> diffs(nw - 1), spreads(nw);
  for (int a = 0; a < 3; ++a) {
    for (std::size_t j = 1; j < nw; ++j) {
      diffs[j - 1] =
          med(static_cast<Eigen::Index>(j), a) - med(static_cast<Eigen::Index>(j - 1), a);
    }
    std::vector<double> tmp = diffs;
    const double c = median_of(tmp);
    for (auto& d : tmp) d = std::abs(d - c);
    for (std::size_t j = 0; j < nw; ++j) {
      const auto col =
          N.col(a).segment(static_cast<Eigen::Index>(j * w), static_cast<Eigen::Index>(w));
      spreads[j] = std::sqrt((col.array() - col.mean()).square().mean());
    }
    const double white = std::sqrt(2.0 / static_cast<double>(w)) * median_of(spreads);
    thr[a] =
        std::max(o.threshold_sigma * std::max(1.4826 * median_of(tmp), white), o.min_threshold);
  }
  // Runs of windows whose medians stay within the threshold of their predecessor.
  std::vector<std::pair<std::size_t, std::size_t>> runs;  // window index range [a, b)
  std::size_t start = 0;
  for (std::size_t j = 1; j <= nw; ++j) {
    bool brk = j == nw;
    if (!brk) {
      for (int a = 0; a < 3; ++a) {
        if (std::abs(med(static_cast<Eigen::Index>(j), a) -
                     med(static_cast<Eigen::Index>(j - 1), a)) > thr[a])
          brk = true;
      }
    }
    if (brk) {
      runs.emplace_back(start, j);
      start = j;
    }
  }
  const auto trim = static_cast<std::size_t>(o.trim_windows);
  const auto min_windows =
      static_cast<std::size_t>(std::ceil(o.min_duration_s / (static_cast<double>(w) * dt_s)));
  std::vector<std::pair<std::size_t, std::size_t>> kept;
  std::vector<double> norms;
  for (auto [a, b] : runs) {
    if (b - a < 2 * trim + std::max<std::size_t>(min_windows, 1)) continue;
    kept.emplace_back(a + trim, b - trim);
    norms.push_back(med.row(static_cast<Eigen::Index>((a + b) / 2)).norm());
  }
  if (kept.empty()) return out;
  // A steady rotation also looks static: keep only segments whose rate norm is that of the
  // majority (a static triad senses the Earth rate, whatever the attitude).
  std::vector<double> tmp = norms;
  const double typical = median_of(tmp);
  for (std::size_t i = 0; i < kept.size(); ++i) {
    if (norms[i] < 0.5 * typical || norms[i] > 1.5 * typical) continue;
    out.push_back({kept[i].first * w, kept[i].second * w});
  }
  return out;
}

namespace {

// Splits the rows of one position at the time steps longer than max_gap between adjacent rows
// (rows of a label that comes back later are not a gap); names the pieces label.1, label.2 ...
// and warns. Pieces shorter than min_duration_s are dropped, with a warning.
std::vector<std::pair<std::string, std::vector<std::size_t>>> split_position(
    const SampleLog& log, const std::string& label, const std::vector<std::size_t>& rows, double dt,
    double max_gap, double min_duration_s, std::vector<std::string>& warnings) {
  std::vector<std::size_t> cuts;  // over each stretch of adjacent rows
  for (std::size_t s = 0, e = 1; s < rows.size(); s = e++) {
    while (e < rows.size() && rows[e] == rows[e - 1] + 1) ++e;
    const std::vector<std::size_t> c = gap_cuts(log.t_s, rows[s], rows[e - 1] + 1, max_gap);
    cuts.insert(cuts.end(), c.begin(), c.end());
  }
  std::vector<std::pair<std::string, std::vector<std::size_t>>> out;
  if (cuts.empty()) {
    out.emplace_back(label, rows);
    return out;
  }
  warnings.push_back(describe_gap_split(log.t_s, label, rows.front(), cuts, max_gap));
  std::vector<std::vector<std::size_t>> pieces(1);
  std::size_t next = 0;
  for (const std::size_t row : rows) {
    if (next < cuts.size() && row == cuts[next]) {
      pieces.emplace_back();
      ++next;
    }
    pieces.back().push_back(row);
  }
  for (std::size_t p = 0; p < pieces.size(); ++p) {
    std::string name = fmt::format("{}.{}", label, p + 1);
    const double length = static_cast<double>(pieces[p].size()) * dt;
    if (length < min_duration_s) {
      warnings.push_back(
          fmt::format("dwell {} at t = {:.6g} s holds {:.3g} s, less than the {:.3g} s a static "
                      "position needs: "
                      "dropped",
                      name, log.t_s[pieces[p].front()] - log.t_s.front(), length, min_duration_s));
      continue;
    }
    out.emplace_back(std::move(name), std::move(pieces[p]));
  }
  return out;
}

}  // namespace

StaticPositions positions_from_samples(const SampleLog& log, const StaticSegmentOptions& o) {
  o.validate();
  if (log.size() < 2) throw_input_error(log.source, 0, "fewer than 2 samples");
  const double dt = median_sample_interval(log.t_s);
  const double max_gap = max_gap_or_default(o.max_gap_s, dt);
  StaticPositions p;
  if (std::string gaps = describe_time_gaps(find_time_gaps(log.t_s, dt)); !gaps.empty()) {
    p.warnings.push_back(std::move(gaps));
  }
  // Rows of each position, in order of first appearance.
  std::vector<std::pair<std::string, std::vector<std::size_t>>> groups;
  if (log.position) {
    // Group samples by label; "transition" and "" are motion.
    std::map<std::string, std::size_t> at;
    for (std::size_t i = 0; i < log.size(); ++i) {
      const std::string& l = (*log.position)[i];
      if (l.empty() || l == "transition") continue;
      auto [it, fresh] = at.try_emplace(l, groups.size());
      if (fresh) groups.emplace_back(l, std::vector<std::size_t>());
      groups[it->second].second.push_back(i);
    }
  } else {
    const auto segs = detect_static_segments(log.N, dt, o);
    for (std::size_t s = 0; s < segs.size(); ++s) {
      std::vector<std::size_t> rows(segs[s].end - segs[s].begin);
      for (std::size_t i = 0; i < rows.size(); ++i) rows[i] = segs[s].begin + i;
      groups.emplace_back(fmt::format("S{:02d}", s + 1), std::move(rows));
    }
  }
  std::vector<Eigen::Vector3d> means;
  for (const auto& [label, rows] : groups) {
    for (const auto& [name, idx] :
         split_position(log, label, rows, dt, max_gap, o.min_duration_s, p.warnings)) {
      Eigen::Matrix<double, Eigen::Dynamic, 3> X(static_cast<Eigen::Index>(idx.size()), 3);
      for (std::size_t i = 0; i < idx.size(); ++i)
        X.row(static_cast<Eigen::Index>(i)) = log.N.row(static_cast<Eigen::Index>(idx[i]));
      means.push_back(robust_mean(X, 0, idx.size(), o.reject_sigma));
      p.labels.push_back(name);
      p.dwell_s.push_back(static_cast<double>(idx.size()) * dt);
      p.start_s.push_back(log.t_s[idx.front()] - log.t_s.front());
    }
  }
  p.N.resize(static_cast<Eigen::Index>(means.size()), 3);
  for (std::size_t i = 0; i < means.size(); ++i)
    p.N.row(static_cast<Eigen::Index>(i)) = means[i].transpose();
  return p;
}

}  // namespace fogcal
