// The verdict's JSON (`fogcal judge --json`): the keys the issue lists, exactly.
#include "fogcal/report/judge_report.hpp"

#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../judge/judge_test_util.hpp"

namespace fogcal::report {
namespace {

using judge::testing::biased_set;

TEST(JudgeReport, JsonHasTheDocumentedKeys) {
  judge::JudgeOptions o;
  o.trajectory = judge::judge_trajectory("static24h", 0.25, 10.0);
  o.runs = 3;
  const judge::JudgeResult r = judge::judge(o, {biased_set("a", 0.01), biased_set("b", 0.03)});
  const nlohmann::json j = nlohmann::json::parse(judge_json(r).dump());
  ASSERT_TRUE(j.contains("sets"));
  ASSERT_TRUE(j.contains("pairwise"));
  ASSERT_EQ(j["sets"].size(), 3u);
  for (const auto& s : j["sets"]) {
    ASSERT_TRUE(s.contains("coefficients"));
    EXPECT_EQ(s["coefficients"].size(), 12u);
    EXPECT_TRUE(s["coefficients"].contains("Kgx"));
    for (const char* k : {"final_error_m", "max_error_m"}) {
      ASSERT_TRUE(s.contains(k)) << k;
      for (const char* q : {"mean", "std", "p5", "p50", "p95"}) {
        EXPECT_TRUE(s[k][q].is_number()) << k << "." << q;
      }
    }
    for (const char* q : {"mean", "std"}) {
      EXPECT_TRUE(s["predicted_final_error_m"][q].is_number()) << q;
    }
  }
  EXPECT_EQ(j["sets"][0]["coefficients"].get<Coefficients>(), r.sets[0].coefficients.gyro);
  // Every pair once: (a, b), (a, truth), (b, truth).
  ASSERT_EQ(j["pairwise"].size(), 3u);
  EXPECT_EQ(j["pairwise"][0]["a"], "a");
  EXPECT_EQ(j["pairwise"][0]["b"], "b");
  for (const auto& p : j["pairwise"]) {
    const double v = p["p_a_better"].get<double>();
    EXPECT_GE(v, 0.0);
    EXPECT_LE(v, 1.0);
  }
}

}  // namespace
}  // namespace fogcal::report
