// `fogcal plan` end to end: a noise model file in, the table, JSON, CSV and the answer out.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_test_util.hpp"

namespace fogcal {
namespace {

namespace fs = std::filesystem;
using testing::cli_scratch;
using testing::run_cli;
using testing::slurp;

fs::path write_noise(const fs::path& dir, double arw, double b) {
  const fs::path p = dir / "noise.json";
  std::ofstream(p) << "{\"noise_model\": {\"gyro\": {\"arw_deg_rth\": " << arw
                   << ", \"bias_instability_dph\": " << b << "}}, \"axes\": {}}\n";
  return p;
}

TEST(CliPlan, SaysHowLongToDwellForAReachableTarget) {
  const fs::path d = cli_scratch("plan_ok");
  const fs::path noise = write_noise(d, 0.0005, 0.0005);
  const auto r = run_cli("plan --noise " + noise.string() +
                         " --target 300,0.01,40 --positions "
                         "24,12 --json " +
                         (d / "p.json").string() + " --csv " + (d / "p.csv").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("24 attitudes (24): dwell"), std::string::npos) << r.output;
  const auto j = nlohmann::json::parse(slurp(d / "p.json"));
  ASSERT_EQ(j["sets"].size(), 2u);
  EXPECT_EQ(j["sets"][0]["name"], "24");
  ASSERT_TRUE(j["sets"][0]["dwell_reaching_target_s"].is_number());
  const double dwell = j["sets"][0]["dwell_reaching_target_s"];
  // The reported dwell is the first grid point meeting the target.
  for (const auto& p : j["sets"][0]["points"]) {
    EXPECT_EQ(p["meets_target"].get<bool>(), p["dwell_s"].get<double>() >= dwell) << p["dwell_s"];
    EXPECT_TRUE(p["std"].contains("Kgx"));
  }
  // The 12-attitude set needs at least as long.
  if (j["sets"][1]["dwell_reaching_target_s"].is_number()) {
    EXPECT_GE(j["sets"][1]["dwell_reaching_target_s"].get<double>(), dwell);
  }
  EXPECT_EQ(j["noise"]["gyro"]["gx"]["arw_deg_rth"], 0.0005);
  const std::string csv = slurp(d / "p.csv");
  EXPECT_EQ(csv.rfind("set,dwell_s,experiment_s,Kgx,", 0), 0u);
}

TEST(CliPlan, UnreachableTargetNamesTheFloorAndStrictExits3) {
  const fs::path d = cli_scratch("plan_floor");
  const fs::path noise = write_noise(d, 0.0005, 0.005);
  const auto r = run_cli("plan --noise " + noise.string() + " --target 20,0.001,2 --strict");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("cannot be reached"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("bias instability (flicker)"), std::string::npos) << r.output;
  const auto lax = run_cli("plan --noise " + noise.string() + " --target 20,0.001,2");
  EXPECT_EQ(lax.exit_code, 0) << lax.output;
}

TEST(CliPlan, BadInputsAreRefused) {
  const fs::path d = cli_scratch("plan_bad");
  const fs::path noise = write_noise(d, 0.0005, 0.005);
  auto r = run_cli("plan --noise " + noise.string() + " --target 20,0.001");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("--target"), std::string::npos) << r.output;
  r = run_cli("plan --positions random:5");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("at least 9"), std::string::npos) << r.output;
  std::ofstream(d / "bad.json") << "{\"gyro\": {\"arw\": 1}}";
  r = run_cli("plan --noise " + (d / "bad.json").string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("arw"), std::string::npos) << r.output;
  std::ofstream(d / "exists.json") << "{}";
  r = run_cli("plan --json " + (d / "exists.json").string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_EQ(slurp(d / "exists.json"), "{}");
}

}  // namespace
}  // namespace fogcal
