// `fogcal allan` end to end: simulated logs of known noise, bad inputs, the real RLG log.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_test_util.hpp"
#include "fogcal/core/seed.hpp"
#include "fogcal/io/imu_csv.hpp"
#include "fogcal/io/samples_csv.hpp"
#include "fogcal/model/coefficients.hpp"
#include "fogcal/noise/datasheet.hpp"
#include "fogcal/noise/noise_generator.hpp"
#include "fogcal/noise/noise_model_file.hpp"

namespace fogcal {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::cli_scratch;
using testing::read_json;
using testing::run_cli;
using testing::slurp;

// The simulated sensor: ARW 0.05 deg/sqrt(h) and B 1.5 deg/h on every gyro (they cross near
// 9 s, so 655 s at 100 Hz show both slopes); accelerometers VRW 50 ug/sqrt(Hz), B 20 ug.
constexpr double kArw = 0.05, kB = 1.5, kVrw = 50.0, kBa = 20.0;
constexpr double kDt = 0.01;
constexpr std::size_t kSamples = 1u << 16;

std::vector<double> noise_series(bool gyro, std::size_t n, std::uint64_t seed) {
  noise::NoiseTerms t;
  t.white = gyro ? noise::datasheet::white_from_arw_deg_rth(kArw)
                 : noise::datasheet::white_from_vrw_ug_rthz(kVrw);
  t.flicker = gyro ? kB : noise::datasheet::accel_from_ug(kBa);
  return noise::NoiseGenerator(t, kDt, seed).generate(n);
}

// An IMU CSV of rates in deg/h and m/s^2; `tilt` adds dph to gx over [tilt_from_s, +30 s).
RawImuLog simulated_log(std::size_t n, std::uint64_t seed, double tilt_dph = 0.0,
                        double tilt_from_s = 0.0) {
  RawImuLog log;
  log.source = "sim";
  log.kind = ImuKind::rate;
  log.gyro_unit = GyroUnit::dph;
  log.accel_unit = AccelUnit::mps2;
  log.dt_s = kDt;
  log.t_s.resize(n);
  log.gyro.resize(3, static_cast<Eigen::Index>(n));
  log.accel.resize(3, static_cast<Eigen::Index>(n));
  const double earth[3] = {0.0, 12.4, 8.5}, g[3] = {0.0, 0.0, 9.8};
  for (int a = 0; a < 6; ++a) {
    const auto y = noise_series(a < 3, n, derive_seed(seed, static_cast<std::uint64_t>(a)));
    for (std::size_t k = 0; k < n; ++k) {
      const auto c = static_cast<Eigen::Index>(k);
      if (a < 3) {
        log.gyro(a, c) = earth[a] + y[k];
      } else {
        log.accel(a - 3, c) = g[a - 3] + y[k];
      }
    }
  }
  for (std::size_t k = 0; k < n; ++k) {
    log.t_s[k] = kDt * static_cast<double>(k + 1);
    const double t0 = log.t_s[k] - kDt;
    if (tilt_dph != 0.0 && t0 >= tilt_from_s && t0 < tilt_from_s + 30.0) {
      log.gyro(0, static_cast<Eigen::Index>(k)) += tilt_dph;
    }
  }
  return log;
}

int error_lines(const std::string& out) {
  int n = 0;
  std::size_t p = 0;
  while (p < out.size()) {
    const std::size_t e = std::min(out.find('\n', p), out.size());
    if (out.compare(p, 6, "error:") == 0) ++n;
    p = e + 1;
  }
  return n;
}

// Files in d other than the inputs given.
std::vector<std::string> outputs_in(const fs::path& d, const std::vector<std::string>& inputs) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(d)) {
    const std::string name = e.path().filename().string();
    if (std::find(inputs.begin(), inputs.end(), name) == inputs.end()) out.push_back(name);
  }
  return out;
}

class CliAllan : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(cli_scratch("allan"));
    write_imu_csv(*dir_ / "static.csv", simulated_log(kSamples, 21), true);
    const auto out = *dir_ / "out";
    fs::create_directories(out);
    run_ = new testing::CliRun(
        run_cli("allan " + (*dir_ / "static.csv").string() + " --bootstrap 20 --seed 3 --json " +
                (out / "a.json").string() + " --csv " + (out / "a.csv").string() + " --plot " +
                (out / "plot.svg").string()));
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
    delete run_;
  }
  static fs::path* dir_;
  static testing::CliRun* run_;
};
fs::path* CliAllan::dir_ = nullptr;
testing::CliRun* CliAllan::run_ = nullptr;

TEST_F(CliAllan, GivesBackTheSimulatedArwAndBiasInstability) {
  ASSERT_EQ(run_->exit_code, 0) << run_->output;
  const json j = read_json(*dir_ / "out" / "a.json");
  // The fit states value +- std (bootstrap); the +-2 std interval covers the truth in ~95 % of
  // logs, so with 9 figures per run the test asks +-3 std (a broken fit or unit is off by far
  // more) and a std that makes the interval informative.
  for (const char* a : {"gx", "gy", "gz"}) {
    const json& f = j["axes"][a]["fit"];
    const double n = f["arw_deg_rth"], n_sd = f["arw_deg_rth_std"];
    const double b = f["bias_instability_dph"], b_sd = f["bias_instability_dph_std"];
    EXPECT_LE(std::abs(n - kArw), 3.0 * n_sd) << a << " N " << n << " +- " << n_sd;
    EXPECT_LE(std::abs(b - kB), 3.0 * b_sd) << a << " B " << b << " +- " << b_sd;
    EXPECT_LT(n_sd, 0.1 * kArw) << a;
    EXPECT_LT(b_sd, 0.3 * kB) << a;
    std::printf("%s: N %.5f +- %.5f deg/sqrt(h) (truth %.3f), B %.4f +- %.4f deg/h (truth %.2f)\n",
                a, n, n_sd, kArw, b, b_sd, kB);
  }
  for (const char* a : {"ax", "ay", "az"}) {
    const json& f = j["axes"][a]["fit"];
    const double n = f["vrw_ug_rthz"], n_sd = f["vrw_ug_rthz_std"];
    EXPECT_LE(std::abs(n - kVrw), 3.0 * n_sd) << a << " VRW " << n << " +- " << n_sd;
    EXPECT_LT(n_sd, 0.1 * kVrw) << a;
    std::printf("%s: VRW %.3f +- %.3f ug/sqrt(Hz) (truth %.0f)\n", a, n, n_sd, kVrw);
  }
  // Text: one line per axis with N, B in datasheet units and what the slopes say.
  const std::string& out = run_->output;
  EXPECT_NE(out.find("static: no window"), std::string::npos) << out;
  EXPECT_NE(out.find("gx:  N = "), std::string::npos) << out;
  EXPECT_NE(out.find("deg/√h [slope −1/2: angle random walk"), std::string::npos) << out;
  EXPECT_NE(out.find("deg/h [slope 0: bias instability"), std::string::npos) << out;
  EXPECT_NE(out.find("az:  N = "), std::string::npos) << out;
}

TEST_F(CliAllan, WritesEveryKeyACsvAndAnSvgPlot) {
  ASSERT_EQ(run_->exit_code, 0) << run_->output;
  const fs::path out = *dir_ / "out";
  const json j = read_json(out / "a.json");
  for (const char* k : {"input", "samples", "dt_s", "duration_s", "unit", "confidence",
                        "edf_formula", "axes", "noise_model"}) {
    EXPECT_TRUE(j.contains(k)) << k;
  }
  EXPECT_EQ(j["samples"], kSamples);
  EXPECT_DOUBLE_EQ(j["dt_s"].get<double>(), kDt);
  EXPECT_NEAR(j["duration_s"].get<double>(), kSamples * kDt, 1e-6);
  for (const char* a : {"gx", "gy", "gz", "ax", "ay", "az"}) {
    const json& x = j["axes"][a];
    for (const char* k : {"tau_s", "adev", "ci_low", "ci_high", "fit"}) {
      EXPECT_TRUE(x.contains(k)) << a << " " << k;
    }
    const bool gyro = a[0] == 'g';
    for (const char* k :
         gyro ? std::vector<const char*>{"arw_deg_rth", "bias_instability_dph", "rrw_dph_rth",
                                         "quantisation", "rate_ramp"}
              : std::vector<const char*>{"vrw_ug_rthz", "bias_instability_ug", "rrw_ug_rts",
                                         "quantisation", "rate_ramp"}) {
      EXPECT_TRUE(x["fit"].contains(k)) << a << " " << k;
      EXPECT_TRUE(x["fit"].contains(std::string(k) + "_std")) << a << " " << k;
    }
    for (const char* k : {"dropped", "read_offs", "slope_readings"}) {
      EXPECT_TRUE(x["fit"].contains(k)) << a << " " << k;
    }
  }
  // The report is a --noise model file (what plan/simulate/recalibrate/mcs read).
  const noise::ImuNoiseModel m = noise::read_noise_model(out / "a.json");
  EXPECT_NEAR(m.gyro[1].white, 60.0 * j["axes"]["gy"]["fit"]["arw_deg_rth"].get<double>(), 1e-12);
  EXPECT_NEAR(m.gyro[2].flicker, j["axes"]["gz"]["fit"]["bias_instability_dph"].get<double>(),
              1e-12);
  ASSERT_TRUE(m.accel.has_value());
  // CSV rows per tau per axis.
  const std::string csv = slurp(out / "a.csv");
  EXPECT_EQ(csv.rfind("axis,tau_s,adev,ci_low,ci_high,edf\n", 0), 0u);
  std::size_t rows = 0;
  for (const auto& [axis, x] : j["axes"].items()) rows += x["tau_s"].size();
  EXPECT_EQ(static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')), rows + 1);
  // The plot: the image asked for, with its data and script beside it.
  EXPECT_TRUE(fs::exists(out / "plot.svg"));
  EXPECT_FALSE(fs::exists(out / "plot.svg.png"));
  EXPECT_TRUE(fs::exists(out / "plot.csv"));
  EXPECT_NE(slurp(out / "plot.gp").find("set multiplot layout 2,1"), std::string::npos);
  EXPECT_NE(slurp(out / "plot.svg").find("<svg"), std::string::npos);
}

TEST(CliAllanUnits, RawCountsNeedCoefficients) {
  const auto d = cli_scratch("allan_counts");
  // Samples CSV of raw outputs N = K w with K = 10 per deg/h (no accelerometer).
  const std::size_t n = 1u << 15;
  SampleLog s;
  s.t_s.resize(n);
  s.N.resize(static_cast<Eigen::Index>(n), 3);
  for (int a = 0; a < 3; ++a) {
    const auto y = noise_series(true, n, derive_seed(31, static_cast<std::uint64_t>(a)));
    for (std::size_t k = 0; k < n; ++k) s.N(static_cast<Eigen::Index>(k), a) = 10.0 * (8.0 + y[k]);
  }
  for (std::size_t k = 0; k < n; ++k) s.t_s[k] = kDt * static_cast<double>(k + 1);
  write_samples_csv(d / "samples.csv", s, true);
  write_coefficients(d / "k10.json", Coefficients::ideal(10.0), true);

  auto r = run_cli("allan " + (d / "samples.csv").string() + " --bootstrap 10 --json " +
                   (d / "raw.json").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("samples-csv; gyro output units -> output units"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("note: gyro outputs are raw counts and no --coefficients"),
            std::string::npos)
      << r.output;
  json j = read_json(d / "raw.json");
  EXPECT_EQ(j["unit"]["gyro"], "output units");
  EXPECT_TRUE(j["axes"]["gx"]["fit"].contains("arw_u_rth"));
  EXPECT_FALSE(j.contains("noise_model"));
  EXPECT_THROW(noise::read_noise_model(d / "raw.json"), InputError);
  // In output units N is K times the deg/h figure.
  EXPECT_NEAR(j["axes"]["gx"]["fit"]["arw_u_rth"].get<double>() / (10.0 * kArw), 1.0, 0.15);

  r = run_cli("allan " + (d / "samples.csv").string() + " --bootstrap 10 --coefficients " +
              (d / "k10.json").string() + " --json " + (d / "dph.json").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  j = read_json(d / "dph.json");
  EXPECT_EQ(j["unit"]["gyro"], "deg/h");
  for (const char* a : {"gx", "gy", "gz"}) {
    const json& f = j["axes"][a]["fit"];
    EXPECT_LE(std::abs(f["arw_deg_rth"].get<double>() - kArw),
              3.0 * f["arw_deg_rth_std"].get<double>())
        << f.dump();
  }
  EXPECT_NO_THROW(noise::read_noise_model(d / "dph.json"));
  fs::remove_all(d);
}

TEST(CliAllanRefusals, MovingLogNamesTheTimeAndWritesNothing) {
  const auto d = cli_scratch("allan_moving");
  write_imu_csv(d / "moving.csv", simulated_log(kSamples, 22, 30.0, 400.0), true);
  const auto r = run_cli("allan " + (d / "moving.csv").string() + " --json " +
                         (d / "a.json").string() + " --plot " + (d / "a.png").string());
  EXPECT_EQ(r.exit_code, 4) << r.output;
  EXPECT_EQ(error_lines(r.output), 1) << r.output;
  EXPECT_NE(r.output.find("the log is not static: it moves at t = 400 s"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("[400, 430] s (gx;"), std::string::npos) << r.output;
  EXPECT_EQ(outputs_in(d, {"moving.csv"}), std::vector<std::string>{});
  fs::remove_all(d);
}

TEST(CliAllanRefusals, BadInputsFailWithOneErrorLineAndWriteNothing) {
  const auto d = cli_scratch("allan_bad");
  write_imu_csv(d / "short.csv", simulated_log(50, 23), true);
  {
    std::ofstream nan(d / "nan.csv");
    nan << "t,Ngx,Ngy,Ngz\n";
    for (int k = 1; k <= 500; ++k) {
      nan << 0.01 * k << "," << (k == 120 ? "nan" : "1.5") << ",2,3\n";
    }
    std::ofstream gap(d / "gap.csv");
    gap << "t,Ngx,Ngy,Ngz\n";
    for (int k = 1; k <= 500; ++k) {
      if (k != 300) gap << 0.01 * k << "," << (k % 7) << ",2,3\n";
    }
  }
  write_imu_csv(d / "ok.csv", simulated_log(2000, 24), true);
  {
    std::ofstream keep(d / "exists.json");
    keep << "keep";
  }
  const std::vector<std::string> inputs = {"short.csv", "nan.csv", "gap.csv", "ok.csv",
                                           "exists.json"};
  const std::string out = " --json " + (d / "out.json").string();
  struct Case {
    std::string args, expect;
  };
  const std::vector<Case> cases = {
      {(d / "short.csv").string() + out, "50 samples (0.5 s) are too short"},
      {(d / "nan.csv").string() + out, "nan.csv:121:"},
      {(d / "gap.csv").string() + out, "sample 300 (t = 3.01 s): time step 0.02 s"},
      {(d / "ok.csv").string() + " --format warp" + out, "warp"},
      {(d / "ok.csv").string() + " --json " + (d / "exists.json").string(), "exists.json"},
      {(d / "ok.csv").string() + " --plot " + (d / "p.pdf").string(), "must end in .png or .svg"},
      {(d / "ok.csv").string() + " --axes gx,qq" + out, "qq"},
      {(d / "ok.csv").string() + " --start 100 --end 200" + out, "no samples in the time window"},
  };
  for (const Case& c : cases) {
    const auto r = run_cli("allan " + c.args);
    EXPECT_NE(r.exit_code, 0) << c.args << "\n" << r.output;
    EXPECT_EQ(error_lines(r.output), 1) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.expect), std::string::npos) << c.args << "\n" << r.output;
    EXPECT_EQ(outputs_in(d, inputs), std::vector<std::string>{}) << c.args;
  }
  EXPECT_EQ(slurp(d / "exists.json"), "keep");
  fs::remove_all(d);
}

// The real RLG log (PSINS toolbox, Gongmin Yan, NWPU; BSD 2-clause).
TEST(CliAllanRlg, RealLogIsNotStaticAndItsQuietPartHidesNAndB) {
  const std::string log = std::string(FOGCAL_SHARED_DIR) + "/data/psins/lasergyro.imu";
  if (!fs::exists(log)) GTEST_SKIP() << "no " << log << " (../shared is absent)";
  const auto d = cli_scratch("allan_rlg");
  // Whole log: disturbances of tens of deg/h from the first window on -> refused.
  auto r = run_cli("allan " + log + " --json " + (d / "all.json").string());
  EXPECT_EQ(r.exit_code, 4) << r.output;
  EXPECT_NE(r.output.find("the log is not static: it moves at t = 0 s"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(d / "all.json"));
  // The longest quiet stretch the check accepts (1190-1520 s). Fitted whole, the 0.15 s
  // vibration hump (no power law) catches the fit at a degenerate solution: reported as such,
  // and no noise model is written.
  const std::string quiet = "allan " + log + " --start 1190 --end 1520 --bootstrap 10 ";
  r = run_cli(quiet + "--axes gx,gy,gz --json " + (d / "whole.json").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("gz:"), std::string::npos);
  EXPECT_NE(r.output.find("NOT A FIT OF THIS CURVE"), std::string::npos) << r.output;
  json j = read_json(d / "whole.json");
  EXPECT_FALSE(j["axes"]["gz"]["fit"]["consistent"].get<bool>());
  EXPECT_FALSE(j.contains("noise_model"));
  EXPECT_NE(j["noise_model_note"].get<std::string>().find("does not describe"), std::string::npos);
  // Fitted above the hump: the gyro curves fall like 1/tau (white angle noise of a few arcsec,
  // far above the 0.1" count) up to the longest tau, so the vertical gyro's N and B are below
  // what the log can show: upper bounds only.
  r = run_cli(quiet + "--axes gz --fit-tau-min 0.5 --json " + (d / "quiet.json").string() +
              " --plot " + (d / "quiet.png").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(d / "quiet.png"));
  j = read_json(d / "quiet.json");
  EXPECT_EQ(j["samples"], 33000);
  const json& gz = j["axes"]["gz"];
  const json& f = gz["fit"];
  EXPECT_TRUE(f["consistent"].get<bool>()) << f.dump();
  EXPECT_GT(f["quantisation"].get<double>(), 1.0) << f.dump();  // arcsec
  EXPECT_EQ(f["arw_deg_rth"].get<double>(), 0.0) << f.dump();   // dropped: not seen
  EXPECT_EQ(f["bias_instability_dph"].get<double>(), 0.0) << f.dump();
  const double tau_max = gz["tau_s"].back(), sigma_end = gz["adev"].back();
  EXPECT_GT(tau_max, 100.0);
  EXPECT_LT(sigma_end * std::sqrt(tau_max) / 60.0, 0.03);                // N bound, deg/sqrt(h)
  EXPECT_LT(f["read_offs"]["bias_instability_dph"].get<double>(), 0.2);  // B bound, deg/h
  fs::remove_all(d);
}

}  // namespace
}  // namespace fogcal
