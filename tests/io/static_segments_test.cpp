// Positions from samples (io/static_segments.hpp) across gaps: a position with missing rows is
// split at the gap, short pieces dropped, all of it said in `warnings`.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "fogcal/io/imu_dwells.hpp"
#include "fogcal/io/static_segments.hpp"
#include "fogcal/sim/static_simulator.hpp"

namespace fogcal {
namespace {

// 24 positions of 60 s at 20 Hz; the rows [begin, end) deleted.
SampleLog samples_without(std::size_t begin, std::size_t end, bool labels = true) {
  static const SampleLog all = [] {
    StaticSimOptions o;
    o.samples = true;
    o.dwell_s = 60.0;
    o.rate_hz = 20.0;
    return *simulate_static(o).samples;
  }();
  SampleLog out;
  out.source = "static.csv";
  std::vector<std::size_t> keep;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (i < begin || i >= end) keep.push_back(i);
  }
  out.N.resize(static_cast<Eigen::Index>(keep.size()), 3);
  if (labels) out.position.emplace();
  for (std::size_t r = 0; r < keep.size(); ++r) {
    out.t_s.push_back(all.t_s[keep[r]]);
    out.N.row(static_cast<Eigen::Index>(r)) = all.N.row(static_cast<Eigen::Index>(keep[r]));
    if (labels) out.position->push_back((*all.position)[keep[r]]);
  }
  return out;
}

bool has(const std::vector<std::string>& v, const std::string& a, const std::string& b = "") {
  for (const auto& s : v) {
    if (s.find(a) != std::string::npos && s.find(b) != std::string::npos) return true;
  }
  return false;
}

constexpr std::size_t kDwell = 60 * 20;  // samples per position

TEST(PositionsFromSamples, AGapSplitsAPositionIntoTwo) {
  const std::size_t mid = 4 * kDwell + kDwell / 2;  // the middle of P05 / S05
  for (bool labels : {true, false}) {
    const StaticPositions p = positions_from_samples(samples_without(mid, mid + 20, labels), {});
    const std::string name = labels ? "P05" : "S05";
    ASSERT_EQ(p.size(), 25) << (labels ? "labelled" : "detected");
    EXPECT_EQ(p.labels[4], name + ".1");
    EXPECT_EQ(p.labels[5], name + ".2");
    EXPECT_GT(p.start_s[5], p.start_s[4] + p.dwell_s[4]);
    EXPECT_TRUE(has(p.warnings, "dwell " + name + " (t = ", "split into"));
    EXPECT_TRUE(has(p.warnings, "misses 20 row(s) in 1 gap(s)"));
    EXPECT_NO_THROW(p.check_consistent("static.csv"));
  }
  // Without a gap: no warning, the positions as before.
  const StaticPositions whole = positions_from_samples(samples_without(0, 0), {});
  EXPECT_EQ(whole.size(), 24);
  EXPECT_TRUE(whole.warnings.empty());
}

TEST(PositionsFromSamples, SplitsAtGapsExactlyAsTheDwellCutterDoes) {
  // One splitting for the static commands and calibrate: same pieces, same warning, same
  // default --max-gap (5 sample intervals: a 0.3 s step at 20 Hz splits, 0.2 s does not).
  for (const std::size_t missing : {5u, 3u}) {
    const std::size_t mid = 4 * kDwell + kDwell / 2;
    const SampleLog log = samples_without(mid, mid + missing);
    const StaticPositions p = positions_from_samples(log, {});
    DwellExtractionOptions o;
    o.min_dwell_s = 10.0;
    const ImuDwellData d = extract_imu_dwells(imu_samples_from_log(log, {}), o);
    ASSERT_EQ(p.size(), missing == 5 ? 25 : 24);
    ASSERT_EQ(d.size(), p.size());
    for (int k = 0; k < d.size(); ++k)
      EXPECT_EQ(d.dwells[static_cast<std::size_t>(k)].label, p.labels[static_cast<std::size_t>(k)]);
    const auto split = [](const std::vector<std::string>& w) {
      for (const std::string& s : w) {
        if (s.find("split into") != std::string::npos) return s;
      }
      return std::string();
    };
    EXPECT_EQ(split(p.warnings), split(d.warnings));
    EXPECT_EQ(split(p.warnings).empty(), missing == 3) << split(p.warnings);
  }
  EXPECT_DOUBLE_EQ(max_gap_or_default(0.0, 0.05), kDefaultMaxGapIntervals * 0.05);
  EXPECT_DOUBLE_EQ(max_gap_or_default(2.0, 0.05), 2.0);
}

TEST(PositionsFromSamples, APieceTooShortIsDroppedAndALabelComingBackIsNoGap) {
  // 5 s of P05 left after the gap: below the 10 s minimum.
  const std::size_t cut = 5 * kDwell - 5 * 20 - 40;
  const StaticPositions p = positions_from_samples(samples_without(cut, cut + 40), {});
  ASSERT_EQ(p.size(), 24);
  EXPECT_EQ(p.labels[4], "P05.1");
  EXPECT_TRUE(has(p.warnings, "dwell P05.2 at t = ", "dropped"));
  // Rows labelled P01 again at the end: the same position revisited, averaged with the first.
  SampleLog back = samples_without(0, 0);
  for (std::size_t i = back.size() - 100; i < back.size(); ++i) (*back.position)[i] = "P01";
  const StaticPositions q = positions_from_samples(back, {});
  EXPECT_EQ(q.size(), 24);
  EXPECT_TRUE(q.warnings.empty());
}

}  // namespace
}  // namespace fogcal
