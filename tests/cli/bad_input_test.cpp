// The bad-input matrix of the hardening review (issue 14): every row through the CLI, each with
// the exit code of its class (README "Exit codes"), a message naming the file or option, and
// nothing left behind.
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "../test_env.hpp"
#include "cli_test_util.hpp"

namespace fogcal {
namespace {

namespace fs = std::filesystem;
using testing::cli_scratch;
using testing::run_cli;
using testing::slurp;
using testing::spit;

constexpr int kUsage = 2, kInput = 4, kOption = 5;

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

constexpr const char* kIdeal =
    R"({"Kgx":1,"Kgy":1,"Kgz":1,"Egxy":0,"Egxz":0,"Egyx":0,"Egyz":0,"Egzx":0,"Egzy":0,)"
    R"("wxo":0,"wyo":0,"wzo":0})";

// One positions CSV and one short IMU CSV for the whole file.
class BadInput : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = cli_scratch("bad_input");
    spit(dir_ / "ideal.json", kIdeal);
    spit(dir_ / "seg.json",
         R"({"rate_hz": 20, "segments": [{"type": "static", "duration_s": 60}]})");
    setup_ = run_cli("simulate static --out " + p("pos.csv")).output +
             run_cli("simulate trajectory --segments " + p("seg.json") + " --coefficients " +
                     p("ideal.json") + " --out " + p("imu.csv") + " --truth " + p("truth.csv"))
                 .output;
  }
  void SetUp() override {
    ASSERT_TRUE(fs::exists(dir_ / "pos.csv")) << setup_;
    ASSERT_TRUE(fs::exists(dir_ / "imu.csv")) << setup_;
  }
  static std::string p(const std::string& name) { return (dir_ / name).string(); }
  static fs::path dir_;
  static std::string setup_;
};
fs::path BadInput::dir_;
std::string BadInput::setup_;

// Row 1: a file name with back quotes ends up in a plot legend; gnuplot must not run it.
TEST_F(BadInput, PlotTitlesRunNoShellCommand) {
  const fs::path d = dir_ / "inject";
  fs::create_directories(d);
  const fs::path set = d / "`touch INJECTED`.csv";
  spit(set,
       "roll_deg,pitch_deg,yaw_deg\n0,0,0\n90,0,0\n0,90,0\n0,0,90\n180,0,0\n0,180,0\n"
       "45,45,0\n0,45,45\n45,0,45\n30,60,90\n");
  const auto r = run_cli("plan --positions '" + set.string() + "' --dwell 100,1000 --plot " +
                         (d / "plan.png").string() + " 2>&1; cd " + d.string() + " && ls");
  EXPECT_FALSE(fs::exists(d / "INJECTED")) << r.output;
  EXPECT_FALSE(fs::exists("INJECTED"));
}

// Row 2: a number beyond the double range.
TEST_F(BadInput, JsonNumberOverflowNamesTheFile) {
  spit(dir_ / "big.json", R"({"Kgx":1e400,"Kgy":1,"Kgz":1})");
  const auto r = run_cli("recalibrate " + p("pos.csv") + " --method lm --preset " + p("big.json"));
  EXPECT_EQ(r.exit_code, kInput) << r.output;
  EXPECT_TRUE(contains(r.output, p("big.json"))) << r.output;
  EXPECT_FALSE(contains(r.output, "json.exception")) << r.output;
}

// Row 3: a wrong JSON type names the file and the key.
TEST_F(BadInput, WrongJsonTypeNamesFileAndKey) {
  spit(dir_ / "name0.json", R"({"name":0, "segments": [{"type": "static", "duration_s": 10}]})");
  const auto r =
      run_cli("simulate trajectory --segments " + p("name0.json") + " --coefficients " +
              p("ideal.json") + " --out " + p("never.csv") + " --truth " + p("never_truth.csv"));
  EXPECT_EQ(r.exit_code, kInput) << r.output;
  EXPECT_TRUE(contains(r.output, p("name0.json")) && contains(r.output, "'name'")) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "never.csv"));
}

// Row 4: an IMU CSV whose column header is its last line, without a line break.
TEST_F(BadInput, HeaderAsLastLineIsNoSamples) {
  const std::string text = slurp(dir_ / "imu.csv");
  const std::size_t header = text.find("\nt_s,");
  ASSERT_NE(header, std::string::npos);
  const std::size_t end = text.find('\n', header + 1);
  spit(dir_ / "header_only.csv", text.substr(0, end));  // no trailing newline
  const auto r = run_cli("navigate " + p("header_only.csv") + " --coefficients " + p("ideal.json"));
  EXPECT_EQ(r.exit_code, kInput) << r.output;
  EXPECT_TRUE(contains(r.output, p("header_only.csv"))) << r.output;
  EXPECT_TRUE(contains(r.output, "no samples")) << r.output;
}

// Row 5: integers are integers, seeds are non-negative.
TEST_F(BadInput, NonIntegersAreNotTakenAsIntegers) {
  for (const std::string body :
       {R"({"runs": 2.7})", R"({"runs": 1e10})", R"({"seed": -1.5})", R"({"max_cycles": 1e300})"}) {
    spit(dir_ / "scenario.json", body);
    const auto r = run_cli("mcs --scenario " + p("scenario.json") + " --methods lm");
    EXPECT_EQ(r.exit_code, kInput) << body << ": " << r.output;
    EXPECT_TRUE(contains(r.output, p("scenario.json"))) << r.output;
  }
  for (const std::string seed : {"-1", "1.5", "x"}) {
    const auto r = run_cli("simulate static --seed " + seed + " --out " + p("never.csv"));
    EXPECT_EQ(r.exit_code, kOption) << r.output;
    EXPECT_TRUE(contains(r.output, "--seed")) << r.output;
  }
  EXPECT_FALSE(fs::exists(dir_ / "never.csv"));
}

// Row 6: sizes implied by options are bounded before allocation; devices and FIFOs refused.
TEST_F(BadInput, UnboundedSizesAreRefusedBeforeAllocating) {
  spit(dir_ / "long.json", R"({"segments": [{"type": "static", "duration_s": 1e300}]})");
  auto r = run_cli("simulate trajectory --segments " + p("long.json") + " --coefficients " +
                   p("ideal.json") + " --out " + p("never.csv") + " --truth " + p("nt.csv"));
  EXPECT_EQ(r.exit_code, kInput) << r.output;  // the file's content, named with the file
  EXPECT_TRUE(contains(r.output, "duration_s")) << r.output;
  r = run_cli("simulate static --samples --rate 1e5 --dwell 200 --out " + p("never.csv"));
  EXPECT_EQ(r.exit_code, kOption) << r.output;
  r = run_cli("simulate static --samples --rate 1000 --dwell 1e7 --out " + p("never.csv"));
  EXPECT_EQ(r.exit_code, kOption) << r.output;
  EXPECT_TRUE(contains(r.output, "GiB")) << r.output;
  r = run_cli("inspect /dev/zero");
  EXPECT_EQ(r.exit_code, kInput) << r.output;
  EXPECT_TRUE(contains(r.output, "character device")) << r.output;
  const fs::path fifo = dir_ / "fifo.csv";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  r = run_cli("inspect " + fifo.string());  // must not block
  EXPECT_EQ(r.exit_code, kInput) << r.output;
  EXPECT_TRUE(contains(r.output, "FIFO")) << r.output;
  fs::remove(fifo);
  EXPECT_FALSE(fs::exists(dir_ / "never.csv"));
}

// Row 7: two outputs on one path, or a failing plot after a data output: nothing is written.
TEST_F(BadInput, NoPartialOutputs) {
  auto r = run_cli("recalibrate " + p("pos.csv") + " --method lm --json " + p("same.json") +
                   " --out " + p("same.json"));
  EXPECT_EQ(r.exit_code, kInput) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "same.json"));
  // A gnuplot that fails: the trajectory CSV must not be left behind either.
  const fs::path bin = dir_ / "badbin";
  fs::create_directories(bin);
  spit(bin / "gnuplot", "#!/bin/sh\necho 'gnuplot: broken' >&2\nexit 1\n");
  fs::permissions(bin / "gnuplot", fs::perms::owner_all);
  const std::string cmd = "navigate " + p("imu.csv") + " --coefficients " + p("ideal.json") +
                          " --align-s 30 --out " + p("traj.csv") + " --plot " + p("traj.png");
  const std::string line = "PATH=" + bin.string() + ":$PATH " + std::string(FOGCAL_CLI) + " " +
                           cmd + " > /dev/null 2>&1";
  EXPECT_NE(std::system(line.c_str()), 0);
  EXPECT_FALSE(fs::exists(dir_ / "traj.csv"));
  EXPECT_FALSE(fs::exists(dir_ / "traj.png"));
}

// Row 8: an input is never replaced, not even with --force.
TEST_F(BadInput, InputIsNeverOverwritten) {
  fs::copy_file(dir_ / "pos.csv", dir_ / "p.csv", fs::copy_options::overwrite_existing);
  const std::string before = slurp(dir_ / "p.csv");
  const auto r =
      run_cli("recalibrate " + p("p.csv") + " --method lm --out " + p("p.csv") + " --force");
  EXPECT_EQ(r.exit_code, kInput) << r.output;
  EXPECT_TRUE(contains(r.output, "input")) << r.output;
  EXPECT_EQ(slurp(dir_ / "p.csv"), before);
}

// Row 9: the old fixed temporary name, planted as a symlink, is not followed.
TEST_F(BadInput, PlantedTemporarySymlinkIsNotFollowed) {
  spit(dir_ / "victim.txt", "keep");
  fs::remove(dir_ / "c.json.tmp-fogcal");
  fs::create_symlink(dir_ / "victim.txt", dir_ / "c.json.tmp-fogcal");
  const auto r = run_cli("recalibrate " + p("pos.csv") + " --method lm --out " + p("c.json"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(slurp(dir_ / "victim.txt"), "keep");
  EXPECT_TRUE(fs::exists(dir_ / "c.json"));
}

// Row 10: messages stay one bounded line; a BOM is not part of the first column name.
TEST_F(BadInput, MessagesAreBoundedAndABomIsStripped) {
  const std::string text = slurp(dir_ / "pos.csv");
  const std::size_t second = text.find('\n', text.find('\n') + 1) + 1;
  spit(dir_ / "wide.csv", text.substr(0, second) + "P99,7200,300," + std::string(2'000'000, '7') +
                              "x,1,1,0,0,0\n" + text.substr(second));
  auto r = run_cli("inspect " + p("wide.csv"));
  EXPECT_EQ(r.exit_code, kInput) << r.output.substr(0, 300);
  EXPECT_LT(r.output.size(), 1000u);
  spit(dir_ / "binary.csv", text.substr(0, second) + std::string("\x01\n\x02\xff,\n", 6));
  r = run_cli("inspect " + p("binary.csv"));
  EXPECT_EQ(r.exit_code, kInput) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  spit(dir_ / "bom.csv", "\xEF\xBB\xBF" + text);
  r = run_cli("inspect " + p("bom.csv"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

// Row 11: documented exit codes; zero samples navigated is an error, not "0.00 m".
TEST_F(BadInput, ExitCodesPerClass) {
  auto r = run_cli("foo");
  EXPECT_EQ(r.exit_code, kUsage) << r.output;
  EXPECT_TRUE(contains(r.output, "unknown command 'foo'")) << r.output;
  r = run_cli("recalibrate " + p("pos.csv") + " --no-such-flag");
  EXPECT_EQ(r.exit_code, kUsage) << r.output;
  r = run_cli("recalibrate " + p("pos.csv") + " --method warp");
  EXPECT_EQ(r.exit_code, kOption) << r.output;
  r = run_cli("inspect " + p("missing.csv"));
  EXPECT_NE(r.exit_code, 0) << r.output;
  r = run_cli("navigate " + p("imu.csv") + " --coefficients " + p("ideal.json") + " --align-s 60");
  EXPECT_EQ(r.exit_code, kInput) << r.output;
  EXPECT_TRUE(contains(r.output, "no samples are left")) << r.output;
  r = run_cli("--help");
  EXPECT_TRUE(contains(r.output, "Exit codes")) << r.output;
}

// Item 3 (a command killed mid-run leaves no partial report): tests/cli/interrupt_test.cpp.

}  // namespace
}  // namespace fogcal
