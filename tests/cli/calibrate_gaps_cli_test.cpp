// fogcal calibrate on imperfect logs (issue 20, items 3 and 4): a short last dwell, a gap in a
// dwell, a gap in a turn, 500 missing rows — each calibrates with the default flags, says what it
// dropped, and lands within 1.5 std of the gap-free result; a 6-position schedule calibrates
// what it determines, and `plan` gives the same bound.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_test_util.hpp"

namespace fogcal::testing {
namespace {

namespace fs = std::filesystem;

// The gap-free log (24 dwells of 80 s at 50 Hz), its lines and its calibration.
struct Experiment {
  fs::path dir = cli_scratch("calibrate_gaps");
  fs::path csv = dir / "base.csv";
  std::vector<std::string> lines;
  nlohmann::json base;

  Experiment() {
    const CliRun s = run_cli(
        "simulate static --samples --rotations --dwell 80 --rate 50 --seed 7 "
        "--force --out " +
        csv.string());
    EXPECT_EQ(s.exit_code, 0) << s.output;
    std::ifstream in(csv);
    for (std::string l; std::getline(in, l);) lines.push_back(l);
    base = calibrate(csv);
  }
  static const Experiment& get() {
    static const Experiment e;
    return e;
  }
  static nlohmann::json calibrate(const fs::path& log, std::string* output = nullptr) {
    const fs::path json = log.string() + ".json";
    const CliRun r =
        run_cli("calibrate " + log.string() + " --lat 45.7 --force --json " + json.string());
    EXPECT_EQ(r.exit_code, 0) << r.output;
    if (output != nullptr) *output = r.output;
    return r.exit_code == 0 ? read_json(json) : nlohmann::json();
  }
  // The row range [first, end) of the n-th (0-based) run of `label` (line numbers, header 0).
  std::pair<std::size_t, std::size_t> run_of(const std::string& label, int n = 0) const {
    auto label_at = [&](std::size_t i) { return lines[i].substr(lines[i].rfind(',') + 1); };
    for (std::size_t i = 1; i < lines.size();) {
      std::size_t j = i;
      while (j < lines.size() && label_at(j) == label_at(i)) ++j;
      if (label_at(i) == label && n-- == 0) return {i, j};
      i = j;
    }
    ADD_FAILURE() << "no run " << n << " of " << label;
    return {1, 1};
  }
  fs::path without(const std::string& name, std::size_t first, std::size_t end) const {
    const fs::path p = dir / name;
    std::ofstream out(p);
    for (std::size_t i = 0; i < lines.size(); ++i) {
      if (i < first || i >= end) out << lines[i] << '\n';
    }
    return p;
  }
};

// The largest |estimate - gap-free estimate| / gap-free std over the determined coefficients.
double worst_std_units(const nlohmann::json& j, const nlohmann::json& base, std::string& which) {
  double worst = 0.0;
  for (const char* triad : {"gyro", "accel"}) {
    for (const auto& [name, sd] : base["std"][triad].items()) {
      if (!sd.is_number()) continue;  // held
      const double d = std::abs(j[triad][name].get<double>() - base[triad][name].get<double>()) /
                       sd.get<double>();
      if (d > worst) {
        worst = d;
        which = std::string(triad) + "." + name;
      }
    }
  }
  return worst;
}

void expect_close_to_gap_free(const std::string& what, const nlohmann::json& j) {
  ASSERT_FALSE(j.empty());
  std::string which;
  const double d = worst_std_units(j, Experiment::get().base, which);
  std::printf("%s: largest difference from the gap-free result %.3f std (%s)\n", what.c_str(), d,
              which.c_str());
  EXPECT_LT(d, 1.5) << what << ": " << which;
}

bool warned(const nlohmann::json& j, const std::vector<std::string>& words) {
  for (const auto& w : j["warnings"]) {
    bool all = true;
    for (const auto& word : words)
      all = all && w.get<std::string>().find(word) != std::string::npos;
    if (all) return true;
  }
  return false;
}

TEST(CalibrateGaps, TheGapFreeLogHasNoWarning) {
  const nlohmann::json& b = Experiment::get().base;
  ASSERT_FALSE(b.empty());
  EXPECT_TRUE(b["warnings"].empty()) << b["warnings"].dump(1);
  EXPECT_EQ(b["dwells"].size(), 24u);
  EXPECT_EQ(b["transitions"].size(), 23u);
}

TEST(CalibrateGaps, AShortLastDwellIsDroppedWithAWarning) {
  const Experiment& e = Experiment::get();
  const auto [first, end] = e.run_of("P24");
  const fs::path log = e.without("short_last.csv", first + 15 * 50, end);  // 15 s left
  std::string out;
  const nlohmann::json j = Experiment::calibrate(log, &out);
  ASSERT_FALSE(j.empty());
  EXPECT_EQ(j["dwells"].size(), 23u);
  EXPECT_EQ(j["transitions"].size(), 22u);
  EXPECT_TRUE(warned(j, {"dwell P24", "holds 15 s", "dropped"})) << j["warnings"].dump(1);
  EXPECT_NE(out.find("warning: dwell P24"), std::string::npos) << out;
  expect_close_to_gap_free("last dwell 15 s", j);
  // A lower --min-dwell keeps it, weighted by its 15 s.
  const fs::path json = log.string() + ".low.json";
  const CliRun r = run_cli("calibrate " + log.string() +
                           " --lat 45.7 --min-dwell 10 --force --json " + json.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json k = read_json(json);
  ASSERT_EQ(k["dwells"].size(), 24u);
  EXPECT_NEAR(k["dwells"][23]["dwell_s"].get<double>(), 15.0, 1e-6);
  expect_close_to_gap_free("last dwell 15 s, --min-dwell 10", k);
}

TEST(CalibrateGaps, AOneSecondGapInsideADwellSplitsIt) {
  const Experiment& e = Experiment::get();
  const auto [first, end] = e.run_of("P10");
  const std::size_t mid = (first + end) / 2;
  const nlohmann::json j = Experiment::calibrate(e.without("gap_dwell.csv", mid, mid + 50));
  ASSERT_FALSE(j.empty());
  EXPECT_EQ(j["dwells"].size(), 25u);
  EXPECT_EQ(j["dwells"][9]["label"], "P10.1");
  EXPECT_EQ(j["dwells"][10]["label"], "P10.2");
  EXPECT_TRUE(warned(j, {"dwell P10", "split into P10.1 .. P10.2"})) << j["warnings"].dump(1);
  EXPECT_TRUE(warned(j, {"misses 50 row(s) in 1 gap(s)"})) << j["warnings"].dump(1);
  expect_close_to_gap_free("1 s gap inside dwell P10", j);
}

TEST(CalibrateGaps, AGapInsideATurnDropsThatTurn) {
  const Experiment& e = Experiment::get();
  const auto [first, end] = e.run_of("transition", 5);  // P06 -> P07
  const std::size_t mid = (first + end) / 2;
  const fs::path log = e.without("gap_turn.csv", mid, mid + 25);  // 0.5 s
  const nlohmann::json j = Experiment::calibrate(log);
  ASSERT_FALSE(j.empty());
  EXPECT_EQ(j["dwells"].size(), 24u);
  EXPECT_EQ(j["transitions"].size(), 22u);
  EXPECT_TRUE(warned(j, {"the turn from dwell P06 to dwell P07", "goes without this turn"}))
      << j["warnings"].dump(1);
  expect_close_to_gap_free("0.5 s gap inside the turn P06 -> P07", j);
  // The norm needs no turns: not a word about it.
  const fs::path json = log.string() + ".norm.json";
  const CliRun r = run_cli("calibrate " + log.string() + " --lat 45.7 --sources norm --force " +
                           "--strict --json " + json.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(read_json(json)["warnings"].empty()) << r.output;
}

TEST(CalibrateGaps, FiveHundredMissingRowsAreReported) {
  const Experiment& e = Experiment::get();
  const auto [first, end] = e.run_of("P15");
  const std::size_t mid = (first + end) / 2;
  const nlohmann::json j =
      Experiment::calibrate(e.without("rows500.csv", mid - 250, mid + 250));  // 10 s
  ASSERT_FALSE(j.empty());
  EXPECT_TRUE(warned(j, {"misses 500 row(s) in 1 gap(s)", "10.02 s long"}))
      << j["warnings"].dump(1);
  EXPECT_TRUE(warned(j, {"dwell P15", "split"})) << j["warnings"].dump(1);
  EXPECT_EQ(j["dwells"].size(), 25u);
  expect_close_to_gap_free("500 rows missing in dwell P15", j);
}

TEST(CalibrateGaps, SixPositionsCalibrateWhatTheyDetermineAndPlanAgrees) {
  const fs::path dir = cli_scratch("calibrate_six");
  const fs::path six = dir / "six.csv", log = dir / "six_log.csv", json = dir / "six.json";
  const fs::path plan = dir / "plan.json";
  spit(six, "roll_deg,pitch_deg,yaw_deg\n0,0,0\n90,0,0\n180,0,0\n-90,0,0\n0,90,0\n0,-90,0\n");
  CliRun r = run_cli(
      "simulate static --samples --rotations --dwell 200 --rate 50 --force "
      "--positions " +
      six.string() + " --out " + log.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run_cli("calibrate " + log.string() + " --lat 45.7 --force --json " + json.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json c = read_json(json);
  const nlohmann::json& obs = c["observable"];
  // The accelerometer's scale factors, biases and misalignments all estimated (only quadratic
  // terms may be held: +-g along each axis), the gyro to its rank — stated in the report.
  for (const auto& h : obs["held"]) EXPECT_EQ(h.get<std::string>().rfind("K2a", 0), 0u) << h;
  EXPECT_GE(obs["accel_rank"].get<int>(), 9);
  const std::string stated = "rank " + std::to_string(obs["rank"].get<int>()) + " of 24 (gyro " +
                             std::to_string(obs["gyro_rank"].get<int>()) +
                             " of 12, accelerometer " +
                             std::to_string(obs["accel_rank"].get<int>()) + " of 12)";
  EXPECT_NE(r.output.find(stated), std::string::npos) << stated << "\n" << r.output;
  std::printf("6 positions: %s; held %s\n", stated.c_str(), obs["held"].dump().c_str());
  // plan --positions six.csv: the same bound, coefficient by coefficient.
  r = run_cli("plan --positions " + six.string() +
              " --sources norm,vertical,rotation --dwell 200 --force --json " + plan.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json p = read_json(plan);
  const nlohmann::json& planned = p["sets"][0]["points"][0]["std"];
  const nlohmann::json& bound = c["crlb"]["norm+vertical+rotation"]["gyro"];
  ASSERT_FALSE(planned.empty());
  for (const auto& [name, v] : planned.items()) {
    ASSERT_TRUE(bound[name].is_number()) << name;
    const double rel = bound[name].get<double>() / v.get<double>() - 1.0;
    std::printf("  %s: calibrate bound %.6g, plan %.6g (%+.2g)\n", name.c_str(),
                bound[name].get<double>(), v.get<double>(), rel);
    EXPECT_LT(std::abs(rel), 0.02) << name;
  }
}

}  // namespace
}  // namespace fogcal::testing
