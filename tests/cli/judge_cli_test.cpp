// `fogcal judge` end to end: the verdict JSON with the documented keys, the figure in the format
// asked for, plain progress lines when stderr is not a terminal, and refusals before any work.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../test_env.hpp"
#include "cli_test_util.hpp"
#include "fogcal/model/coefficients.hpp"

namespace fogcal {
namespace {

namespace fs = std::filesystem;
using testing::cli_scratch;
using testing::run_cli;
using testing::slurp;

class CliJudge : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = cli_scratch("judge");
    write_coefficients(dir_ / "now.json", Coefficients::paper_preset(), false);
    Coefficients off = Coefficients::paper_preset();
    off[wxo] += 0.05;  // deg/h
    write_coefficients(dir_ / "off.json", off, false);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  // 15 min of static navigation at 10 Hz: quick, and the bias error still shows.
  std::string args() const {
    return "judge --trajectory static24h --static-hours 0.25 --rate-hz 10 --truth " +
           path("now.json") + " --coefficients " + path("now.json") + "," + path("off.json") +
           " --runs 4 --seed 3";
  }
  fs::path dir_;
};

TEST_F(CliJudge, VerdictJsonFigureAndDeterminism) {
  const auto r =
      run_cli(args() + " --threads 2 --json " + path("v.json") + " --plot " + path("v.svg"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find('\r'), std::string::npos) << "no carriage returns off a terminal";
  const nlohmann::json j = nlohmann::json::parse(slurp(path("v.json")));
  ASSERT_EQ(j["sets"].size(), 3u);  // now, off and the exact truth
  EXPECT_EQ(j["sets"][0]["coefficients"].get<Coefficients>(), Coefficients::paper_preset());
  for (const auto& s : j["sets"]) {
    for (const char* k : {"final_error_m", "max_error_m"}) {
      for (const char* q : {"mean", "std", "p5", "p50", "p95"}) {
        EXPECT_TRUE(s[k][q].is_number()) << s["name"] << " " << k << "." << q;
      }
    }
    EXPECT_TRUE(s["predicted_final_error_m"]["mean"].is_number());
    EXPECT_TRUE(s["predicted_final_error_m"]["std"].is_number());
  }
  const auto& pair = j["pairwise"][0];
  EXPECT_EQ(pair["a"], "now");
  EXPECT_EQ(pair["b"], "off");
  // 0.05 deg/h of bias error loses every realisation to the true coefficients.
  EXPECT_EQ(pair["p_a_better"].get<double>(), 1.0) << j["pairwise"].dump();
  EXPECT_NE(r.output.find("P("), std::string::npos) << r.output;
  EXPECT_NE(slurp(path("v.svg")).find("<svg"), std::string::npos);
  EXPECT_FALSE(fs::exists(path("v.svg.png")));

  // The same seed on one thread: the same numbers (a determinism check: Release only).
  if (testing::sanitized()) return;
  const auto one = run_cli(args() + " --threads 1 --quiet --json " + path("v1.json"));
  ASSERT_EQ(one.exit_code, 0) << one.output;
  const nlohmann::json k = nlohmann::json::parse(slurp(path("v1.json")));
  for (std::size_t s = 0; s < 3; ++s) {
    EXPECT_EQ(k["sets"][s]["final_error_m"], j["sets"][s]["final_error_m"]);
    EXPECT_EQ(k["sets"][s]["runs_final_error_m"], j["sets"][s]["runs_final_error_m"]);
  }
  EXPECT_EQ(k["pairwise"], j["pairwise"]);
}

TEST_F(CliJudge, BadOptionsFailBeforeAnyWork) {
  auto r = run_cli(args() + " --plot " + path("v.jpg"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find(".png or .svg"), std::string::npos) << r.output;
  r = run_cli(args() + " --runs 1");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("runs"), std::string::npos) << r.output;
  r = run_cli("judge --truth " + path("now.json") + " --coefficients " + path("now.json") +
              " --trajectory " + path("no_such.json"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("no_such.json"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace fogcal
