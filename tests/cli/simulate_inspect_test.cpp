#include <fstream>

#include <gtest/gtest.h>

#include "cli_test_util.hpp"

namespace fogcal {
namespace {

using testing::cli_scratch;
using testing::run_cli;
using testing::slurp;

TEST(CliSimulateStatic, WritesPositionsAndRefusesToOverwrite) {
  const auto d = cli_scratch("sim");
  const auto out = d / "pos.csv";
  auto r = run_cli("simulate static --seed 3 --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string first = slurp(out);
  EXPECT_EQ(first.rfind("position,start_s,dwell_s,Ngx,Ngy,Ngz,roll_deg,pitch_deg,yaw_deg\n", 0),
            0u);
  r = run_cli("simulate static --seed 4 --out " + out.string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("--force"), std::string::npos) << r.output;
  EXPECT_EQ(slurp(out), first);
  r = run_cli("simulate static --seed 4 --force --out " + out.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(slurp(out), first);
}

TEST(CliSimulateStatic, OutOfRangeOptionsFailWithoutOutput) {
  const auto d = cli_scratch("simbad");
  for (const std::string bad : {"--dwell -5", "--lat 91", "--rate 0", "--positions random:zz",
                                "--arw -1", "--truth /no/such.json"}) {
    const auto out = d / "x.csv";
    const auto r = run_cli("simulate static " + bad + " --out " + out.string());
    EXPECT_NE(r.exit_code, 0) << bad;
    EXPECT_FALSE(std::filesystem::exists(out)) << bad;
    EXPECT_FALSE(r.output.empty()) << bad;
  }
}

TEST(CliInspect, PrintsIndicatorsAndJson) {
  const auto d = cli_scratch("inspect");
  const auto pos = d / "pos.csv";
  ASSERT_EQ(run_cli("simulate static --no-noise --out " + pos.string()).exit_code, 0);
  {
    std::ofstream c(d / "c.json");
    c << R"({"Kgx":643.50373651,"Kgy":645.62852456,"Kgz":645.17583651,"wxo":0.01562779,)"
         R"("wyo":0.03213767,"wzo":0.02793626,"Egxy":0.00099183,"Egxz":0.00010717,)"
         R"("Egyx":-0.00037044,"Egyz":0.00014048,"Egzx":0.00010505,"Egzy":-0.00041586})";
  }
  const auto json = d / "summary.json";
  const auto r = run_cli("inspect " + pos.string() + " --coefficients " + (d / "c.json").string() +
                         " --json " + json.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("sigma ="), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(json));
  EXPECT_NE(slurp(json).find("\"rms\""), std::string::npos);
}

TEST(CliInspect, BadInputsNameTheFileAndLine) {
  const auto d = cli_scratch("inspectbad");
  {
    std::ofstream f(d / "bad.csv");
    f << "position,dwell_s,Ngx,Ngy,Ngz\nP1,300,1,2,3\nP2,300,1,x,3\n";
  }
  auto r = run_cli("inspect " + (d / "bad.csv").string());
  EXPECT_EQ(r.exit_code, 4);
  EXPECT_NE(r.output.find("bad.csv:3"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("error:"), std::string::npos) << r.output;
  r = run_cli("inspect " + (d / "missing.csv").string());
  EXPECT_NE(r.exit_code, 0);
}

}  // namespace
}  // namespace fogcal
