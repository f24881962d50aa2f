// `fogcal plan` end to end: a noise model file in, the table, JSON, CSV and the answer out.
#include <algorithm>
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

TEST(CliPlan, SourcesShowTheLadderPerDwell) {
  const fs::path d = cli_scratch("plan_sources");
  const auto r = run_cli("plan --sources norm,vertical,rotation --dwell 60,300 --json " +
                         (d / "p.json").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("K ppm norm+vertical+rotation"), std::string::npos) << r.output;
  const auto j = nlohmann::json::parse(slurp(d / "p.json"));
  EXPECT_EQ(j["sources"], "norm+vertical+rotation");
  const auto& lad = j["sets"][0]["points"][1]["ladder"];
  ASSERT_EQ(lad.size(), 3u);
  EXPECT_LT(lad[2]["scale_factor_ppm"].get<double>(), lad[0]["scale_factor_ppm"].get<double>());
  const auto bad = run_cli("plan --sources norm,tilt");
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.output.find("--sources"), std::string::npos) << bad.output;
}

TEST(CliPlan, ExperimentAverageBiasMatchesCalibrateOnTheSameSchedule) {
  // The plan of the hand-rotated 24-attitude experiment at 300 s dwells against what
  // `calibrate` reports on a simulated log of that schedule (the paper's sensor): the bias
  // error against the experiment's average and the wander over 24 h agree per axis, and the
  // error against the average is well below the constant-bias figure (flicker).
  const fs::path d = cli_scratch("plan_vs_calibrate");
  const auto r = run_cli("plan --sources norm,vertical,rotation --dwell 300 --json " +
                         (d / "p.json").string() + " --csv " + (d / "p.csv").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("bias const deg/h norm+vertical+rotation"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("bias avg deg/h"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("wander 24 h"), std::string::npos) << r.output;
  const fs::path log = d / "log.csv";
  ASSERT_EQ(
      run_cli("simulate static --samples --rotations --rate 20 --out " + log.string()).exit_code,
      0);
  const auto c =
      run_cli("calibrate " + log.string() + " --lat 45.7 --json " + (d / "c.json").string());
  ASSERT_EQ(c.exit_code, 0) << c.output;
  const auto pj = nlohmann::json::parse(slurp(d / "p.json"));
  const auto cj = nlohmann::json::parse(slurp(d / "c.json"));
  const auto& pt = pj["sets"][0]["points"][0];
  const auto& pb = pt["gyro_bias"];
  const auto& cb = cj["gyro_bias"];
  double worst = 0.0;
  for (const char* a : {"wxo", "wyo", "wzo"}) {
    const double plan_avg = pb["vs_experiment_average_dph"][a];
    const double cal_avg = cb["vs_experiment_average_dph"][a];
    EXPECT_NEAR(plan_avg, cal_avg, 0.04 * cal_avg) << a;
    EXPECT_GT(plan_avg, 0.0008) << a;
    EXPECT_LT(plan_avg, 0.0015) << a;
    EXPECT_NEAR(pb["wander_dph"][a].get<double>(), cb["wander_dph"][a].get<double>(),
                0.01 * cb["wander_dph"][a].get<double>())
        << a;
    EXPECT_NEAR(pb["vs_constant_dph"][a].get<double>(), cb["vs_constant_dph"][a].get<double>(),
                0.04 * cb["vs_constant_dph"][a].get<double>())
        << a;
    EXPECT_LT(plan_avg, 0.5 * pb["vs_constant_dph"][a].get<double>()) << a;
    worst = std::max(worst, plan_avg);
  }
  EXPECT_DOUBLE_EQ(pt["bias_vs_experiment_dph"].get<double>(), worst);
  EXPECT_LT(pt["bias_vs_experiment_dph"].get<double>(), pt["bias_dph"].get<double>());
  EXPECT_EQ(pj["horizon_h"], 24.0);
  const std::string csv = slurp(d / "p.csv");
  EXPECT_NE(csv.find(",Egzy,bias_vs_experiment_dph,bias_wander_dph\n"), std::string::npos) << csv;
  // A longer horizon: the flicker wanders further; a zero one is refused naming the flag.
  const auto longer = run_cli(
      "plan --sources norm,vertical,rotation --dwell 300 --horizon-h 240 "
      "--json " +
      (d / "p240.json").string());
  ASSERT_EQ(longer.exit_code, 0) << longer.output;
  EXPECT_NE(longer.output.find("wander 240 h"), std::string::npos) << longer.output;
  const auto lj = nlohmann::json::parse(slurp(d / "p240.json"));
  EXPECT_GT(lj["sets"][0]["points"][0]["bias_wander_dph"].get<double>(),
            pt["bias_wander_dph"].get<double>());
  const auto bad = run_cli("plan --horizon-h 0");
  EXPECT_EQ(bad.exit_code, 5) << bad.output;
  EXPECT_NE(bad.output.find("--horizon-h"), std::string::npos) << bad.output;
}

TEST(CliPlan, UnreachableTargetNamesTheFloorAndStrictExits3) {
  const fs::path d = cli_scratch("plan_floor");
  const fs::path noise = write_noise(d, 0.0005, 0.005);
  const auto r = run_cli("plan --noise " + noise.string() + " --target 20,0.001,2 --strict");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("cannot be reached"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("bias instability (flicker)"), std::string::npos) << r.output;
  // The bias target is judged against the experiment's average, and the verdict says so.
  EXPECT_NE(r.output.find("bias (against the experiment's average) reaches only"),
            std::string::npos)
      << r.output;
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
