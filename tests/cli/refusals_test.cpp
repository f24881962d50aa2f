// Inputs that ran silently or failed with the wrong reason (issue 21 item 5): empty output
// names, zero or negative rates, noise terms beyond physical bounds, a plot cut short by a full
// disk, a degenerate attitude set in `plan`.
#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "cli_test_util.hpp"

namespace fogcal {
namespace {

namespace fs = std::filesystem;
using testing::cli_scratch;
using testing::run_cli;
using testing::spit;

constexpr int kExitInput = 4, kExitOption = 5;

/// The number of lines of `out` that begin with "error:".
int error_lines(const std::string& out) {
  int n = 0;
  for (std::size_t at = 0; (at = out.find("error:", at)) != std::string::npos; at += 6) {
    n += at == 0 || out[at - 1] == '\n' ? 1 : 0;
  }
  return n;
}

::testing::AssertionResult refused(const testing::CliRun& r, int code, const std::string& named) {
  if (r.exit_code != code || error_lines(r.output) != 1 ||
      r.output.find(named) == std::string::npos) {
    return ::testing::AssertionFailure()
           << "exit " << r.exit_code << ", wanted " << code << " naming " << named << ":\n"
           << r.output;
  }
  return ::testing::AssertionSuccess();
}

class CliRefusals : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = cli_scratch("refusals");
    run_cli("simulate static --out " + p("pos.csv"));
  }
  static std::string p(const std::string& name) { return (dir_ / name).string(); }
  static fs::path dir_;
};
fs::path CliRefusals::dir_;

TEST_F(CliRefusals, AnEmptyOutputNameNamesTheFlag) {
  EXPECT_TRUE(refused(run_cli("simulate static --out ''"), kExitOption, "--out"));
  EXPECT_TRUE(refused(run_cli("recalibrate " + p("pos.csv") + " --out ''"), kExitOption, "--out"));
  EXPECT_TRUE(refused(run_cli("reproduce --quick --out ''"), kExitOption, "--out"));
  EXPECT_TRUE(
      refused(run_cli("recalibrate " + p("pos.csv") + " --json ''"), kExitOption, "--json"));
  EXPECT_TRUE(refused(run_cli("plan --plot ''"), kExitOption, "--plot"));
}

TEST_F(CliRefusals, AZeroOrNegativeRateIsRefused) {
  for (const char* rate : {"0", "-5", "nan"}) {
    EXPECT_TRUE(refused(run_cli(std::string("judge --rate-hz ") + rate), kExitOption, "--rate-hz"));
  }
}

TEST_F(CliRefusals, NoiseBeyondPhysicalBoundsIsRefusedNamingTheTerm) {
  spit(dir_ / "huge.json", R"({"gyro": {"arw_deg_rth": 1e300}})");
  const auto sim =
      run_cli("simulate static --samples --noise " + p("huge.json") + " --out " + p("nan.csv"));
  EXPECT_TRUE(refused(sim, kExitInput, "gyro.arw_deg_rth"));
  EXPECT_FALSE(fs::exists(dir_ / "nan.csv"));  // was: -nan samples
  const auto plan = run_cli("plan --noise " + p("huge.json"));
  EXPECT_TRUE(refused(plan, kExitInput, "gyro.arw_deg_rth"));
  EXPECT_EQ(plan.output.find("zero"), std::string::npos) << plan.output;  // was: "all ... zero"
}

TEST_F(CliRefusals, APlotCutShortNamesTheLimitAndLeavesNothing) {
  if (std::system("gnuplot --version > /dev/null 2>&1") != 0) GTEST_SKIP() << "no gnuplot";
  const fs::path d = dir_ / "plot";
  fs::create_directories(d);
  // A 20 KiB file size limit (the disk "full" for this process): the data and the script fit,
  // the PNG (some 50 KiB) is cut short; SIGXFSZ ignored, so writes fail as on a full disk.
  const std::string cmd = "sh -c \"trap '' XFSZ; ulimit -f 40; " + std::string(FOGCAL_CLI) +
                          " plan --plot " + (d / "p.png").string() + "\" 2>&1";
  FILE* pipe = ::popen(cmd.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string out;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, pipe)) > 0;) out.append(buf, n);
  const int status = ::pclose(pipe);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
    GTEST_SKIP() << "the image fit in 20 KiB: nothing cut short";
  }
  EXPECT_EQ(WEXITSTATUS(status), kExitInput) << out;
  EXPECT_NE(out.find("error: " + (d / "p.png").string()), std::string::npos) << out;
  EXPECT_NE(out.find("ulimit -f"), std::string::npos) << out;
  EXPECT_EQ(out.find("is gnuplot installed"), std::string::npos) << out;
  EXPECT_TRUE(fs::is_empty(d)) << "a plot file or a temporary file was left";
}

TEST_F(CliRefusals, PlanNamesADegenerateAttitudeSet) {
  std::string csv = "roll_deg,pitch_deg,yaw_deg\n";
  for (int i = 0; i < 12; ++i) csv += "0,0,0\n";
  spit(dir_ / "one_attitude.csv", csv);
  EXPECT_TRUE(refused(run_cli("plan --positions " + p("one_attitude.csv")), kExitInput,
                      "attitude set '" + p("one_attitude.csv") + "'"));
}

}  // namespace
}  // namespace fogcal
