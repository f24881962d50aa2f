// `fogcal recalibrate` and `fogcal mcs` end to end.
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_test_util.hpp"

namespace fogcal {
namespace {

using testing::cli_scratch;
using testing::read_json;
using testing::run_cli;

// A coefficients file: the paper's preset with every K multiplied by `k_scale` (data in other
// units) and Kgz by `kgz_factor` besides.
std::filesystem::path scaled_truth(const std::filesystem::path& dir, double k_scale,
                                   double kgz_factor = 1.0, const std::string& name = "truth") {
  const auto p = dir / (name + ".json");
  std::ofstream out(p);
  out.precision(17);
  out << "{\"Kgx\": " << 643.50373651 * k_scale << ", \"Kgy\": " << 645.62852456 * k_scale
      << ", \"Kgz\": " << 645.17583651 * k_scale * kgz_factor
      << ", \"wxo\": 0.01562779, \"wyo\": 0.03213767, \"wzo\": 0.02793626, "
         "\"Egxy\": 0.00099183, \"Egxz\": 0.00010717, \"Egyx\": -0.00037044, "
         "\"Egyz\": 0.00014048, \"Egzx\": 0.00010505, \"Egzy\": -0.00041586}\n";
  return p;
}

TEST(CliRecalibrate, NoFlagsGivesLeastSquaresWithStdAndBound) {
  const auto d = cli_scratch("recal");
  const auto pos = d / "pos.csv";
  ASSERT_EQ(run_cli("simulate static --seed 9 --out " + pos.string()).exit_code, 0);
  const auto out = d / "lm.json";
  const auto r = run_cli("recalibrate " + pos.string() + " --json " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("termination: converged"), std::string::npos) << r.output;
  const nlohmann::json j = read_json(out);
  for (const char* k : {"method", "unit", "termination", "warnings", "parameters", "std", "bound",
                        "covariance", "observable", "scale_factor_ppm_vs_preset",
                        "coefficient_units", "evaluations_per_run", "wall_s"}) {
    EXPECT_TRUE(j.contains(k)) << k;
  }
  EXPECT_EQ(j["method"], "lm");
  EXPECT_EQ(j["unit"], "counts");
  EXPECT_EQ(j["termination"], "converged");
  for (const char* c :
       {"Kgx", "Kgy", "Kgz", "wxo", "wyo", "wzo", "Egxy", "Egxz", "Egyx", "Egyz", "Egzx", "Egzy"}) {
    EXPECT_TRUE(j["parameters"][c].is_number()) << c;
    EXPECT_GT(j["std"][c].get<double>(), 0.0) << c;
    EXPECT_GT(j["bound"]["coefficients"][c].get<double>(), 0.0) << c;
  }
  // The standard deviations are LM's own: at the bound.
  EXPECT_NEAR(j["std"]["Kgx"].get<double>() / j["bound"]["coefficients"]["Kgx"].get<double>(), 1.0,
              0.05);
  // Not overwritten without --force; the result file is a coefficients file.
  EXPECT_NE(run_cli("recalibrate " + pos.string() + " --json " + out.string()).exit_code, 0);
  EXPECT_EQ(run_cli("inspect " + pos.string() + " --coefficients " + out.string()).exit_code, 0);
}

TEST(CliRecalibrate, AGapInASamplesCsvSplitsThePositionWithAWarning) {
  // 20 s of rows missing in the middle of P05: two pieces of 50 s, said on stderr and in the
  // JSON, and the coefficients close to the gap-free ones.
  const auto d = cli_scratch("recal_gap");
  const auto csv = d / "samples.csv", gap = d / "gap.csv";
  ASSERT_EQ(
      run_cli("simulate static --samples --dwell 120 --rate 20 --seed 5 --out " + csv.string())
          .exit_code,
      0);
  std::ifstream in(csv);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  const std::size_t mid = 1 + 4 * 2400 + 1200;
  std::ofstream out(gap);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (i < mid - 200 || i >= mid + 200) out << lines[i] << '\n';
  }
  out.close();
  const auto j0 = d / "r0.json", j1 = d / "r1.json";
  ASSERT_EQ(run_cli("recalibrate " + csv.string() + " --json " + j0.string()).exit_code, 0);
  const auto r = run_cli("recalibrate " + gap.string() + " --json " + j1.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("warning: dwell P05 (t = "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("longer than --max-gap 0.25 s"), std::string::npos) << r.output;
  const nlohmann::json a = read_json(j0), b = read_json(j1);
  EXPECT_EQ(b["positions"], 25);
  EXPECT_NE(b["warnings"].dump().find("misses 400 row(s) in 1 gap(s)"), std::string::npos)
      << b["warnings"].dump();
  EXPECT_TRUE(a["warnings"].empty());
  for (const auto& [k, sd] : a["std"].items()) {
    EXPECT_LT(std::abs(b["parameters"][k].get<double>() - a["parameters"][k].get<double>()),
              1.5 * sd.get<double>())
        << k;
  }
}

TEST(CliRecalibrate, MaxGapDecidesWhetherAGapSplitsAndInspectSaysSo) {
  // 1 s of rows missing in P05: split at the default --max-gap (0.25 s), whole with --max-gap 2;
  // recalibrate and inspect agree, and inspect says so on stderr.
  const auto d = cli_scratch("recal_maxgap");
  const auto csv = d / "samples.csv", gap = d / "gapdwell.csv";
  ASSERT_EQ(run_cli("simulate static --samples --dwell 60 --rate 20 --seed 6 --out " + csv.string())
                .exit_code,
            0);
  std::ifstream in(csv);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  const std::size_t mid = 1 + 4 * 1200 + 600;
  std::ofstream out(gap);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (i < mid || i >= mid + 20) out << lines[i] << '\n';
  }
  out.close();
  const auto j1 = d / "split.json", j2 = d / "whole.json";
  const auto split = run_cli("recalibrate " + gap.string() + " --json " + j1.string());
  ASSERT_EQ(split.exit_code, 0) << split.output;
  EXPECT_EQ(read_json(j1)["positions"], 25);
  const auto whole = run_cli("recalibrate " + gap.string() + " --max-gap 2 --json " + j2.string());
  ASSERT_EQ(whole.exit_code, 0) << whole.output;
  const nlohmann::json w = read_json(j2);
  EXPECT_EQ(w["positions"], 24);
  EXPECT_EQ(w["warnings"].dump().find("split into"), std::string::npos) << w["warnings"].dump();
  EXPECT_NE(w["warnings"].dump().find("misses 20 row(s)"), std::string::npos)
      << w["warnings"].dump();
  const auto ij = d / "inspect.json";
  const auto inspect = run_cli("inspect " + gap.string() + " --json " + ij.string());
  ASSERT_EQ(inspect.exit_code, 0) << inspect.output;
  EXPECT_NE(inspect.output.find("P05.2"), std::string::npos) << inspect.output;
  EXPECT_NE(inspect.output.find("warning: dwell P05 (t = "), std::string::npos) << inspect.output;
  EXPECT_NE(inspect.output.find("warning: the log misses 20 row(s)"), std::string::npos)
      << inspect.output;
  EXPECT_NE(read_json(ij)["warnings"].dump().find("split into P05.1 .. P05.2"), std::string::npos);
  const auto inspect_whole = run_cli("inspect " + gap.string() + " --max-gap 2");
  ASSERT_EQ(inspect_whole.exit_code, 0) << inspect_whole.output;
  EXPECT_EQ(inspect_whole.output.find("P05.2"), std::string::npos) << inspect_whole.output;
}

TEST(CliRecalibrate, AnyDeclaredUnit) {
  // The same triad with outputs in deg/h (K ~ 1) and in deg/s (K ~ 1/3600): declared, the
  // least-squares answer comes back in that unit with its standard deviations.
  for (const auto& [unit, k] : std::vector<std::pair<std::string, double>>{
           {"deg/h", 1.0 / 645.0}, {"deg/s", 1.0 / (645.0 * 3600.0)}}) {
    const auto d = cli_scratch("recalunit");
    const auto pos = d / "pos.csv";
    ASSERT_EQ(run_cli("simulate static --seed 4 --truth " + scaled_truth(d, k).string() +
                      " --out " + pos.string())
                  .exit_code,
              0);
    const auto out = d / "r.json";
    const auto r =
        run_cli("recalibrate " + pos.string() + " --gyro-unit " + unit + " --json " + out.string());
    ASSERT_EQ(r.exit_code, 0) << unit << "\n" << r.output;
    const nlohmann::json j = read_json(out);
    EXPECT_EQ(j["unit"], unit);
    EXPECT_NEAR(j["parameters"]["Kgx"].get<double>(), 643.50373651 * k, 1e-3 * 643.5 * k);
    EXPECT_NEAR(j["parameters"]["wyo"].get<double>(), 0.032, 0.03);
    EXPECT_GT(j["std"]["Kgx"].get<double>(), 0.0);
    EXPECT_NE(j["coefficient_units"]["Kgx"].get<std::string>().find(unit), std::string::npos);
    // Declared in the wrong unit: an error that says what the data look like.
    const std::string wrong = unit == "deg/h" ? "deg/s" : "deg/h";
    const auto bad = run_cli("recalibrate " + pos.string() + " --gyro-unit " + wrong);
    EXPECT_EQ(bad.exit_code, 4) << bad.output;
    EXPECT_NE(bad.output.find("look like " + unit), std::string::npos) << bad.output;
  }
}

TEST(CliRecalibrate, PresetInOtherUnitsIsAnErrorNamingTheImpliedK) {
  const auto d = cli_scratch("recalpreset");
  const auto pos = d / "pos.csv";
  ASSERT_EQ(run_cli("simulate static --seed 2 --out " + pos.string()).exit_code, 0);
  const auto r = run_cli("recalibrate " + pos.string() + " --method nafsa --preset " +
                         scaled_truth(d, 1.0 / 645.0).string());
  EXPECT_EQ(r.exit_code, 4) << r.output;
  EXPECT_NE(r.output.find("the data imply K = 6"), std::string::npos) << r.output;
}

TEST(CliRecalibrate, SwarmHeldByItsBoxWarnsAndStrictFails) {
  // The paper's Table 1 box with a triad whose Kgz drifted by 2000 ppm: 13 x its +-155 ppm
  // box and 11 x the scale-factor bound of the data, so the data want it far outside the box.
  const auto d = cli_scratch("recalbox");
  const auto truth = scaled_truth(d, 1.0);
  scaled_truth(d, 1.0, 1.002, "now");
  const auto pos = d / "pos.csv";
  ASSERT_EQ(run_cli("simulate static --seed 3 --truth " + (d / "now.json").string() + " --out " +
                    pos.string())
                .exit_code,
            0);
  const std::string cmd = "recalibrate " + pos.string() + " --method nafsa --box paper --preset " +
                          truth.string() + " --max-cycles 1";
  const auto r = run_cli(cmd + " --json " + (d / "r.json").string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("warning: held by the search box"), std::string::npos) << r.output;
  const nlohmann::json j = read_json(d / "r.json");
  EXPECT_EQ(j["termination"], "held_by_box");
  EXPECT_FALSE(j["warnings"].empty());
  double held = 0.0;  // measured: wzo and Egxz end on their edges (Kgx, Kgy take up the drift)
  for (const auto& [name, f] : j["box"]["at_bound_fraction"].items()) held += f.get<double>();
  EXPECT_GE(held, 1.0);
  // ... and least squares on the same data is far better: said too.
  EXPECT_NE(r.output.find("worse than least squares"), std::string::npos) << r.output;
  EXPECT_EQ(run_cli(cmd + " --strict").exit_code, 3);
}

TEST(CliRecalibrate, RefusesSingleAttitudeAndDuplicatedData) {
  const std::string log = std::string(FOGCAL_SHARED_DIR) + "/data/psins/lasergyro.imu";
  if (!std::filesystem::exists(log)) GTEST_SKIP() << "no ../shared/data (the RLG log)";
  auto r = run_cli("recalibrate " + log);
  EXPECT_EQ(r.exit_code, 4);
  EXPECT_NE(r.output.find("undetermined"), std::string::npos) << r.output;
  // Eight attitudes, each three times.
  const auto d = cli_scratch("recaldup");
  {
    std::ofstream a(d / "att.csv");
    a << "roll_deg,pitch_deg,yaw_deg\n";
    for (int rep = 0; rep < 3; ++rep) {
      a << "0,0,0\n0,0,90\n180,0,0\n180,0,90\n0,90,0\n0,90,90\n0,-90,0\n0,-90,90\n";
    }
  }
  ASSERT_EQ(run_cli("simulate static --positions " + (d / "att.csv").string() + " --out " +
                    (d / "dup.csv").string())
                .exit_code,
            0);
  const auto out = d / "never.json";
  r = run_cli("recalibrate " + (d / "dup.csv").string() + " --json " + out.string());
  EXPECT_EQ(r.exit_code, 4) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out));
  r = run_cli("recalibrate " + (d / "dup.csv").string() + " --method warp");
  EXPECT_EQ(r.exit_code, 5);  // an unknown method is an option out of range
}

TEST(CliMcs, SmallStudyWritesTableAndJson) {
  const auto d = cli_scratch("mcs");
  const auto json = d / "mcs.json";
  const auto table = d / "table3.md";
  const auto r = run_cli("mcs --methods nafsa,lm --runs 4 --seed 3 --json " + json.string() +
                         " --table " + table.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json j = read_json(json);
  EXPECT_TRUE(j.contains("truth"));
  EXPECT_TRUE(j.contains("crlb"));
  for (const char* m : {"nafsa", "lm"}) {
    for (const char* k : {"parameters", "std", "rmse", "evaluations_per_run", "wall_s"}) {
      EXPECT_TRUE(j["methods"][m].contains(k)) << m << "." << k;
    }
  }
  EXPECT_TRUE(std::filesystem::exists(table));
  EXPECT_NE(run_cli("mcs --runs 0").exit_code, 0);
}

TEST(CliMcs, FlagsGivenBesideAScenarioWinOverTheFile) {
  const auto d = cli_scratch("mcs-scenario-flags");
  const auto scenario = d / "scenario.json";
  spit(scenario, R"({"indicator": "sigma", "box": "paper", "phases": "joint", "runs": 3,
                      "noise": {"sf_jitter_ppm": 3}})");
  const auto json = d / "mcs.json";
  auto r = run_cli("mcs --scenario " + scenario.string() +
                   " --methods lm --indicator rms --box prior --no-traces --json " + json.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  nlohmann::json j = read_json(json);
  EXPECT_EQ(j["indicator"], "rms");  // the flag, not the file's sigma
  EXPECT_EQ(j["box"], "prior");
  EXPECT_EQ(j["phases"], "joint");  // not given: the file's value
  EXPECT_EQ(j["runs"], 3);
  EXPECT_DOUBLE_EQ(j["scenario"]["noise"]["sf_jitter_ppm"].get<double>(), 3.0);  // the file's
  // A noise flag that is not --arw or --bias-instability replaces the file's noise too.
  const auto json2 = d / "mcs2.json";
  r = run_cli("mcs --scenario " + scenario.string() +
              " --methods lm --no-traces --bias-model gauss-markov --json " + json2.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  j = read_json(json2);
  EXPECT_EQ(j["scenario"]["noise"]["bias_model"], "gauss-markov");
  EXPECT_DOUBLE_EQ(j["scenario"]["noise"]["sf_jitter_ppm"].get<double>(), 10.0);  // default
  // A refused run (existing output, no --force) leaves no --plots folder behind.
  const auto plots = d / "new" / "plots";
  r = run_cli("mcs --scenario " + scenario.string() + " --methods lm --no-traces --json " +
              json.string() + " --plots " + plots.string());
  EXPECT_EQ(r.exit_code, 4) << r.output;
  EXPECT_FALSE(std::filesystem::exists(d / "new"));
}

}  // namespace
}  // namespace fogcal
