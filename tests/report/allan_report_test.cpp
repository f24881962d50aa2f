// The Allan report: static check, JSON keys and the noise model inside it, CSV, figure spec.
#include "fogcal/report/allan_report.hpp"

#include <cmath>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "fogcal/core/error.hpp"
#include "fogcal/core/seed.hpp"
#include "fogcal/noise/datasheet.hpp"
#include "fogcal/noise/noise_generator.hpp"

namespace fogcal::report {
namespace {

using nlohmann::json;

// Truth of the simulated sensor: ARW 0.05 deg/sqrt(h), B 1.5 deg/h (white and flicker cross at
// ~9 s, so a 655 s log sees both); accelerometer VRW 50 ug/sqrt(Hz), B 20 ug.
constexpr double kArw = 0.05, kB = 1.5, kVrw = 50.0, kBa = 20.0;

AllanInput simulated(std::size_t n, bool accel, std::uint64_t seed) {
  AllanInput in;
  in.source = "simulated";
  in.format = "memory";
  in.samples = n;
  in.dt_s = 0.01;
  in.duration_s = static_cast<double>(n) * in.dt_s;
  in.raw_gyro_unit = "deg/h";
  in.has_accel = accel;
  for (int a = 0; a < kAllanAxes; ++a) {
    const bool gyro = a < 3;
    if (!gyro && !accel) continue;
    noise::NoiseTerms t;
    t.white = gyro ? noise::datasheet::white_from_arw_deg_rth(kArw)
                   : noise::datasheet::white_from_vrw_ug_rthz(kVrw);
    t.flicker = gyro ? kB : noise::datasheet::accel_from_ug(kBa);
    noise::NoiseGenerator g(t, in.dt_s, derive_seed(seed, static_cast<std::uint64_t>(a)));
    auto y = g.generate(n);
    const double offset = gyro ? 8.0 : (a == 5 ? 9.8 : 0.01);  // Earth rate, gravity
    for (double& v : y) v += offset;
    in.rate[static_cast<std::size_t>(a)] = std::move(y);
    in.analysed[static_cast<std::size_t>(a)] = true;
  }
  return in;
}

AllanReportOptions quick() {
  AllanReportOptions o;
  o.fit.bootstrap_replicates = 10;
  o.fit.seed = 7;
  return o;
}

json plain(const nlohmann::ordered_json& j) {
  return json::parse(j.dump());
}

TEST(AllanReport, JsonHasTheIssueKeysAndIsANoiseModel) {
  const AllanReport r = analyse_allan(simulated(1u << 16, true, 3), quick());
  const json j = plain(allan_json(r));
  for (const char* k : {"input", "samples", "dt_s", "duration_s", "unit", "confidence",
                        "edf_formula", "static_check", "axes", "noise_model"}) {
    EXPECT_TRUE(j.contains(k)) << k;
  }
  EXPECT_EQ(j["samples"], 1u << 16);
  EXPECT_EQ(j["unit"]["gyro"], "deg/h");
  EXPECT_NE(j["edf_formula"].get<std::string>().find("SP 1065 Table 5"), std::string::npos);
  for (const char* a : {"gx", "gy", "gz", "ax", "ay", "az"}) {
    ASSERT_TRUE(j["axes"].contains(a)) << a;
    const json& x = j["axes"][a];
    const std::size_t n = x["tau_s"].size();
    EXPECT_GT(n, 20u);
    for (const char* arr : {"adev", "ci_low", "ci_high", "edf"}) EXPECT_EQ(x[arr].size(), n) << arr;
    EXPECT_EQ(x["fit"]["model_adev"].size(), n);
    for (std::size_t i = 0; i < n; ++i) {
      EXPECT_LE(x["ci_low"][i].get<double>(), x["adev"][i].get<double>());
      EXPECT_GE(x["ci_high"][i].get<double>(), x["adev"][i].get<double>());
    }
    const bool gyro = a[0] == 'g';
    const std::vector<std::string> keys =
        gyro ? std::vector<std::string>{"arw_deg_rth", "bias_instability_dph", "rrw_dph_rth",
                                        "quantisation", "rate_ramp"}
             : std::vector<std::string>{"vrw_ug_rthz", "bias_instability_ug", "rrw_ug_rts",
                                        "quantisation", "rate_ramp"};
    for (const std::string& k : keys) {
      EXPECT_TRUE(x["fit"][k].is_number()) << a << " " << k;
      EXPECT_TRUE(x["fit"][k + "_std"].is_number()) << a << " " << k;
    }
    for (const char* k : {"terms", "dropped", "read_offs", "slope_readings", "consistent"}) {
      EXPECT_TRUE(x["fit"].contains(k)) << a << " " << k;
    }
    EXPECT_TRUE(x["fit"]["consistent"].get<bool>()) << x["fit"].dump();
  }
  // The report is a noise model file: the embedded model is the fit, in datasheet units.
  const noise::ImuNoiseModel m = noise::noise_model_from_json(j, "report.json");
  for (std::size_t a = 0; a < 3; ++a) {
    const AllanAxisReport& x = r.axes[a];
    EXPECT_DOUBLE_EQ(m.gyro[a].white, x.fit.terms.white);
    EXPECT_DOUBLE_EQ(m.gyro[a].flicker, x.fit.terms.flicker);
    EXPECT_NEAR(j["axes"][std::string(to_string(x.axis))]["fit"]["arw_deg_rth"].get<double>() * 60,
                m.gyro[a].white, 1e-12);
  }
  ASSERT_TRUE(m.accel.has_value());
  EXPECT_NEAR(j["axes"]["ax"]["fit"]["vrw_ug_rthz"].get<double>() * noise::datasheet::kMicroG,
              (*m.accel)[0].white, 1e-15);
}

TEST(AllanReport, FitRecoversTheTruthInDatasheetUnits) {
  const AllanReport r = analyse_allan(simulated(1u << 16, true, 5), quick());
  const json j = plain(allan_json(r));
  for (const char* a : {"gx", "gy", "gz"}) {
    const json& f = j["axes"][a]["fit"];
    EXPECT_NEAR(f["arw_deg_rth"].get<double>(), kArw, 0.1 * kArw) << f.dump();
    EXPECT_NEAR(f["bias_instability_dph"].get<double>(), kB, 0.3 * kB) << f.dump();
  }
  for (const char* a : {"ax", "ay", "az"}) {
    const json& f = j["axes"][a]["fit"];
    EXPECT_NEAR(f["vrw_ug_rthz"].get<double>(), kVrw, 0.1 * kVrw) << f.dump();
    EXPECT_NEAR(f["bias_instability_ug"].get<double>(), kBa, 0.3 * kBa) << f.dump();
  }
  // One text line per axis, in datasheet units, with what the slopes say.
  const std::string text = allan_text(r);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 6);
  EXPECT_NE(text.find("gx:  N = "), std::string::npos) << text;
  EXPECT_NE(text.find("deg/√h [slope −1/2: angle random walk"), std::string::npos) << text;
  EXPECT_NE(text.find("µg/√Hz [slope −1/2: velocity random walk"), std::string::npos) << text;
}

TEST(AllanReport, OutputUnitsAndPartialAxesGiveNoNoiseModel) {
  AllanInput in = simulated(1u << 14, false, 9);
  in.gyro_dph = false;
  const AllanReport r = analyse_allan(std::move(in), quick());
  const json j = plain(allan_json(r));
  EXPECT_EQ(j["unit"]["gyro"], "output units");
  EXPECT_TRUE(j["axes"]["gx"]["fit"]["arw_u_rth"].is_number());
  EXPECT_FALSE(j["axes"]["gx"]["fit"].contains("arw_deg_rth"));
  EXPECT_FALSE(j.contains("noise_model"));
  EXPECT_NE(j["noise_model_note"].get<std::string>().find("output units"), std::string::npos);
  try {
    noise::noise_model_from_json(j, "report.json");
    ADD_FAILURE() << "read as a model";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("without a noise model"), std::string::npos) << e.what();
  }

  AllanInput gz = simulated(1u << 14, false, 9);
  gz.analysed = {false, false, true, false, false, false};
  const AllanReport rz = analyse_allan(std::move(gz), quick());
  ASSERT_EQ(rz.axes.size(), 1u);
  std::string why;
  EXPECT_FALSE(allan_noise_model(rz, &why).has_value());
  EXPECT_NE(why.find("gx, gy and gz"), std::string::npos) << why;
}

TEST(AllanReport, StaticCheckNamesWhereTheLogMoves) {
  AllanInput in = simulated(1u << 16, false, 11);
  // A tilt: +20 deg/h on gy during [300, 330) s.
  for (std::size_t k = 30000; k < 33000; ++k) in.rate[1][k] += 20.0;
  const StaticCheckResult s = check_static(in);
  ASSERT_FALSE(s.is_static());
  EXPECT_NEAR(s.departures.front().t_begin_s, 300.0, 10.0 + 1e-9);
  EXPECT_EQ(s.departures.front().axes, "gy");
  EXPECT_EQ(s.departures.size(), 1u);
  try {
    analyse_allan(std::move(in), quick());
    ADD_FAILURE() << "a moving log was analysed";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("simulated: the log is not static: it moves at t = 300 s"),
              std::string::npos)
        << what;
  }
  // The same log without the tilt is static.
  EXPECT_TRUE(check_static(simulated(1u << 16, false, 11)).is_static());
  // Too short for the check and any cluster range.
  try {
    analyse_allan(simulated(50, false, 1), quick());
    ADD_FAILURE() << "50 samples analysed";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("too short"), std::string::npos) << e.what();
  }
}

TEST(AllanReport, FitRangeAndCsv) {
  AllanReportOptions o = quick();
  o.fit_tau_min_s = 1.0;
  const AllanReport r = analyse_allan(simulated(1u << 15, false, 13), o);
  for (const AllanAxisReport& x : r.axes) {
    EXPECT_GE(x.fit_tau_from_s, 1.0);
    EXPECT_EQ(x.model_adev.size(), x.curve.size());
    EXPECT_LT(x.fit.points, static_cast<int>(x.curve.size()));
  }
  const std::string csv = allan_csv(r);
  EXPECT_EQ(csv.rfind("axis,tau_s,adev,ci_low,ci_high,edf\n", 0), 0u);
  std::size_t rows = 0;
  for (const auto& x : r.axes) rows += x.curve.size();
  EXPECT_EQ(static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')), rows + 1);
  EXPECT_NE(csv.find("\ngz,0.01,"), std::string::npos);
  o.fit_tau_min_s = 1e6;
  EXPECT_THROW(analyse_allan(simulated(1u << 12, false, 13), o), InputError);
  o.fit_tau_min_s = 10.0;
  o.fit_tau_max_s = 1.0;
  EXPECT_THROW(o.validate(), OptionError);
}

TEST(AllanReport, FigureSpec) {
  const AllanReport r = analyse_allan(simulated(1u << 15, true, 17), quick());
  const FigurePage page = allan_figure(r);
  ASSERT_EQ(page.panels.size(), 2u);  // gyro, accelerometer
  for (std::size_t p = 0; p < 2; ++p) {
    const Figure& f = page.panels[p];
    EXPECT_TRUE(f.log_x);
    EXPECT_TRUE(f.log_y);
    int bands = 0, curves = 0, lines = 0, marks = 0;
    for (const Series& s : f.series) {
      if (s.is_band()) {
        ++bands;
        ASSERT_EQ(s.y_low.size(), s.x.size());
        ASSERT_EQ(s.y_high.size(), s.x.size());
        for (std::size_t i = 0; i < s.x.size(); ++i) EXPECT_LE(s.y_low[i], s.y_high[i]);
        EXPECT_FALSE(s.in_key);
      } else if (s.style == "linespoints") {
        ++curves;
        EXPECT_TRUE(s.in_key);
      } else if (s.style == "points") {
        ++marks;
      } else if (s.dash > 0) {
        ++lines;
      }
    }
    EXPECT_EQ(bands, 3);
    EXPECT_EQ(curves, 3);
    EXPECT_EQ(marks, 3);
    int kept = 0;  // one slope line per kept term of each axis
    for (const AllanAxisReport& x : r.axes) {
      if (is_gyro(x.axis) != (p == 0)) continue;
      for (const auto& t : x.fit.term) kept += t.included;
      EXPECT_TRUE(x.fit.term[1].included);
    }
    EXPECT_EQ(lines, kept);
    bool n_label = false, b_label = false;
    for (const Label& l : f.labels) {
      n_label |= l.text == "N −1/2";
      b_label |= l.text == "B 0";
    }
    EXPECT_TRUE(n_label);
    EXPECT_TRUE(b_label);
  }
  // The gyro N read-off: on the -1/2 line at tau = 1 h, where sigma is N in deg/sqrt(h).
  const Figure& g = page.panels[0];
  const AllanAxisReport& gx = r.axes[0];
  bool found = false;
  for (const Series& s : g.series) {
    if (s.name != "gx read-offs") continue;
    ASSERT_GE(s.x.size(), 1u);
    EXPECT_DOUBLE_EQ(s.x[0], 3600.0);
    EXPECT_NEAR(s.y[0], gx.fit.terms.white / 60.0, 1e-12);
    found = true;
  }
  EXPECT_TRUE(found);
  // The accelerometer panel is in micro-g: N read at tau = 1 s is the VRW.
  const Figure& a = page.panels[1];
  EXPECT_NE(a.ylabel.find("µg"), std::string::npos);
  for (const Series& s : a.series) {
    if (s.name == "ax read-offs") {
      EXPECT_DOUBLE_EQ(s.x[0], 1.0);
      EXPECT_NEAR(s.y[0], r.axes[3].fit.terms.white / noise::datasheet::kMicroG, 1e-9);
    }
  }
}

}  // namespace
}  // namespace fogcal::report
