// `fogcal simulate trajectory` and `fogcal navigate` end to end: a short custom trajectory
// (static, accelerate, turn, stop at 50 Hz) simulated with known "now" coefficients and
// navigated with the true and with perturbed coefficients; bad inputs and options fail with an
// `error:` line and write nothing; the real PSINS ring-laser-gyro log aligns as documented.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../test_env.hpp"
#include "cli_test_util.hpp"

namespace fogcal {
namespace {

namespace fs = std::filesystem;
using testing::cli_scratch;
using testing::is_png;
using testing::run_cli;
using testing::slurp;
using testing::spit;

using testing::sanitized;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> v;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) v.push_back(line);
  return v;
}

std::string join_lines(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& l : v) s += l + "\n";
  return s;
}

// The paper's coefficients as the triad's "now" set, optionally with a bias offset (deg/h) on
// all three axes.
std::string coefficients_json(double bias_offset_dph) {
  return fmt::format(
      R"({{"Kgx":643.50373651,"Kgy":645.62852456,"Kgz":645.17583651,"wxo":{},"wyo":{},)"
      R"("wzo":{},"Egxy":0.00099183,"Egxz":0.00010717,"Egyx":-0.00037044,"Egyz":0.00014048,)"
      R"("Egzx":0.00010505,"Egzy":-0.00041586}})",
      0.01562779 + bias_offset_dph, 0.03213767 + bias_offset_dph, 0.02793626 + bias_offset_dph);
}

// 50 Hz: static (alignment), accelerate to 5 m/s, a 90 deg left turn, stop, stand still.
// Under ASan the static part is shorter.
struct Scenario {
  double static_s = 300.0;
  double align_s = 240.0;
  double rate_hz = 50.0;
  std::string segments_json() const {
    return fmt::format(
        R"({{"name": "cli", "lat_deg": 30.5, "lon_deg": 114.3, "h_m": 40, "yaw_deg": 30,)"
        R"( "rate_hz": {}, "segments": [)"
        R"({{"type": "static", "duration_s": {}}},)"
        R"({{"type": "accelerate", "duration_s": 20, "accel_mps2": 0.25}},)"
        R"({{"type": "turn", "duration_s": 60, "turn_rate_dps": 1.5}},)"
        R"({{"type": "accelerate", "duration_s": 20, "accel_mps2": -0.25}},)"
        R"({{"type": "static", "duration_s": 60}}]}})",
        rate_hz, static_s);
  }
  double duration_s() const { return static_s + 160.0; }
  std::size_t samples() const { return static_cast<std::size_t>(duration_s() * rate_hz + 0.5); }
};

Scenario scenario() {
  Scenario s;
  if (sanitized()) {
    s.static_s = 150.0;
    s.align_s = 120.0;
  }
  return s;
}

// Simulated once for the whole file: segments, coefficients, IMU CSV, truth and GNSS CSVs.
class CliNavigate : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = cli_scratch("navigate");
    spit(dir_ / "segments.json", scenario().segments_json());
    spit(dir_ / "now.json", coefficients_json(0.0));
    spit(dir_ / "biased.json", coefficients_json(0.1));
    sim_ = run_cli("simulate trajectory --segments " + path("segments.json") + " --coefficients " +
                   path("now.json") + " --seed 11 --out " + path("imu.csv") + " --truth " +
                   path("truth.csv") + " --gnss " + path("gnss.csv"));
    ideal_ = run_cli("simulate trajectory --no-noise --segments " + path("segments.json") +
                     " --coefficients " + path("now.json") + " --out " + path("ideal.csv") +
                     " --truth " + path("ideal_truth.csv"));
  }
  static void TearDownTestSuite() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  void SetUp() override {
    ASSERT_EQ(sim_.exit_code, 0) << sim_.output;
    ASSERT_EQ(ideal_.exit_code, 0) << ideal_.output;
  }

  static std::string path(const std::string& name) { return (dir_ / name).string(); }

  // A small valid IMU CSV: the simulated log's header lines and first `samples` rows.
  static std::vector<std::string> small_imu_lines(std::size_t samples) {
    std::vector<std::string> all = lines_of(slurp(dir_ / "imu.csv"));
    std::size_t header = 0;
    while (header < all.size() && all[header].rfind("t_s,", 0) != 0) ++header;
    all.resize(header + 1 + samples);
    return all;
  }

  inline static fs::path dir_;
  inline static testing::CliRun sim_;    // with sensor noise (seed 11)
  inline static testing::CliRun ideal_;  // --no-noise
};

TEST_F(CliNavigate, SimulateTrajectoryWritesImuTruthAndGnss) {
  const Scenario sc = scenario();
  const std::vector<std::string> imu = lines_of(slurp(path("imu.csv")));
  ASSERT_GT(imu.size(), 3u);
  EXPECT_EQ(imu[0].rfind("# fogcal-imu version=1 kind=rate gyro_unit=counts accel_unit=m/s^2 "
                         "dt_s=0.02 lat_deg=30.5 lon_deg=114.3 h_m=40",
                         0),
            0u)
      << imu[0];
  std::size_t header = 0;
  while (header < imu.size() && imu[header].rfind("t_s,", 0) != 0) ++header;
  ASSERT_LT(header, imu.size());
  EXPECT_EQ(imu[header], "t_s,gx,gy,gz,ax,ay,az");
  EXPECT_EQ(imu.size() - header - 1, sc.samples());
  EXPECT_EQ(imu[header + 1].rfind("0.02,", 0), 0u) << imu[header + 1];

  const std::vector<std::string> truth = lines_of(slurp(path("truth.csv")));
  ASSERT_FALSE(truth.empty());
  EXPECT_EQ(truth[0], "t_s,lat_deg,lon_deg,h_m,ve_mps,vn_mps,vu_mps,roll_deg,pitch_deg,yaw_deg");
  // Every 1 s from t = 0 to the end.
  EXPECT_EQ(truth.size(), 1u + static_cast<std::size_t>(sc.duration_s()) + 1u);
  const std::vector<std::string> gnss = lines_of(slurp(path("gnss.csv")));
  ASSERT_FALSE(gnss.empty());
  EXPECT_EQ(gnss[0], "t_s,lat_deg,lon_deg,h_m");
  EXPECT_GT(gnss.size(), static_cast<std::size_t>(sc.duration_s()));

  // Outputs exist: refused without --force, nothing changed.
  const std::string before = slurp(path("truth.csv"));
  const auto r = run_cli("simulate trajectory --segments " + path("segments.json") + " --out " +
                         path("imu2.csv") + " --truth " + path("truth.csv"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("error:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("truth.csv"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--force"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(path("imu2.csv")));
  EXPECT_EQ(slurp(path("truth.csv")), before);
}

TEST_F(CliNavigate, TrueCoefficientsNavigateCloseToTheTruthAndABiasDoesWorse) {
  const Scenario sc = scenario();
  const std::string common = "navigate " + path("imu.csv") + " --align static --align-s " +
                             fmt::format("{}", sc.align_s) + " --reference " + path("truth.csv");
  auto r = run_cli(common + " --coefficients " + path("now.json") + " --json " + path("true.json") +
                   " --out " + path("true_traj.csv") + " --plot " + path("true_err.png"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(slurp(path("true.json")));
  for (const char* key :
       {"alignment", "duration_s", "samples", "final_position_error_m", "max_position_error_m",
        "final_north_error_m", "final_east_error_m", "wall_s"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  for (const char* key : {"roll_deg", "pitch_deg", "yaw_deg", "lat_est_deg", "method"}) {
    EXPECT_TRUE(j["alignment"].contains(key)) << key;
  }
  EXPECT_EQ(j["alignment"]["method"].get<std::string>(), "static");
  // Level base attitude, yaw 30 deg; the latitude from the sensors near 30.5 deg.
  EXPECT_NEAR(j["alignment"]["roll_deg"].get<double>(), 0.0, 0.05);
  EXPECT_NEAR(j["alignment"]["pitch_deg"].get<double>(), 0.0, 0.05);
  EXPECT_NEAR(j["alignment"]["yaw_deg"].get<double>(), 30.0, 0.5);
  EXPECT_NEAR(j["alignment"]["lat_est_deg"].get<double>(), 30.5, 2.0);
  const std::size_t nav_samples = sc.samples() - static_cast<std::size_t>(sc.align_s * sc.rate_hz);
  EXPECT_EQ(j["samples"].get<std::size_t>(), nav_samples);
  EXPECT_NEAR(j["duration_s"].get<double>(), sc.duration_s() - sc.align_s, 0.05);
  EXPECT_EQ(j["error_reference"].get<std::string>(), path("truth.csv"));
  const double true_final = j["final_position_error_m"].get<double>();
  const double true_max = j["max_position_error_m"].get<double>();
  EXPECT_GE(true_max, true_final);
  EXPECT_LT(true_max, 10.0) << r.output;
  EXPECT_GE(j["wall_s"].get<double>(), 0.0);
  const double n = j["final_north_error_m"].get<double>();
  const double e = j["final_east_error_m"].get<double>();
  EXPECT_NEAR(std::hypot(n, e), true_final, 1e-3 * true_final + 1e-6);

  // Trajectory CSV in the reference layout, one row per second after alignment.
  const std::vector<std::string> traj = lines_of(slurp(path("true_traj.csv")));
  ASSERT_FALSE(traj.empty());
  EXPECT_EQ(traj[0], "t_s,lat_deg,lon_deg,h_m,ve_mps,vn_mps,vu_mps,roll_deg,pitch_deg,yaw_deg");
  EXPECT_NEAR(static_cast<double>(traj.size() - 1), sc.duration_s() - sc.align_s + 1.0, 1.5);
  // Error plot and, with a reference, the trajectory plot; each beside its CSV and script.
  EXPECT_TRUE(is_png(path("true_err.png")));
  EXPECT_TRUE(fs::exists(path("true_err.csv")));
  EXPECT_TRUE(fs::exists(path("true_err.gp")));
  EXPECT_TRUE(is_png(path("true_err_trajectory.png")));

  // Biased coefficients (+0.1 deg/h on every axis): clearly worse. The true set's few metres
  // come from the accelerometer biases and the gyro noise (Gauss-Markov bias, ARW).
  r = run_cli(common + " --coefficients " + path("biased.json") + " --json " +
              path("biased.json.out"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json b = nlohmann::json::parse(slurp(path("biased.json.out")));
  const double biased_max = b["max_position_error_m"].get<double>();
  EXPECT_GT(biased_max, 2.0 * true_max) << "true " << true_max << " biased " << biased_max;
  EXPECT_GT(biased_max, true_max + 5.0) << "true " << true_max << " biased " << biased_max;
  EXPECT_GT(b["final_position_error_m"].get<double>(), true_final);
}

// Several sets on one log (read once): every set reported with the linear model's prediction
// and its propagated uncertainty; --plot honours the extension asked for.
TEST_F(CliNavigate, SeveralSetsOnOneLogWithPredictionsAndSvgPlots) {
  const Scenario sc = scenario();
  const std::string common = "navigate " + path("imu.csv") + " --align static --align-s " +
                             fmt::format("{}", sc.align_s) + " --reference " + path("truth.csv");
  const auto r =
      run_cli(common + " --coefficients " + path("now.json") + "," + path("biased.json") +
              " --json " + path("multi.json") + " --plot " + path("multi.svg"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("2 coefficient set(s)"), std::string::npos) << r.output;
  const nlohmann::json j = nlohmann::json::parse(slurp(path("multi.json")));
  ASSERT_EQ(j["sets"].size(), 2u);
  EXPECT_EQ(j["sets"][0]["name"], "now");
  EXPECT_EQ(j["sets"][1]["name"], "biased");
  for (const auto& s : j["sets"]) {
    ASSERT_TRUE(s.contains("predicted_final_error_m")) << s.dump();
    EXPECT_TRUE(s["predicted_final_error_m"]["mean"].is_number());
    EXPECT_GE(s["predicted_final_error_m"]["std"].get<double>(), 0.0);
  }
  // The model is anchored at the first set's measured error, so the first set's prediction is
  // its own error; the biased set is predicted worse, as it measures.
  EXPECT_NEAR(j["sets"][0]["predicted_final_error_m"]["mean"].get<double>(),
              j["sets"][0]["final_position_error_m"].get<double>(), 1e-6);
  EXPECT_GT(j["sets"][1]["final_position_error_m"].get<double>(),
            j["sets"][0]["final_position_error_m"].get<double>());
  EXPECT_GT(j["sets"][1]["predicted_final_error_m"]["mean"].get<double>(),
            j["sets"][0]["predicted_final_error_m"]["mean"].get<double>());
  EXPECT_NE(r.output.find("linear model"), std::string::npos) << r.output;
  EXPECT_TRUE(j.contains("linear_model"));
  // The SVG asked for, not multi.svg.png; the trajectory figure beside it in the same format.
  EXPECT_NE(slurp(path("multi.svg")).find("<svg"), std::string::npos);
  EXPECT_FALSE(fs::exists(path("multi.svg.png")));
  EXPECT_NE(slurp(path("multi_trajectory.svg")).find("<svg"), std::string::npos);
  // Any other extension is refused before the log is read.
  const auto bad =
      run_cli(common + " --coefficients " + path("now.json") + " --plot " + path("multi_plot"));
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.output.find(".png or .svg"), std::string::npos) << bad.output;
  EXPECT_FALSE(fs::exists(path("multi_plot.png")));
}

TEST_F(CliNavigate, NoiseFreeLogNavigatesExactlyWithTheTrueCoefficients) {
  // Without sensor errors the true coefficients undo the FOG model exactly: centimetres, while
  // a 0.1 deg/h bias error shows up once the turn has moved it off the aligned heading.
  const Scenario sc = scenario();
  const std::string common = "navigate " + path("ideal.csv") + " --align static --align-s " +
                             fmt::format("{}", sc.align_s) + " --reference " +
                             path("ideal_truth.csv");
  auto r = run_cli(common + " --coefficients " + path("now.json") + " --json " +
                   path("ideal_true.json"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(slurp(path("ideal_true.json")));
  EXPECT_LT(j["max_position_error_m"].get<double>(), 0.1) << r.output;
  EXPECT_NEAR(j["alignment"]["yaw_deg"].get<double>(), 30.0, 1e-4);
  EXPECT_NEAR(j["alignment"]["roll_deg"].get<double>(), 0.0, 1e-4);
  EXPECT_NEAR(j["alignment"]["pitch_deg"].get<double>(), 0.0, 1e-4);
  r = run_cli(common + " --coefficients " + path("biased.json") + " --json " +
              path("ideal_biased.json"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json b = nlohmann::json::parse(slurp(path("ideal_biased.json")));
  EXPECT_GT(b["max_position_error_m"].get<double>(), 5.0) << r.output;
}

TEST_F(CliNavigate, StaticRunWithoutReferenceIsJudgedAgainstTheStart) {
  // The first minutes are static: --max-duration-s keeps the navigation inside them.
  const Scenario sc = scenario();
  const double align_s = sc.align_s / 2.0;
  const auto r = run_cli("navigate " + path("imu.csv") + " --coefficients " + path("now.json") +
                         fmt::format(" --align coarse --align-s {} --max-duration-s {}", align_s,
                                     sc.static_s - align_s) +
                         " --json " + path("static.json"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(slurp(path("static.json")));
  EXPECT_EQ(j["error_reference"].get<std::string>(), "start position");
  EXPECT_EQ(j["alignment"]["method"].get<std::string>(), "coarse");
  EXPECT_NEAR(j["duration_s"].get<double>(), sc.static_s - align_s, 0.05);
  EXPECT_LT(j["max_position_error_m"].get<double>(), 50.0);
}

// A failing command: non-zero exit, an `error:` line containing `expect`, no outputs.
// Command-line parse errors (CLI11: unknown choices, missing files for ExistingFile options)
// come as "--option: message" without the `error:` prefix (apps/fogcal/main.cpp returns
// app.exit(e)); for those `parse_error` only requires a line naming `expect`.
void expect_failure(const std::string& args, const std::string& expect,
                    const std::vector<fs::path>& outputs, bool parse_error = false) {
  const auto r = run_cli(args);
  EXPECT_NE(r.exit_code, 0) << args << "\n" << r.output;
  const std::size_t at = parse_error ? r.output.find(expect) : r.output.find("error:");
  ASSERT_NE(at, std::string::npos) << args << "\n" << r.output;
  const std::size_t bol = r.output.rfind('\n', at);
  const std::size_t from = bol == std::string::npos ? 0 : bol + 1;
  const std::string line = r.output.substr(from, r.output.find('\n', at) - from);
  EXPECT_NE(line.find(expect), std::string::npos) << args << "\n" << r.output;
  for (const auto& p : outputs) EXPECT_FALSE(fs::exists(p)) << p << " after " << args;
}

TEST_F(CliNavigate, BadImuFilesNameTheFileAndLine) {
  const fs::path out = dir_ / "bad_traj.csv";
  const fs::path json = dir_ / "bad.json";
  const std::string outputs = " --out " + out.string() + " --json " + json.string();
  const std::string coeffs = " --coefficients " + path("now.json");
  std::vector<std::string> base = small_imu_lines(200);
  std::size_t first_row = 0;  // index of the first sample row (line number first_row + 1)
  while (base[first_row].rfind("t_s,", 0) != 0) ++first_row;
  ++first_row;
  // The small log itself navigates.
  spit(dir_ / "small.csv", join_lines(base));
  {
    const auto r = run_cli("navigate " + path("small.csv") + coeffs +
                           " --align coarse --align-s 1 --json " + path("small.json"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }

  {  // Truncated: the last row cut in the middle, no final newline.
    std::vector<std::string> v = base;
    v.back() = v.back().substr(0, v.back().find(',', v.back().find(',') + 1));
    std::string text = join_lines(v);
    text.pop_back();
    spit(dir_ / "truncated.csv", text);
    expect_failure("navigate " + path("truncated.csv") + coeffs + outputs,
                   fmt::format("truncated.csv:{}", v.size()), {out, json});
  }
  {  // A NaN field.
    std::vector<std::string> v = base;
    const std::size_t k = first_row + 10;
    const std::size_t c = v[k].find(',', v[k].find(',') + 1);  // after gx
    v[k] = v[k].substr(0, c + 1) + "nan" + v[k].substr(v[k].find(',', c + 1));
    spit(dir_ / "nan.csv", join_lines(v));
    expect_failure("navigate " + path("nan.csv") + coeffs + outputs,
                   fmt::format("nan.csv:{}", k + 1), {out, json});
  }
  {  // Time going backwards: row k carries the time of row k - 2.
    std::vector<std::string> v = base;
    const std::size_t k = first_row + 20;
    const std::string t_prev2 = v[k - 2].substr(0, v[k - 2].find(','));
    v[k] = t_prev2 + v[k].substr(v[k].find(','));
    spit(dir_ / "backwards.csv", join_lines(v));
    expect_failure("navigate " + path("backwards.csv") + coeffs + outputs,
                   fmt::format("backwards.csv:{}", k + 1), {out, json});
  }
  {  // A repeated time stamp.
    std::vector<std::string> v = base;
    const std::size_t k = first_row + 30;
    v[k] = v[k - 1].substr(0, v[k - 1].find(',')) + v[k].substr(v[k].find(','));
    spit(dir_ / "repeated.csv", join_lines(v));
    expect_failure("navigate " + path("repeated.csv") + coeffs + outputs,
                   fmt::format("repeated.csv:{}", k + 1), {out, json});
  }
  {  // Raw gyro outputs without coefficients.
    expect_failure("navigate " + path("small.csv") + " --align coarse --align-s 1" + outputs,
                   "coefficients", {out, json});
  }
}

TEST_F(CliNavigate, AGapIsRefusedWithItsTimeUnlessBridged) {
  // 2 s (100 rows) missing in the middle of the turn.
  const Scenario sc = scenario();
  std::vector<std::string> v = lines_of(slurp(dir_ / "imu.csv"));
  std::size_t first_row = 0;
  while (v[first_row].rfind("t_s,", 0) != 0) ++first_row;
  const auto at = static_cast<std::ptrdiff_t>(first_row + 1 + (sc.static_s + 50.0) * sc.rate_hz);
  const std::string t_before =
      v[static_cast<std::size_t>(at) - 1].substr(0, v[static_cast<std::size_t>(at) - 1].find(','));
  v.erase(v.begin() + at, v.begin() + at + 100);
  spit(dir_ / "gap.csv", join_lines(v));
  const std::string common = "navigate " + path("gap.csv") + " --align static --align-s " +
                             fmt::format("{}", sc.align_s) + " --reference " + path("truth.csv") +
                             " --coefficients " + path("now.json") + " --no-prediction";
  const fs::path json = dir_ / "gap.json";
  expect_failure(common + " --json " + json.string(), "after t = " + t_before + " s", {json});
  const auto refused = run_cli(common);
  EXPECT_NE(refused.output.find("--on-gap bridge"), std::string::npos) << refused.output;
  // Bridged: integrated across, said so on stderr and in the JSON, close to the gap-free run.
  const auto r = run_cli(common + " --on-gap bridge --json " + json.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("warning: bridged 1 gap(s) in the log (100 missing sample(s)"),
            std::string::npos)
      << r.output;
  const nlohmann::json j = nlohmann::json::parse(slurp(json));
  EXPECT_EQ(j["gaps_bridged"]["count"], 1);
  EXPECT_EQ(j["gaps_bridged"]["missing_samples"], 100);
  EXPECT_EQ(j["warnings"].size(), 1u);
  const auto base = run_cli("navigate " + path("imu.csv") + " --align static --align-s " +
                            fmt::format("{}", sc.align_s) + " --reference " + path("truth.csv") +
                            " --coefficients " + path("now.json") + " --no-prediction --json " +
                            path("nogap.json"));
  ASSERT_EQ(base.exit_code, 0) << base.output;
  const nlohmann::json b = nlohmann::json::parse(slurp(path("nogap.json")));
  EXPECT_TRUE(b["warnings"].empty());
  const double d = std::abs(j["final_position_error_m"].get<double>() -
                            b["final_position_error_m"].get<double>());
  std::printf("bridged 2 s gap in the turn: final error %.3f m vs %.3f m gap-free\n",
              j["final_position_error_m"].get<double>(), b["final_position_error_m"].get<double>());
  EXPECT_LT(d, 1.0);
  // A larger --max-gap lets it through without asking.
  EXPECT_EQ(run_cli(common + " --max-gap 3").exit_code, 0);
}

TEST_F(CliNavigate, BadOptionsFailWithoutOutput) {
  const fs::path out = dir_ / "opt_traj.csv";
  const fs::path json = dir_ / "opt.json";
  const fs::path plot = dir_ / "opt.png";
  const std::string outputs =
      " --out " + out.string() + " --json " + json.string() + " --plot " + plot.string();
  const std::string head = "navigate " + path("imu.csv") + " --coefficients " + path("now.json");
  const std::vector<fs::path> files = {out, json, plot, dir_ / "opt.csv", dir_ / "opt.gp"};
  expect_failure(head + " --align-s -1" + outputs, "option '--align-s'", files);
  expect_failure(head + " --align-s 1e6" + outputs, "alignment window", files);
  expect_failure(head + " --align sideways" + outputs, "--align", files, true);
  expect_failure(head + " --output-interval-s 0" + outputs, "option '--output-interval-s'", files);
  expect_failure(head + " --max-duration-s -5" + outputs, "option '--max-duration-s'", files);
  expect_failure(head + " --position 95 114.3 40" + outputs, "option '--position'", files);
  expect_failure(head + " --position 95,114.3,40" + outputs, "option '--position'", files);
  expect_failure(head + " --format psins" + outputs, "imu.csv", files);
  expect_failure("navigate " + path("no_such.csv") + outputs, "no_such.csv", files, true);
  expect_failure(
      "navigate " + path("imu.csv") + " --coefficients " + path("no_such.json") + outputs,
      "no_such.json", files, true);
}

TEST_F(CliNavigate, ExistingOutputsAreNotOverwrittenWithoutForce) {
  const fs::path out = dir_ / "keep_traj.csv";
  const fs::path json = dir_ / "keep.json";
  spit(out, "keep me\n");
  const std::string args = "navigate " + path("imu.csv") + " --coefficients " + path("now.json") +
                           " --align coarse --align-s 10 --max-duration-s 10";
  expect_failure(args + " --out " + out.string() + " --json " + json.string(), "keep_traj.csv",
                 {json});
  EXPECT_EQ(slurp(out), "keep me\n");
  // The PNG of --plot counts as an output too.
  const fs::path png = dir_ / "keep_plot.png";
  spit(png, "not a png");
  expect_failure(args + " --json " + json.string() + " --plot " + png.string(), "keep_plot.png",
                 {json, dir_ / "keep_plot.csv"});
  EXPECT_EQ(slurp(png), "not a png");
  // With --force all of them are written.
  const auto r = run_cli(args + " --force --out " + out.string() + " --json " + json.string() +
                         " --plot " + png.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(is_png(png));
  EXPECT_TRUE(fs::exists(json));
  EXPECT_EQ(slurp(out).rfind("t_s,lat_deg,lon_deg,h_m", 0), 0u);
}

// cmd_navigate.cpp checks only <stem>.png before navigating, while write_figure also writes
// <stem>.csv and <stem>.gp (and <stem>_trajectory.* with --reference): an existing <stem>.csv
// fails the command after --out and --json were written. Enable once the CLI checks every
// figure file up front.
TEST_F(CliNavigate, ExistingPlotCsvFailsBeforeAnyOutput) {
  const fs::path out = dir_ / "plotcsv_traj.csv";
  const fs::path json = dir_ / "plotcsv.json";
  spit(dir_ / "plotcsv.csv", "keep me\n");
  expect_failure("navigate " + path("imu.csv") + " --coefficients " + path("now.json") +
                     " --align coarse --align-s 10 --max-duration-s 10 --out " + out.string() +
                     " --json " + json.string() + " --plot " + path("plotcsv.png"),
                 "plotcsv.csv", {out, json, dir_ / "plotcsv.png"});
}

// nav::position_errors (src/nav/metrics.cpp) skips navigation points outside the reference's
// time span, and when none is inside (a reference in another time base) the summary reports
// 0 m errors with exit 0. Enable once such a reference is refused.
TEST_F(CliNavigate, ReferenceOutsideTheLogTimeIsRefused) {
  std::vector<std::string> v = lines_of(slurp(path("truth.csv")));
  for (std::size_t k = 1; k < v.size(); ++k) {
    const std::size_t c = v[k].find(',');
    v[k] = fmt::format("{}", std::stod(v[k].substr(0, c)) + 1e5) + v[k].substr(c);
  }
  spit(dir_ / "shifted.csv", join_lines(v));
  const fs::path json = dir_ / "shifted.json";
  expect_failure("navigate " + path("imu.csv") + " --coefficients " + path("biased.json") +
                     fmt::format(" --align-s {}", scenario().align_s) + " --reference " +
                     path("shifted.csv") + " --json " + json.string(),
                 "shifted.csv", {json});
}

TEST(CliNavigateIncrements, FrdTextNavigatesWithAGivenPosition) {
  // A level, static IMU heading North at 45.7 N, h = 0, 100 Hz, as FRD increments: Earth rate
  // about Forward and Down, the specific force up (normal gravity, Somigliana).
  const auto d = cli_scratch("navigate_frd");
  const double lat = 45.7 * 3.14159265358979323846 / 180.0;
  const double w_ie = 7.292115e-5;
  const double e2 = 6.69437999014e-3;
  const double s2 = std::sin(lat) * std::sin(lat);
  const double g = 9.7803253359 * (1.0 + 0.00193185265241 * s2) / std::sqrt(1.0 - e2 * s2);
  const double T = 0.01;
  const int n = sanitized() ? 3000 : 6000;
  std::string text = "% t dtheta(F,R,D) dv(F,R,D)\n";
  for (int k = 1; k <= n; ++k) {
    text += fmt::format("{:.2f} {:.17g} 0 {:.17g}, 0, 0, {:.17g}\n", k * T,
                        w_ie * std::cos(lat) * T, -w_ie * std::sin(lat) * T, -g * T);
  }
  spit(d / "static.txt", text);
  const fs::path json = d / "frd.json";
  const auto r =
      run_cli("navigate " + (d / "static.txt").string() +
              " --align coarse --align-s 20 --position 45.7 126.6 0 --json " + json.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(slurp(json));
  EXPECT_NEAR(j["alignment"]["roll_deg"].get<double>(), 0.0, 1e-6);
  EXPECT_NEAR(j["alignment"]["pitch_deg"].get<double>(), 0.0, 1e-6);
  EXPECT_NEAR(j["alignment"]["yaw_deg"].get<double>(), 0.0, 1e-4);
  EXPECT_NEAR(j["alignment"]["lat_est_deg"].get<double>(), 45.7, 1e-4);
  EXPECT_EQ(j["samples"].get<std::size_t>(), static_cast<std::size_t>(n - 2000));
  EXPECT_LT(j["max_position_error_m"].get<double>(), 0.05);
  // Without a position (the text has no header) the run is refused.
  const fs::path json2 = d / "frd2.json";
  expect_failure("navigate " + (d / "static.txt").string() + " --align coarse --align-s 20" +
                     " --json " + json2.string(),
                 "initial_position", {json2});
  fs::remove_all(d);
}

TEST(CliNavigatePsins, RealLaserGyroLogAlignsStatically) {
  const auto d = cli_scratch("navigate_psins");
  const fs::path json = d / "rlg.json";
  const std::string log = std::string(FOGCAL_SHARED_DIR) + "/data/psins/lasergyro.imu";
  if (!fs::exists(log)) GTEST_SKIP() << "no " << log << " (../shared/data)";
  std::string args = "navigate " + log + " --align static --json " + json.string();
  if (sanitized()) args += " --max-duration-s 300";
  const auto r = run_cli(args);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(slurp(json));
  EXPECT_EQ(j["alignment"]["method"].get<std::string>(), "static");
  EXPECT_NEAR(j["alignment"]["pitch_deg"].get<double>(), 0.9, 0.3);
  EXPECT_NEAR(j["alignment"]["roll_deg"].get<double>(), 0.4, 0.3);
  EXPECT_NEAR(j["alignment"]["yaw_deg"].get<double>(), -89.0, 2.5);
  EXPECT_EQ(j["error_reference"].get<std::string>(), "start position");
  EXPECT_GT(j["samples"].get<std::size_t>(), 0u);
  fs::remove_all(d);
}

}  // namespace
}  // namespace fogcal
