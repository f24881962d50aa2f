// fogcal calibrate end to end: the samples CSV, the PSINS text and binary logs of one simulated
// hand-rotated experiment give the same calibration; the bad inputs of issue 10 are refused
// with one error naming the file, and nothing is written.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../test_env.hpp"
#include "cli_test_util.hpp"
#include "fogcal/io/psins_imu.hpp"
#include "fogcal/io/samples_csv.hpp"
#include "fogcal/sim/rotation_simulator.hpp"

namespace fogcal::testing {
namespace {

namespace fs = std::filesystem;

// One short experiment (24 dwells of 40 s at 50 Hz) in every input format, written once.
struct Logs {
  fs::path dir = cli_scratch("calibrate");
  RotationSimOptions o;
  RotationSimResult sim;
  fs::path csv, bin32, bin64, imu;
  ImuLog si;  ///< what the PSINS logs hold

  Logs() {
    o.schedule.dwell_s = 40.0;
    o.schedule.rate_hz = 50.0;
    o.seed = o.schedule.seed = 11;
    sim = simulate_rotation_schedule(o);
    csv = dir / "rot.csv";
    write_samples_csv(csv, sim.samples, false);
    // PSINS logs hold physical increments: the gyro outputs divided by the true scale factors
    // (so the calibrated Kg is 1 per deg/h up to the noise), the accelerometers as they are.
    RawImuLog raw = raw_imu_log(sim);
    for (int i = 0; i < 3; ++i) raw.gyro.row(i) /= o.gyro_truth[Kgx + i];
    raw.gyro_unit = GyroUnit::dph;
    si = si_increments(raw);
    bin32 = dir / "rot32.dat";
    bin64 = dir / "rot64.dat";
    imu = dir / "rot.imu";
    write_psins_binary(bin32, si, 4, false);
    write_psins_binary(bin64, si, 8, false);
    write_psins_imu(imu, si, false);
  }
  static Logs& get() {
    static Logs logs;
    return logs;
  }
  std::vector<std::string> csv_lines() const {
    std::ifstream in(csv);
    std::vector<std::string> lines;
    for (std::string l; std::getline(in, l);) lines.push_back(l);
    return lines;
  }
  fs::path write_lines(const std::string& name, const std::vector<std::string>& lines) const {
    const fs::path p = dir / name;
    std::ofstream out(p);
    for (const auto& l : lines) out << l << '\n';
    return p;
  }
  // Sample index of the middle of transition k.
  std::size_t mid_turn(std::size_t k) const {
    const RotationSchedule& s = sim.schedule;
    return (s.dwell_start[k] + s.dwell_samples + s.dwell_start[k + 1]) / 2;
  }
};

nlohmann::json calibrate_json(const fs::path& log, const std::string& extra,
                              CliRun* run = nullptr) {
  const fs::path json = log.string() + ".json";
  fs::remove(json);
  const CliRun r =
      run_cli("calibrate " + log.string() + " --lat 45.7 --json " + json.string() + " " + extra);
  if (run != nullptr) *run = r;
  EXPECT_EQ(r.exit_code, 0) << r.output;
  if (r.exit_code != 0) return {};
  return nlohmann::json::parse(slurp(json));
}

// A bad input: exit code 1, the file named, the expected words, no output written.
void expect_refused(const fs::path& log, const std::string& extra,
                    const std::vector<std::string>& words) {
  const fs::path json = log.string() + ".json", out = log.string() + ".coef.json";
  fs::remove(json);
  fs::remove(out);
  const CliRun r = run_cli("calibrate " + log.string() + " --lat 45.7 --json " + json.string() +
                           " --out " + out.string() + " " + extra);
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find(log.filename().string()), std::string::npos) << r.output;
  for (const auto& w : words)
    EXPECT_NE(r.output.find(w), std::string::npos) << w << "\n" << r.output;
  EXPECT_FALSE(fs::exists(json));
  EXPECT_FALSE(fs::exists(out));
}

TEST(CalibrateCli, SamplesCsvRecoversBothTriadsWithinTheirStd) {
  const Logs& L = Logs::get();
  CliRun run;
  const nlohmann::json j = calibrate_json(L.csv, "--out " + (L.dir / "coef.json").string(), &run);
  ASSERT_FALSE(j.empty());
  for (const char* key : {"gyro", "accel", "std", "observable", "sources", "crlb", "dwells",
                          "transitions", "wall_s"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["dwells"].size(), 24u);
  EXPECT_EQ(j["transitions"].size(), 23u);
  for (std::size_t i = 0; i < kNumCoefficients; ++i) {
    const std::string k(kCoefficientNames[i]);
    const double e = j["gyro"][k], s = j["std"]["gyro"][k];
    EXPECT_LT(std::abs(e - L.o.gyro_truth[static_cast<int>(i)]), 5.0 * s) << k;
  }
  for (std::size_t i = 0; i < kNumAccelCoefficients; ++i) {
    const std::string k(kAccelCoefficientNames[i]);
    const double e = j["accel"][k], s = j["std"]["accel"][k];
    EXPECT_LT(std::abs(e - L.o.accel_truth[static_cast<int>(i)]), 5.0 * s) << k;
  }
  // The ladder: one parameter set for every rung, and its footnote.
  EXPECT_EQ(j["crlb"]["parameters"].size(), 24u);
  EXPECT_NE(run.output.find("Every rung estimates the same 24 parameters"), std::string::npos)
      << run.output;
  EXPECT_TRUE(fs::exists(L.dir / "coef.json"));
}

TEST(CalibrateCli, PsinsTextAndBinaryLogsGiveTheSameCalibration) {
  FOGCAL_RELEASE_ONLY(
      "four formats of one 2-h log calibrated; the readers are fuzzed under the sanitizers");
  const Logs& L = Logs::get();
  const nlohmann::json b64 = calibrate_json(L.bin64, "--format psins-bin64");
  const nlohmann::json b32 = calibrate_json(L.bin32, "--format psins-bin32");
  const nlohmann::json txt = calibrate_json(L.imu, "--format psins");
  ASSERT_FALSE(b64.empty() || b32.empty() || txt.empty());
  EXPECT_EQ(b64["format"], "psins-bin64");
  EXPECT_EQ(b32["format"], "psins-bin32");
  for (std::size_t i = 0; i < kNumCoefficients; ++i) {
    const std::string k(kCoefficientNames[i]);
    const double s = b64["std"]["gyro"][k];
    // Physical units: Kg = 1 per deg/h up to the noise.
    if (i <= Kgz) {
      EXPECT_NEAR(static_cast<double>(b64["gyro"][k]), 1.0, 5.0 * s) << k;
    }
    // float32 stamps and values, 0.1 arcsec / 125 ug s counts: well inside the std.
    EXPECT_NEAR(static_cast<double>(b32["gyro"][k]), static_cast<double>(b64["gyro"][k]), 0.3 * s)
        << k;
    EXPECT_NEAR(static_cast<double>(txt["gyro"][k]), static_cast<double>(b64["gyro"][k]), 0.5 * s)
        << k;
  }
  for (std::size_t i = 0; i < kNumAccelCoefficients; ++i) {
    const std::string k(kAccelCoefficientNames[i]);
    const double s = b64["std"]["accel"][k], truth = L.o.accel_truth[static_cast<int>(i)];
    EXPECT_LT(std::abs(static_cast<double>(b64["accel"][k]) - truth), 5.0 * s) << k;
    EXPECT_NEAR(static_cast<double>(b32["accel"][k]), static_cast<double>(b64["accel"][k]), 0.3 * s)
        << k;
    EXPECT_NEAR(static_cast<double>(txt["accel"][k]), static_cast<double>(b64["accel"][k]), 0.5 * s)
        << k;
  }
}

TEST(CalibrateCli, MissingRowsInPsinsLogsWithATimeColumnAreReported) {
  const Logs& L = Logs::get();
  // 500 records (10 s) taken out of the middle of dwell P10: its time column shows the gap.
  const RotationSchedule& s = L.sim.schedule;
  const auto a = static_cast<Eigen::Index>(s.dwell_start[9] + s.dwell_samples / 2 - 250);
  ImuLog gap = L.si;
  const Eigen::Index n = gap.dtheta_rad.cols(), tail = n - a - 500;
  gap.dtheta_rad.middleCols(a, tail) = L.si.dtheta_rad.rightCols(tail);
  gap.dv_mps.middleCols(a, tail) = L.si.dv_mps.rightCols(tail);
  gap.dtheta_rad.conservativeResize(3, n - 500);
  gap.dv_mps.conservativeResize(3, n - 500);
  gap.t_s.erase(gap.t_s.begin() + a, gap.t_s.begin() + a + 500);
  const fs::path log = L.dir / "gap64.dat";
  write_psins_binary(log, gap, 8, true);
  const std::string flags = "--format psins-bin64 --min-dwell 10";
  const nlohmann::json base = calibrate_json(L.bin64, flags);
  const nlohmann::json j = calibrate_json(log, flags);
  ASSERT_FALSE(base.empty() || j.empty());
  const std::string w = j["warnings"].dump();
  EXPECT_NE(w.find("misses 500 row(s) in 1 gap(s)"), std::string::npos) << w;
  EXPECT_NE(w.find("dwell S10 ("), std::string::npos) << w;  // split, both pieces 15 s
  EXPECT_EQ(j["dwells"].size(), 25u);
  double worst = 0.0;
  for (const char* triad : {"gyro", "accel"}) {
    for (const auto& [k, sd] : base["std"][triad].items()) {
      if (!sd.is_number()) continue;
      const double d = std::abs(j[triad][k].get<double>() - base[triad][k].get<double>());
      worst = std::max(worst, d / sd.get<double>());
    }
  }
  std::printf("PSINS binary, 500 records missing: %.3f std from the gap-free result\n", worst);
  EXPECT_LT(worst, 1.5);

  // The PSINS text log with its optional time column, the same 500 rows taken out.
  std::ifstream in(L.imu);
  std::vector<std::string> timed;
  std::size_t rows = 0, header = 0;
  for (std::string l; std::getline(in, l);) {
    if (l.empty() || l[0] == '%') {
      timed.push_back(l);
    } else if (header < 3) {
      timed.push_back(l);
      ++header;
    } else {
      const std::size_t k = rows++;
      const auto i = static_cast<Eigen::Index>(k);
      if (i < a || i >= a + 500) timed.push_back(fmt::format("{} {:.10g}", l, L.si.t_s[k]));
    }
  }
  const fs::path text = L.write_lines("gap.imu", timed);
  const nlohmann::json t = calibrate_json(text, "--format psins --min-dwell 10");
  ASSERT_FALSE(t.empty());
  EXPECT_NE(t["warnings"].dump().find("misses 500 row(s) in 1 gap(s)"), std::string::npos)
      << t["warnings"].dump();
  EXPECT_EQ(t["dwells"].size(), 25u);
}

TEST(CalibrateCli, NoAccelerometerColumnsMeansTheNormOnly) {
  const Logs& L = Logs::get();
  std::vector<std::string> lines = L.csv_lines();
  for (auto& l : lines) {  // t,Ngx,Ngy,Ngz,ax,ay,az,position -> t,Ngx,Ngy,Ngz,position
    std::vector<std::string> f;
    std::stringstream ss(l);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    ASSERT_EQ(f.size(), 8u);
    l = f[0] + "," + f[1] + "," + f[2] + "," + f[3] + "," + f[7];
  }
  const fs::path gyro_only = L.write_lines("gyro_only.csv", lines);
  expect_refused(gyro_only, "", {"no accelerometer data", "--sources norm"});
  const nlohmann::json j = calibrate_json(gyro_only, "--sources norm");
  ASSERT_FALSE(j.empty());
  EXPECT_EQ(j["sources"], nlohmann::json::array({"norm"}));
  EXPECT_TRUE(j["accel"].is_null());
}

TEST(CalibrateCli, AnyDwellCountTheRankDetermines) {
  const Logs& L = Logs::get();
  std::vector<std::string> lines = L.csv_lines();
  // 8 dwells (and a turn's start): no fixed count refuses them; the rank says what is held.
  lines.resize(1 + L.sim.schedule.dwell_start[8] - 5);
  const nlohmann::json j = calibrate_json(L.write_lines("eight.csv", lines), "");
  ASSERT_FALSE(j.empty());
  EXPECT_EQ(j["dwells"].size(), 8u);
  EXPECT_EQ(j["transitions"].size(), 7u);
  EXPECT_GT(j["observable"]["rank"].get<int>(), 12);
  // Two dwells are below the floor of the maths.
  lines.resize(1 + L.sim.schedule.dwell_start[2] - 5);
  expect_refused(L.write_lines("two.csv", lines), "",
                 {"2 usable static dwell(s) found", "at least 3"});
}

TEST(CalibrateCli, GapOrRateChangeInATransitionDropsThatTurnOnly) {
  const Logs& L = Logs::get();
  std::vector<std::string> lines = L.csv_lines();
  const std::size_t mid = 1 + L.mid_turn(3);
  std::vector<std::string> gap = lines;
  gap.erase(gap.begin() + static_cast<long>(mid), gap.begin() + static_cast<long>(mid + 5));
  CliRun r;
  nlohmann::json j = calibrate_json(L.write_lines("gap.csv", gap), "", &r);
  ASSERT_FALSE(j.empty());
  EXPECT_EQ(j["transitions"].size(), 22u);
  const std::string w = j["warnings"].dump();
  EXPECT_NE(w.find("the turn from dwell P04 to dwell P05"), std::string::npos) << w;
  EXPECT_NE(w.find("a gap or a sample-rate change"), std::string::npos) << w;
  EXPECT_NE(w.find("misses 5 row(s)"), std::string::npos) << w;
  EXPECT_NE(r.output.find("warning: the turn from dwell P04"), std::string::npos) << r.output;
  // The norm and the vertical need no turns: the gap is no concern of theirs.
  for (const char* sources : {"norm", "norm,vertical"}) {
    j = calibrate_json(L.write_lines("gap.csv", gap), std::string("--sources ") + sources, &r);
    ASSERT_FALSE(j.empty());
    EXPECT_TRUE(j["warnings"].empty()) << sources << ": " << j["warnings"].dump();
    EXPECT_EQ(r.output.find("warning:"), std::string::npos) << r.output;
  }
  // Every other sample dropped through transition 5: 25 Hz where the log is at 50 Hz.
  std::vector<std::string> slow;
  const std::size_t a = 1 + L.mid_turn(5) - 20, b = a + 40;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (i < a || i >= b || (i - a) % 2 == 0) slow.push_back(lines[i]);
  }
  j = calibrate_json(L.write_lines("rate.csv", slow), "");
  ASSERT_FALSE(j.empty());
  EXPECT_EQ(j["transitions"].size(), 22u);
  EXPECT_NE(j["warnings"].dump().find("P06 to dwell P07 has a time step of 0.04 s"),
            std::string::npos)
      << j["warnings"].dump();
}

TEST(CalibrateCli, DwellsTooShortToAverage) {
  const fs::path dir = cli_scratch("calibrate_short");
  const fs::path log = dir / "short.csv";
  const CliRun sim =
      run_cli("simulate static --samples --rotations --dwell 12 --rate 20 --out " + log.string());
  ASSERT_EQ(sim.exit_code, 0) << sim.output;
  expect_refused(log, "", {"0 usable static dwell(s)", "--min-dwell"});
}

TEST(CalibrateCli, UnknownFormat) {
  const Logs& L = Logs::get();
  const fs::path junk = L.write_lines("junk.txt", {"this is not an IMU log", "1 2 three"});
  const fs::path json = junk.string() + ".json";
  const CliRun r = run_cli("calibrate " + junk.string() + " --lat 45 --json " + json.string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("junk.txt"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(json));
  const CliRun f = run_cli("calibrate " + L.csv.string() + " --lat 45 --format psins-bin16");
  EXPECT_NE(f.exit_code, 0);
  EXPECT_NE(f.output.find("psins-bin32"), std::string::npos) << f.output;  // the choices
}

}  // namespace
}  // namespace fogcal::testing
