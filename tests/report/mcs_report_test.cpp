#include "fogcal/report/mcs_report.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "fogcal/calib/mcs_study.hpp"

namespace fogcal::report {
namespace {

TEST(McsReport, JsonTableAndFiguresHaveEveryPart) {
  calib::McsStudyOptions o;
  o.methods = {"nafsa", "lm", "turntable"};
  o.runs = 6;
  o.estimators.three_phase.max_cycles = 1;
  o.trace_methods = {"nafsa", "safsa"};
  const calib::McsStudyResult r = calib::run_mcs_study(o);

  const nlohmann::ordered_json j = mcs_study_json(r);
  EXPECT_TRUE(j.contains("truth"));
  EXPECT_TRUE(j.contains("crlb"));
  for (const char* m : {"nafsa", "lm", "turntable"}) {
    ASSERT_TRUE(j["methods"].contains(m)) << m;
    for (const char* k : {"parameters", "std", "rmse", "evaluations_per_run", "wall_s"}) {
      EXPECT_TRUE(j["methods"][m].contains(k)) << m << "." << k;
    }
    EXPECT_EQ(j["methods"][m]["parameters"].size(), 12u);
  }
  EXPECT_EQ(j["indicator"], "rms");  // a user's study: rms, not the paper's sigma
  const std::string md = table3_markdown(r);
  EXPECT_NE(md.find("RMSE / CRLB"), std::string::npos);
  EXPECT_NE(md.find("RMSE (ppm)"), std::string::npos);  // RMSE beside std and the bound
  EXPECT_NE(md.find("std (ppm)"), std::string::npos);
  EXPECT_NE(md.find("Egxy+Egyx"), std::string::npos);
  EXPECT_NE(md.find("ppm"), std::string::npos);
  const auto figs = mcs_figures(r);
  EXPECT_EQ(figs.size(), 4u);
  EXPECT_EQ(mcs_figure_paths("d", true).size(), 12u);
}

}  // namespace
}  // namespace fogcal::report
