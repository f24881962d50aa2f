// The cutting of a hand-rotated log into dwells and turns (io/imu_dwells.hpp) on imperfect
// logs: short dwells dropped, gaps splitting a dwell or dropping a turn, missing rows reported.
#include <algorithm>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "fogcal/core/error.hpp"
#include "fogcal/io/imu_dwells.hpp"
#include "fogcal/sim/rotation_simulator.hpp"

namespace fogcal::testing {
namespace {

// One experiment: 24 dwells of 70 s at 20 Hz, joined by single-axis turns.
struct Experiment {
  RotationSimResult sim;
  Experiment() {
    RotationSimOptions o;
    o.schedule.dwell_s = 70.0;
    o.schedule.rate_hz = 20.0;
    o.seed = o.schedule.seed = 5;
    sim = simulate_rotation_schedule(o);
  }
  static const Experiment& get() {
    static const Experiment e;
    return e;
  }
  const RotationSchedule& schedule() const { return sim.schedule; }
  std::size_t dwell_mid(std::size_t k) const {
    return schedule().dwell_start[k] + schedule().dwell_samples / 2;
  }
  std::size_t turn_mid(std::size_t k) const {
    const RotationSchedule& s = schedule();
    return (s.dwell_start[k] + s.dwell_samples + s.dwell_start[k + 1]) / 2;
  }
};

// The log with the rows [begin, end) deleted (a gap), optionally without its labels.
ImuSamples log_without(std::size_t begin, std::size_t end, bool labels = true) {
  const SampleLog& in = Experiment::get().sim.samples;
  SampleLog out;
  out.source = "sim.csv";
  std::vector<std::size_t> keep;
  for (std::size_t i = 0; i < in.size(); ++i) {
    if (i < begin || i >= end) keep.push_back(i);
  }
  const auto n = static_cast<Eigen::Index>(keep.size());
  out.N.resize(n, 3);
  out.accel.emplace(n, 3);
  if (labels) out.position.emplace();
  for (std::size_t r = 0; r < keep.size(); ++r) {
    const auto i = static_cast<Eigen::Index>(keep[r]);
    out.t_s.push_back(in.t_s[keep[r]]);
    out.N.row(static_cast<Eigen::Index>(r)) = in.N.row(i);
    out.accel->row(static_cast<Eigen::Index>(r)) = in.accel->row(i);
    if (labels) out.position->push_back((*in.position)[keep[r]]);
  }
  return imu_samples_from_log(std::move(out), ImuSamplesOptions{});
}

bool any_has(const std::vector<std::string>& v, const std::vector<std::string>& words) {
  return std::any_of(v.begin(), v.end(), [&](const std::string& s) {
    return std::all_of(words.begin(), words.end(),
                       [&](const std::string& w) { return s.find(w) != std::string::npos; });
  });
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += x + "\n";
  return s;
}

std::vector<std::string> labels_of(const ImuDwellData& d) {
  std::vector<std::string> l;
  for (const ImuDwell& w : d.dwells) l.push_back(w.label);
  return l;
}

TEST(ImuDwells, AGapFreeLogHasEveryDwellAndTurnAndNoWarning) {
  const ImuDwellData d = extract_imu_dwells(log_without(0, 0));
  EXPECT_EQ(d.size(), 24);
  EXPECT_EQ(d.transitions.size(), 23u);
  EXPECT_TRUE(d.warnings.empty()) << joined(d.warnings);
  EXPECT_TRUE(d.transition_warnings.empty()) << joined(d.transition_warnings);
}

TEST(ImuDwells, EachDwellCarriesItsMeanTemperature) {
  ImuSamples log = log_without(0, 0);
  EXPECT_FALSE(extract_imu_dwells(log).dwells[0].temp_c.has_value());
  // A ramp of 1 mK per sample: the mean over [begin, end) is the value at (begin + end - 1) / 2.
  log.temp_c.emplace();
  for (std::size_t i = 0; i < log.size(); ++i) log.temp_c->push_back(20.0 + 1e-3 * i);
  const ImuDwellData d = extract_imu_dwells(log);
  ASSERT_EQ(d.size(), 24);
  for (const ImuDwell& w : d.dwells) {
    ASSERT_TRUE(w.temp_c.has_value()) << w.label;
    EXPECT_NEAR(*w.temp_c, 20.0 + 1e-3 * 0.5 * static_cast<double>(w.begin + w.end - 1), 1e-9)
        << w.label;
  }
  EXPECT_GT(*d.dwells.back().temp_c, *d.dwells.front().temp_c);
}

TEST(ImuDwells, AShortDwellIsDroppedAndTheTurnsAroundItJoinThroughIt) {
  // Dwell P10 cut to its first 15 s: its other samples labelled as motion (no gap).
  ImuSamples log = log_without(0, 0);
  const Experiment& e = Experiment::get();
  const std::size_t p10 = e.schedule().dwell_start[9];
  const std::size_t kept = 15 * 20;
  for (std::size_t i = p10 + kept; i < p10 + e.schedule().dwell_samples; ++i) {
    (*log.labels)[i] = "transition";
  }
  const ImuDwellData d = extract_imu_dwells(log);
  ASSERT_EQ(d.size(), 23);
  const std::vector<std::string> labels = labels_of(d);
  EXPECT_EQ(std::count(labels.begin(), labels.end(), "P10"), 0);
  EXPECT_TRUE(any_has(d.warnings, {"dwell P10", "holds 15 s", "--min-dwell 30 s", "dropped",
                                   "the turn from dwell P09 to dwell P11 is integrated through"}))
      << joined(d.warnings);
  // One turn from P09 to P11, through P10's samples: longer than the dwell dropped.
  ASSERT_EQ(d.transitions.size(), 22u);
  EXPECT_EQ(d.dwells[9].label, "P11");
  const ImuTransition& joined_turn = d.transitions[8];
  EXPECT_EQ(joined_turn.from, 8);
  EXPECT_GT(joined_turn.duration_s(), 70.0);
  EXPECT_NO_THROW(d.check_consistent());
  // Above a lower --min-dwell it is kept, with the weight of its 15 s.
  DwellExtractionOptions o;
  o.min_dwell_s = 10.0;
  const ImuDwellData k = extract_imu_dwells(log, o);
  ASSERT_EQ(k.size(), 24);
  EXPECT_NEAR(k.dwells[9].dwell_s, 15.0, 1e-9);
  EXPECT_TRUE(k.warnings.empty()) << joined(k.warnings);
}

TEST(ImuDwells, AGapInsideADwellSplitsItIntoTwoUsablePieces) {
  const Experiment& e = Experiment::get();
  const std::size_t mid = e.dwell_mid(4);
  for (bool labels : {true, false}) {
    const ImuDwellData d = extract_imu_dwells(log_without(mid, mid + 20, labels));  // 1 s
    const std::string name = labels ? "P05" : "S05";
    ASSERT_EQ(d.size(), 25) << joined(d.warnings);
    EXPECT_EQ(d.dwells[4].label, name + ".1");
    EXPECT_EQ(d.dwells[5].label, name + ".2");
    EXPECT_GT(d.dwells[4].dwell_s, 30.0);
    EXPECT_GT(d.dwells[5].dwell_s, 30.0);
    EXPECT_TRUE(any_has(d.warnings, {"dwell " + name, "1 gap(s)", "split into"}))
        << joined(d.warnings);
    EXPECT_TRUE(any_has(d.warnings, {"misses 20 row(s) in 1 gap(s)"})) << joined(d.warnings);
    // Every turn kept but the gap between the pieces, which is not reported a second time.
    EXPECT_EQ(d.transitions.size(), 23u);
    EXPECT_TRUE(d.transition_warnings.empty()) << joined(d.transition_warnings);
    EXPECT_NO_THROW(d.check_consistent());
  }
}

TEST(ImuDwells, AShortPieceAfterAGapStillAnchorsTheNextTurn) {
  // 1 s missing 40 s into P05 (70 s): P05.1 holds 40 s, P05.2 29 s and is dropped; the turn to
  // P06 starts in P05.2 (P05's attitude), so the gap stays outside it and the turn is kept.
  const Experiment& e = Experiment::get();
  const std::size_t cut = e.schedule().dwell_start[4] + 40 * 20;
  const ImuDwellData d = extract_imu_dwells(log_without(cut, cut + 20));
  const ImuDwellData ref = extract_imu_dwells(log_without(0, 0));
  ASSERT_EQ(d.size(), 24) << joined(d.warnings);
  EXPECT_EQ(d.dwells[4].label, "P05.1");
  EXPECT_EQ(d.dwells[5].label, "P06");
  EXPECT_TRUE(any_has(d.warnings, {"dwell P05.2", "dropped",
                                   "static start of the turn from "
                                   "dwell P05.1 to dwell P06"}))
      << joined(d.warnings);
  EXPECT_FALSE(any_has(d.warnings, {"joined through it"})) << joined(d.warnings);
  EXPECT_TRUE(d.transition_warnings.empty()) << joined(d.transition_warnings);
  ASSERT_EQ(d.transitions.size(), 23u);
  // The same samples as the gap-free turn P05 -> P06 (the gap removed rows before it).
  EXPECT_EQ(d.transitions[4].from, 4);
  EXPECT_EQ(d.transitions[4].gyro, ref.transitions[4].gyro);
  EXPECT_NO_THROW(d.check_consistent());
}

TEST(ImuDwells, AShortPieceTiltedAfterTheGapDoesNotAnchorTheTurn) {
  // The unit moved during the gap: P05.2's specific force tilted 0.01 rad from P05.1's.
  const Experiment& e = Experiment::get();
  const std::size_t cut = e.schedule().dwell_start[4] + 40 * 20;
  ImuSamples log = log_without(cut, cut + 20);
  const std::size_t end = e.schedule().dwell_start[4] + e.schedule().dwell_samples - 20;
  const Eigen::Vector3d f = log.accel.row(static_cast<Eigen::Index>(cut)).transpose();
  const Eigen::Vector3d axis = f.unitOrthogonal();  // about an axis off the specific force
  const Eigen::Matrix3d tilt = Eigen::AngleAxisd(0.01, axis).toRotationMatrix();
  for (std::size_t i = cut; i < end; ++i) {
    const auto r = static_cast<Eigen::Index>(i);
    log.accel.row(r) = (tilt * log.accel.row(r).transpose()).transpose();
  }
  const ImuDwellData d = extract_imu_dwells(log);
  ASSERT_EQ(d.size(), 24) << joined(d.warnings);
  EXPECT_EQ(d.transitions.size(), 22u);
  EXPECT_TRUE(any_has(d.transition_warnings, {"the turn from dwell P05.1 to dwell P06"}))
      << joined(d.transition_warnings);
  EXPECT_TRUE(any_has(
      d.warnings, {"dwell P05.2", "is dropped for a gap", "tilted 2.06e+03\"", "cannot stand in"}))
      << joined(d.warnings);
}

TEST(ImuDwells, AShortPieceBeforeAGapStillEndsTheTurnBeforeIt) {
  const Experiment& e = Experiment::get();
  const std::size_t cut = e.schedule().dwell_start[4] + 29 * 20;  // P05.1 29 s, P05.2 40 s
  const ImuDwellData d = extract_imu_dwells(log_without(cut, cut + 20));
  const ImuDwellData ref = extract_imu_dwells(log_without(0, 0));
  ASSERT_EQ(d.size(), 24) << joined(d.warnings);
  EXPECT_EQ(d.dwells[4].label, "P05.2");
  EXPECT_TRUE(any_has(d.warnings, {"dwell P05.1", "dropped",
                                   "static end of the turn from "
                                   "dwell P04 to dwell P05.2"}))
      << joined(d.warnings);
  EXPECT_TRUE(d.transition_warnings.empty()) << joined(d.transition_warnings);
  ASSERT_EQ(d.transitions.size(), 23u);
  EXPECT_EQ(d.transitions[3].gyro, ref.transitions[3].gyro);
}

TEST(ImuDwells, AShortLastDwellSaysNoTurnFollowsIt) {
  ImuSamples log = log_without(0, 0);
  const RotationSchedule& s = Experiment::get().schedule();
  const std::size_t last = s.dwell_start[23] + 15 * 20;
  for (std::size_t i = last; i < log.size(); ++i) (*log.labels)[i] = "transition";
  const ImuDwellData d = extract_imu_dwells(log);
  ASSERT_EQ(d.size(), 23);
  EXPECT_TRUE(any_has(d.warnings, {"dwell P24", "dropped (the last dwell: no turn follows it)"}))
      << joined(d.warnings);
  EXPECT_FALSE(any_has(d.warnings, {"joined through it"})) << joined(d.warnings);
  EXPECT_EQ(d.transitions.size(), 22u);
}

TEST(ImuDwells, AFewMissingRowsInADwellAreReportedButSplitOnlyAboveMaxGap) {
  const std::size_t mid = Experiment::get().dwell_mid(7);
  const ImuSamples log = log_without(mid, mid + 3);  // a step of 4 dt = 0.2 s
  const ImuDwellData d = extract_imu_dwells(log);
  EXPECT_EQ(d.size(), 24);
  EXPECT_TRUE(any_has(d.warnings, {"misses 3 row(s)"})) << joined(d.warnings);
  DwellExtractionOptions o;
  o.max_gap_s = 0.1;
  const ImuDwellData s = extract_imu_dwells(log, o);
  EXPECT_EQ(s.size(), 25);
  EXPECT_TRUE(any_has(s.warnings, {"dwell P08", "--max-gap 0.1 s", "0.2 s at t = "}))
      << joined(s.warnings);
}

TEST(ImuDwells, AGapInsideATurnDropsThatTurnOnly) {
  const std::size_t mid = Experiment::get().turn_mid(3);
  const ImuDwellData d = extract_imu_dwells(log_without(mid, mid + 10));
  EXPECT_EQ(d.size(), 24);
  ASSERT_EQ(d.transitions.size(), 22u);
  for (const ImuTransition& t : d.transitions) EXPECT_NE(t.from, 3);
  // Only the rotation source cares: the turn and the missing rows are its warnings.
  EXPECT_TRUE(d.warnings.empty()) << joined(d.warnings);
  EXPECT_TRUE(any_has(d.transition_warnings, {"the turn from dwell P04 to dwell P05", "0.55 s"}))
      << joined(d.transition_warnings);
  EXPECT_TRUE(any_has(d.transition_warnings, {"misses 10 row(s)"}))
      << joined(d.transition_warnings);
  EXPECT_NO_THROW(d.check_consistent());
}

TEST(ImuDwells, FewerUsableDwellsThanTheFloorAreRefused) {
  ImuSamples log = log_without(0, 0);
  const std::size_t end = Experiment::get().schedule().dwell_start[2] - 5;
  log.t_s.resize(end);
  log.gyro.conservativeResize(static_cast<Eigen::Index>(end), 3);
  log.accel.conservativeResize(static_cast<Eigen::Index>(end), 3);
  log.labels->resize(end);
  try {
    extract_imu_dwells(log);
    FAIL() << "two dwells accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("2 usable static dwell(s) found; at least 3"), std::string::npos) << m;
    EXPECT_NE(m.find("sim.csv"), std::string::npos) << m;
  }
}

TEST(ImuDwells, ConsistencyAllowsMissingTurnsButNotDisorder) {
  ImuDwellData d = extract_imu_dwells(log_without(0, 0));
  d.transitions.erase(d.transitions.begin() + 4);
  EXPECT_NO_THROW(d.check_consistent());
  std::swap(d.transitions[0], d.transitions[1]);
  EXPECT_THROW(d.check_consistent(), InputError);
  std::swap(d.transitions[0], d.transitions[1]);
  d.transitions.back().from = d.size() - 1;  // no dwell after it
  EXPECT_THROW(d.check_consistent(), InputError);
}

TEST(ImuDwells, TimeGapsCountTheMissingRows) {
  const std::vector<TimeGap> g = find_time_gaps({10.0, 11.0, 12.0, 15.0, 16.0, 17.6}, 1.0);
  ASSERT_EQ(g.size(), 2u);
  EXPECT_EQ(g[0].index, 3u);
  EXPECT_DOUBLE_EQ(g[0].t_s, 2.0);
  EXPECT_DOUBLE_EQ(g[0].step_s, 3.0);
  EXPECT_EQ(g[0].missing, 2u);
  EXPECT_EQ(g[1].missing, 1u);  // 1.6 dt: one row late or missing
  const std::string s = describe_time_gaps(g);
  EXPECT_NE(s.find("misses 3 row(s) in 2 gap(s)"), std::string::npos) << s;
  EXPECT_NE(s.find("after t = 2 s (sample 4)"), std::string::npos) << s;
  EXPECT_TRUE(describe_time_gaps({}).empty());
  EXPECT_TRUE(find_time_gaps({0.0, 1.0, 2.4, 3.0}, 1.0).empty());
}

}  // namespace
}  // namespace fogcal::testing
