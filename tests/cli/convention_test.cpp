// The CLI convention over every command (README "CLI overview", issue 21): results on stdout,
// progress and warnings on stderr; every error is one `error:` line naming the flag as typed or
// the file; a missing input file exits 4, an option out of range 5, an unknown flag 2; a
// refused run writes nothing. Also the verdicts of `calibrate` on logs that are no calibration
// experiment (refused, or with --partial only what they determine).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "cli_test_util.hpp"

namespace fogcal {
namespace {
namespace convention {  // unity builds: names apart from the other CLI tests'

namespace fs = std::filesystem;
using testing::cli_scratch;
using testing::read_json;
using testing::run_cli;
using testing::run_cli_streams;
using testing::spit;

constexpr int kUsage = 2, kWarning = 3, kInput = 4, kOption = 5;

std::vector<std::string> lines_of(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

class CliConvention : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = cli_scratch("convention");
    spit(dir_ / "ideal.json",
         R"({"Kgx":1,"Kgy":1,"Kgz":1,"Egxy":0,"Egxz":0,"Egyx":0,"Egyz":0,"Egzx":0,"Egzy":0,)"
         R"("wxo":0,"wyo":0,"wzo":0})");
    spit(dir_ / "seg.json",
         R"({"rate_hz": 20, "segments": [{"type": "static", "duration_s": 400}]})");
    // 24 dwells, two attitudes 0.2 deg apart about the vertical: no calibration experiment.
    std::string same = "position,roll_deg,pitch_deg,yaw_deg\n";
    for (int i = 0; i < 12; ++i) same += fmt::format("A{0},1,2,3\nB{0},1,2,3.2\n", i);
    spit(dir_ / "same.csv", same);
    setup_ =
        run_cli("simulate static --out " + p("pos.csv")).output +
        run_cli("simulate static --no-noise --out " + p("pos_clean.csv")).output +
        run_cli("simulate static --samples --rotations --dwell 60 --rate 20 --out " + p("rot.csv"))
            .output +
        run_cli("simulate static --samples --rotations --positions " + p("same.csv") +
                " --dwell 60 --rate 20 --out " + p("same_rot.csv"))
            .output +
        run_cli("simulate trajectory --segments " + p("seg.json") + " --coefficients " +
                p("ideal.json") + " --out " + p("imu.csv") + " --truth " + p("truth.csv"))
            .output;
  }
  void SetUp() override {
    for (const char* f : {"pos.csv", "pos_clean.csv", "rot.csv", "same_rot.csv", "imu.csv"}) {
      ASSERT_TRUE(fs::exists(dir_ / f)) << f << "\n" << setup_;
    }
  }
  static std::string p(const std::string& name) { return (dir_ / name).string(); }

  /// A refused run: exit `code`, nothing on stdout, one `error:` line on stderr (the last:
  /// progress may come before it) naming `names`, and no file `out` written.
  static void expect_refused(const std::string& args, int code, const std::string& names,
                             const fs::path& out = {}) {
    if (!out.empty()) fs::remove(out);
    const testing::CliStreams r = run_cli_streams(args);
    EXPECT_EQ(r.exit_code, code) << args << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << args << "\nstdout: " << r.out;
    // Progress lines may come first; the error is one line, the last.
    const std::vector<std::string> err = lines_of(r.err);
    ASSERT_FALSE(err.empty()) << args;
    EXPECT_EQ(
        std::count_if(err.begin(), err.end(),
                      [](const std::string& l) { return l.find("error") != std::string::npos; }),
        1)
        << args << "\nstderr: " << r.err;
    EXPECT_EQ(err.back().rfind("error: ", 0), 0u) << args << "\n" << r.err;
    EXPECT_NE(err.back().find(names), std::string::npos) << args << "\n" << err.back();
    if (!out.empty()) {
      EXPECT_FALSE(fs::exists(out)) << out << " after " << args;
    }
  }

  static fs::path dir_;
  static std::string setup_;
};
fs::path CliConvention::dir_;
std::string CliConvention::setup_;

TEST_F(CliConvention, EveryCommandNamesTheBadFlagAsTyped) {
  const fs::path o = dir_ / "bad_option_out";
  const std::string out = " --json " + o.string();
  expect_refused("simulate static --dwell -1 --out " + o.string(), kOption, "'--dwell'", o);
  expect_refused("simulate trajectory --preset static24h --duration-h -2 --coefficients " +
                     p("ideal.json") + " --out " + o.string() + " --truth " + p("t2.csv"),
                 kOption, "--duration-h", o);
  expect_refused("inspect " + p("pos.csv") + " --frobnicate", kUsage, "--frobnicate");
  expect_refused("optimise --function sphere --dim 0 --methods pso" + out, kOption, "'--dim'", o);
  expect_refused("recalibrate " + p("pos.csv") + " --runs 0" + out, kOption, "--runs", o);
  expect_refused("calibrate " + p("rot.csv") + " --lat 100" + out, kOption, "'--lat'", o);
  expect_refused("calibrate " + p("rot.csv") + " --lat 45 --gravity 12" + out, kOption,
                 "'--gravity'", o);
  expect_refused("calibrate " + p("rot.csv") + " --lat 45 --min-dwell -3" + out, kOption,
                 "'--min-dwell'", o);
  expect_refused("mcs --runs 0" + out, kOption, "'--runs'", o);
  expect_refused(
      "navigate " + p("imu.csv") + " --coefficients " + p("ideal.json") + " --align-s -1" + out,
      kOption, "'--align-s'", o);
  expect_refused("navigate " + p("imu.csv") + " --coefficients " + p("ideal.json") +
                     " --position 95,114.3,40" + out,
                 kOption, "'--position'", o);
  expect_refused(
      "judge --truth " + p("ideal.json") + " --coefficients " + p("ideal.json") + " --runs 0" + out,
      kOption, "--runs", o);
  expect_refused("reproduce --runs 0 --out " + o.string(), kOption, "--runs", o);
  expect_refused("allan " + p("imu.csv") + " --per-decade 0" + out, kOption, "'--per-decade'", o);
  expect_refused("plan --dwell -5" + out, kOption, "'--dwell'", o);
  expect_refused("frobnicate", kUsage, "'frobnicate'");
}

TEST_F(CliConvention, AMissingInputFileExits4NamingIt) {
  const fs::path o = dir_ / "missing_out";
  const std::string out = " --json " + o.string();
  const std::string none = p("no_such_file.csv");
  expect_refused("simulate static --truth " + none + " --out " + o.string(), kInput, none, o);
  expect_refused("inspect " + none, kInput, none);
  expect_refused("recalibrate " + none + out, kInput, none, o);
  expect_refused("calibrate " + none + " --lat 45" + out, kInput, none, o);
  expect_refused("mcs --scenario " + none + out, kInput, none, o);
  expect_refused("navigate " + none + " --coefficients " + p("ideal.json") + out, kInput, none, o);
  expect_refused("judge --truth " + none + " --coefficients " + p("ideal.json") + out, kInput, none,
                 o);
  expect_refused("allan " + none + out, kInput, none, o);
  expect_refused("plan --noise " + none + out, kInput, none, o);
}

TEST_F(CliConvention, WarningsGoToStderrNotIntoTheResult) {
  // Noise-free data: the reduced chi2 is ~0, advice on stderr that does not fail --strict.
  const fs::path table = dir_ / "clean_table.md", json = dir_ / "clean.json";
  const testing::CliStreams r =
      run_cli_streams("recalibrate " + p("pos_clean.csv") + " --strict --table " + table.string() +
                      " --json " + json.string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.find("warning"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("warning (advice): reduced chi2"), std::string::npos) << r.err;
  EXPECT_EQ(testing::slurp(table).find("warning"), std::string::npos);
  EXPECT_EQ(read_json(json)["advisories"].size(), 1u);
  EXPECT_TRUE(read_json(json)["warnings"].empty());
  // The swarm held by its box: a warning (stderr, JSON, exit 3 under --strict), not in the table.
  const fs::path sj = dir_ / "swarm.json";
  const testing::CliStreams s = run_cli_streams("recalibrate " + p("pos.csv") +
                                                " --method safsa --strict --json " + sj.string());
  const nlohmann::json j = read_json(sj);
  EXPECT_EQ(s.exit_code, j["warnings"].empty() ? 0 : kWarning) << s.err;
  EXPECT_EQ(s.out.find("warning"), std::string::npos) << s.out;
  for (const auto& w : j["warnings"]) {
    EXPECT_NE(s.err.find("warning: " + w.get<std::string>()), std::string::npos) << s.err;
  }
}

TEST_F(CliConvention, CalibrateRefusesALogThatIsNoCalibrationExperiment) {
  const fs::path out = dir_ / "same_c.json", json = dir_ / "same.json";
  const std::string args = "calibrate " + p("same_rot.csv") + " --lat 45.7 --out " + out.string() +
                           " --json " + json.string();
  expect_refused(args, kInput, "cannot determine", out);
  EXPECT_FALSE(fs::exists(json));
  const testing::CliStreams r = run_cli_streams(args);
  EXPECT_NE(r.err.find("span 1 of 3 directions"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--partial"), std::string::npos) << r.err;

  // --partial: what the data determine, the rest held at the preset, said as a warning.
  const testing::CliStreams pr = run_cli_streams(args + " --partial");
  ASSERT_EQ(pr.exit_code, 0) << pr.err;
  EXPECT_NE(pr.err.find("warning: --partial"), std::string::npos) << pr.err;
  const nlohmann::json j = read_json(json);
  EXPECT_TRUE(j["partial"].get<bool>());
  ASSERT_FALSE(j["undetermined"].empty());
  const nlohmann::json c = read_json(out);
  for (const auto& name : {"Kgx", "Kgy", "Kgz"}) {
    // Held: the preset's (ideal triad) scale factor, unchanged.
    EXPECT_EQ(c["gyro"][name].get<double>(), j["preset"]["gyro"][name].get<double>()) << name;
  }
  EXPECT_EQ(run_cli_streams(args + " --partial --force --strict").exit_code, kWarning);
}

TEST_F(CliConvention, CalibrateRefusesARealVehicleLogThatNeverTurned) {
  // The PSINS toolbox's RLG log (shared/data): a quasi-static vehicle with some disturbance,
  // cut into 23 short "dwells" with --min-dwell 10; it never points an axis elsewhere.
  const std::string log = std::string(FOGCAL_SHARED_DIR) + "/data/psins/lasergyro.imu";
  if (!fs::exists(log)) GTEST_SKIP() << "no " << log;
  const fs::path out = dir_ / "lg_c.json";
  expect_refused("calibrate " + log + " --min-dwell 10 --out " + out.string(), kInput,
                 "span 1 of 3 directions", out);
}

TEST_F(CliConvention, CalibrateOnlyJudgesTheSourcesItFits) {
  // A good log: every coefficient determined; under --sources norm no turn is judged.
  const fs::path json = dir_ / "rot.json";
  const testing::CliStreams r = run_cli_streams(
      "calibrate " + p("rot.csv") + " --lat 45.7 --sources norm --json " + json.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("transition"), std::string::npos) << r.err;
  const nlohmann::json j = read_json(json);
  EXPECT_EQ(j["observable"]["rank"].get<int>(),
            24 - static_cast<int>(j["observable"]["held"].size()));
  // --sources rotation cannot see the gyro biases: refused, naming them and the cure.
  expect_refused("calibrate " + p("rot.csv") + " --lat 45.7 --sources rotation", kInput,
                 "wxo wyo wzo");
  expect_refused("calibrate " + p("rot.csv") + " --lat 45.7 --sources rotation", kInput,
                 "--sources norm,vertical,rotation determines them");
}

TEST_F(CliConvention, CalibrateTakesAMeasuredGravity) {
  const fs::path a = dir_ / "g_normal.json", b = dir_ / "g_measured.json";
  ASSERT_EQ(run_cli("calibrate " + p("rot.csv") + " --lat 45.7 --json " + a.string()).exit_code, 0);
  const double g0 = read_json(a)["site"]["gravity_mps2"].get<double>();
  const double g1 = std::round(g0 * (1.0 + 100e-6) * 1e6) / 1e6;
  ASSERT_EQ(run_cli("calibrate " + p("rot.csv") + " --lat 45.7 --gravity " + std::to_string(g1) +
                    " --json " + b.string())
                .exit_code,
            0);
  const nlohmann::json ja = read_json(a), jb = read_json(b);
  EXPECT_NEAR(jb["site"]["gravity_mps2"].get<double>(), g1, 1e-5);
  EXPECT_EQ(jb["site"]["gravity_source"].get<std::string>(), "measured (--gravity)");
  // A gravity 100 ppm larger: every accelerometer scale factor 100 ppm smaller.
  for (const auto& k : {"Kax", "Kay", "Kaz"}) {
    const double ka = ja["accel"][k].get<double>(), kb = jb["accel"][k].get<double>();
    EXPECT_NEAR(1e6 * (kb / ka - 1.0), -1e6 * (g1 / g0 - 1.0), 0.5) << k;
  }
}

}  // namespace convention
}  // namespace
}  // namespace fogcal
