// Bring your own CSV, end to end: one simulated hand-rotated experiment (`fogcal simulate static
// --samples --rotations`) rewritten the way vendors and lab scripts write logs gives the same
// calibration as the canonical samples CSV: reordered columns with vendor names and extra
// columns; semicolons, no header and a preamble with --columns and --skip-rows; times in ms
// with --time-unit ms; gyro rates in deg/s with --gyro-unit; increments with --increments.
// recalibrate, inspect, allan and navigate read the layouts too; the usual mistakes are refused
// saying what to give.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_test_util.hpp"
#include "rotation_experiment.hpp"

// A namespace of its own: the CLI tests are compiled in unity batches.
namespace fogcal::testing::csv_layouts {
namespace {

namespace fs = std::filesystem;

using Row = RotationExperiment::Row;  // t,Ngx,Ngy,Ngz,ax,ay,az,position

// The simulated experiment as rows of the canonical samples CSV.
struct Experiment : RotationExperiment {
  Experiment() : RotationExperiment("csv_layouts") {}
  static const Experiment& get() {
    static const Experiment e;
    return e;
  }
  // Writes a layout: `header` (may be empty), then one line per row made by `line`.
  fs::path write(const std::string& name, const std::string& header,
                 const std::function<std::string(const Row&)>& line) const {
    const fs::path p = dir / name;
    std::ofstream out(p);
    out << header;
    for (const Row& r : rows) out << line(r) << '\n';
    return p;
  }
};

std::string g17(double v) {
  return fmt::format("{:.17g}", v);
}

// The largest relative difference between the coefficient objects a[key] and b[key] (every
// key of a's objects), recorded for the report.
double max_relative_difference(const nlohmann::json& a, const nlohmann::json& b,
                               const std::vector<std::string>& keys) {
  double worst = 0.0;
  for (const std::string& key : keys) {
    for (const auto& [name, value] : a.at(key).items()) {
      const double x = value.get<double>(), y = b.at(key).at(name).get<double>();
      const double rel = x == y ? 0.0 : std::abs(x - y) / std::max(std::abs(x), 1e-300);
      worst = std::max(worst, rel);
    }
  }
  return worst;
}

void expect_same_calibration(const nlohmann::json& a, const nlohmann::json& b,
                             const std::string& layout) {
  ASSERT_FALSE(a.empty() || b.empty()) << layout;
  const double d = max_relative_difference(a, b, {"gyro", "accel"});
  ::testing::Test::RecordProperty("max_relative_difference_" + layout, g17(d));
  EXPECT_LE(d, 1e-9) << layout;
  EXPECT_EQ(a["dwells"].size(), b["dwells"].size()) << layout;
  EXPECT_EQ(b["format"], "csv") << layout;
}

const std::string kLat = "--lat 45.7";

TEST(CsvLayoutsCli, VendorHeaderReorderedWithExtraColumnsIsDetected) {
  const Experiment& e = Experiment::get();
  const fs::path vendor =
      e.write("vendor.csv",
              "\xEF\xBB\xBFTimestamp,Temperature,acc_x,acc_y,acc_z,gyro_x,gyro_y,gyro_z,Position,"
              "status\r\n",
              [](const Row& r) {
                return fmt::format("{},25.5,{},{},{},{},{},{},{},ok\r", r[0], r[4], r[5], r[6],
                                   r[1], r[2], r[3], r[7]);
              });
  const nlohmann::json canonical = run_json("calibrate", e.canonical, kLat);
  expect_same_calibration(canonical, run_json("calibrate", vendor, kLat), "vendor");
  // recalibrate (the dwells averaged) and inspect read it too.
  const nlohmann::json r0 = run_json("recalibrate", e.canonical, kLat);
  const nlohmann::json r1 = run_json("recalibrate", vendor, kLat + " --format csv");
  ASSERT_FALSE(r0.empty() || r1.empty());
  EXPECT_EQ(max_relative_difference(r0, r1, {"parameters"}), 0.0);
  const nlohmann::json i0 = run_json("inspect", e.canonical, "");
  const nlohmann::json i1 = run_json("inspect", vendor, "");
  ASSERT_FALSE(i0.empty() || i1.empty());
  EXPECT_EQ(i0["positions"], i1["positions"]);
}

TEST(CsvLayoutsCli, TemperaturePerDwellAndItsSpanReported) {
  const Experiment& e = Experiment::get();
  // The temperature rises 1 deg C per 300 s (some 3.5 deg C over the experiment).
  const fs::path warm =
      e.write("temp.csv", "t,gx,gy,gz,ax,ay,az,temp,position\n", [](const Row& r) {
        return fmt::format("{},{},{},{},{},{},{},{},{}", r[0], r[1], r[2], r[3], r[4], r[5], r[6],
                           g17(20.0 + std::stod(r[0]) / 300.0), r[7]);
      });
  const nlohmann::json canonical = run_json("calibrate", e.canonical, kLat);
  const nlohmann::json j = run_json("calibrate", warm, kLat);
  expect_same_calibration(canonical, j, "temperature");  // temperature does not enter the model
  ASSERT_FALSE(j.empty());
  double lo = 1e9, hi = -1e9, previous = -1e9;
  for (const auto& d : j["dwells"]) {
    ASSERT_TRUE(d["temp_c"].is_number()) << d.dump();
    const double t = d["temp_c"].get<double>();
    // The mean over the dwell: the value at its middle, within the rounding of the ramp.
    const double mid_s = d["start_s"].get<double>() + 0.5 * d["dwell_s"].get<double>();
    EXPECT_NEAR(t, 20.0 + mid_s / 300.0, 0.01) << d.dump();
    EXPECT_GT(t, previous);
    previous = t;
    lo = std::min(lo, t);
    hi = std::max(hi, t);
  }
  ASSERT_TRUE(j["temp_range_c"].is_array());
  EXPECT_DOUBLE_EQ(j["temp_range_c"][0].get<double>(), lo);
  EXPECT_DOUBLE_EQ(j["temp_range_c"][1].get<double>(), hi);
  ASSERT_GT(hi - lo, 2.0);
  const std::string span = fmt::format("the dwells span {:.3g} °C", hi - lo);
  EXPECT_NE(j["warnings"].dump().find("fogcal does not model temperature terms"), std::string::npos)
      << j["warnings"].dump();
  const CliRun text = run_cli("calibrate " + warm.string() + " " + kLat);
  EXPECT_EQ(text.exit_code, 0) << text.output;
  EXPECT_NE(
      text.output.find(fmt::format("temperature: {:.1f} .. {:.1f} °C over the dwells", lo, hi)),
      std::string::npos)
      << text.output;
  EXPECT_NE(text.output.find(span), std::string::npos) << text.output;
  // A wider threshold: no warning; --strict then exits 0 with the span above 2 deg C.
  const CliRun wide =
      run_cli("calibrate " + warm.string() + " " + kLat + " --temp-span-warn 10 --strict");
  EXPECT_EQ(wide.exit_code, 0) << wide.output;
  EXPECT_EQ(wide.output.find("the dwells span"), std::string::npos) << wide.output;
  const CliRun strict = run_cli("calibrate " + warm.string() + " " + kLat + " --strict");
  EXPECT_EQ(strict.exit_code, 3) << strict.output;
  // Without a temperature column: null per dwell, no line.
  EXPECT_TRUE(canonical["dwells"][0]["temp_c"].is_null());
  EXPECT_TRUE(canonical["temp_range_c"].is_null());
}

TEST(CsvLayoutsCli, AnotherBodyFrameWithAnAxesMap) {
  const Experiment& e = Experiment::get();
  // Forward-Right-Down: the file's x is fogcal's y, its y fogcal's x, its z minus fogcal's z.
  auto neg = [](const std::string& v) { return v[0] == '-' ? v.substr(1) : "-" + v; };
  const fs::path frd = e.write("frd.csv", "t,gx,gy,gz,ax,ay,az,position\n", [&neg](const Row& r) {
    return fmt::format("{},{},{},{},{},{},{},{}", r[0], r[2], r[1], neg(r[3]), r[5], r[4],
                       neg(r[6]), r[7]);
  });
  const nlohmann::json canonical = run_json("calibrate", e.canonical, kLat);
  expect_same_calibration(canonical, run_json("calibrate", frd, kLat + " --axes-map y,x,-z"),
                          "axes_map");
  // recalibrate and inspect take the map too.
  const nlohmann::json r0 = run_json("recalibrate", e.canonical, kLat);
  const nlohmann::json r1 = run_json("recalibrate", frd, kLat + " --axes-map y,x,-z");
  ASSERT_FALSE(r0.empty() || r1.empty());
  EXPECT_EQ(max_relative_difference(r0, r1, {"parameters"}), 0.0);
  const nlohmann::json i0 = run_json("inspect", e.canonical, "");
  const nlohmann::json i1 = run_json("inspect", frd, "--axes-map y,x,-z");
  ASSERT_FALSE(i0.empty() || i1.empty());
  EXPECT_EQ(i0["positions"], i1["positions"]);
  // Without the map the log is another body frame: other coefficients.
  const nlohmann::json unmapped = run_json("calibrate", frd, kLat + " --partial");
  if (!unmapped.empty()) {
    EXPECT_GT(max_relative_difference(canonical, unmapped, {"gyro", "accel"}), 1e-6);
  }
  // A mirror is refused, naming the flag.
  const CliRun bad = run_cli("calibrate " + frd.string() + " " + kLat + " --axes-map y,x,z");
  EXPECT_EQ(bad.exit_code, 5) << bad.output;
  EXPECT_NE(bad.output.find("--axes-map"), std::string::npos) << bad.output;
  EXPECT_NE(bad.output.find("mirrors the frame"), std::string::npos) << bad.output;
}

TEST(CsvLayoutsCli, SemicolonHeaderlessWithAColumnMap) {
  const Experiment& e = Experiment::get();
  const fs::path semi =
      e.write("semi.txt", "logger 2.1 export\nunits: counts, m/s^2\n", [](const Row& r) {
        return fmt::format("{};{};{};{};-1;{};{};{};{}", r[1], r[2], r[3], r[0], r[4], r[5], r[6],
                           r[7]);
      });
  const std::string map = "--columns gx,gy,gz,t,-,ax,ay,az,position --skip-rows 2";
  const nlohmann::json canonical = run_json("calibrate", e.canonical, kLat);
  expect_same_calibration(canonical, run_json("calibrate", semi, kLat + " " + map), "semicolon");
  const nlohmann::json r0 = run_json("recalibrate", e.canonical, kLat);
  const nlohmann::json r1 = run_json("recalibrate", semi, kLat + " --format csv " + map);
  ASSERT_FALSE(r0.empty() || r1.empty());
  EXPECT_EQ(max_relative_difference(r0, r1, {"parameters"}), 0.0);
  // Without the map a header-less file cannot be read: the error says to give one.
  const CliRun bad = run_cli("calibrate " + semi.string() + " " + kLat + " --format csv");
  EXPECT_EQ(bad.exit_code, 4) << bad.output;
  EXPECT_NE(bad.output.find("--columns"), std::string::npos) << bad.output;
}

TEST(CsvLayoutsCli, TimesInMilliseconds) {
  const Experiment& e = Experiment::get();
  const fs::path ms = e.write("ms.csv", "time_ms,gx,gy,gz,ax,ay,az,position\n", [](const Row& r) {
    return fmt::format("{},{},{},{},{},{},{},{}", g17(std::stod(r[0]) * 1000.0), r[1], r[2], r[3],
                       r[4], r[5], r[6], r[7]);
  });
  const nlohmann::json canonical = run_json("calibrate", e.canonical, kLat);
  expect_same_calibration(canonical, run_json("calibrate", ms, kLat + " --time-unit ms"), "ms");
  // Not declared: 20 s sample steps are refused with the hint (not 40 000 s dwells).
  const CliRun bad = run_cli("calibrate " + ms.string() + " " + kLat);
  EXPECT_EQ(bad.exit_code, 4) << bad.output;
  EXPECT_NE(bad.output.find("--time-unit ms"), std::string::npos) << bad.output;
}

TEST(CsvLayoutsCli, IncrementsOverTheSampleInterval) {
  const Experiment& e = Experiment::get();
  // Every sensor column integrated over the 20-ms interval: gyro counts, velocity in m/s.
  const fs::path inc =
      e.write("increments.csv", "t,dthx,dthy,dthz,dvx,dvy,dvz,position\n", [](const Row& r) {
        auto inc = [&r](std::size_t i) { return g17(std::stod(r[i]) * 0.02); };
        return fmt::format("{},{},{},{},{},{},{},{}", r[0], inc(1), inc(2), inc(3), inc(4), inc(5),
                           inc(6), r[7]);
      });
  const nlohmann::json canonical = run_json("calibrate", e.canonical, kLat);
  // The reader divides by the nominal interval (the mean regular step of the rounded stamps),
  // not exactly 0.02 s: the last bits differ, well inside 1e-9.
  expect_same_calibration(canonical, run_json("calibrate", inc, kLat + " --increments"),
                          "increments");
}

TEST(CsvLayoutsCli, GyroRatesInDegreesPerSecond) {
  const Experiment& e = Experiment::get();
  // Physical rates: the raw outputs over the nominal scale factor, in deg/s; the reference
  // holds the same rates in deg/h as the reader converts them (x 3600, the same double), as a
  // canonical samples CSV.
  constexpr double kK = 644.85;
  auto dps = [](const std::string& n) { return std::stod(g17(std::stod(n) / kK / 3600.0)); };
  const fs::path dph = e.write("dph.csv", "t,Ngx,Ngy,Ngz,ax,ay,az,position\n", [&](const Row& r) {
    return fmt::format("{},{},{},{},{},{},{},{}", r[0], g17(dps(r[1]) * 3600.0),
                       g17(dps(r[2]) * 3600.0), g17(dps(r[3]) * 3600.0), r[4], r[5], r[6], r[7]);
  });
  const fs::path rates = e.write("dps.csv", "t;wx;wy;wz;fx;fy;fz;label\n", [&](const Row& r) {
    return fmt::format("{};{};{};{};{};{};{};{}", r[0], g17(dps(r[1])), g17(dps(r[2])),
                       g17(dps(r[3])), r[4], r[5], r[6], r[7]);
  });
  const nlohmann::json reference = run_json("calibrate", dph, kLat + " --gyro-unit deg/h");
  expect_same_calibration(reference, run_json("calibrate", rates, kLat + " --gyro-unit deg/s"),
                          "deg_per_s");
  // Forgotten: read as raw counts the default preset would take K = 1/3600 from the data; the
  // warning names the flag (calibrate and recalibrate alike), --strict refuses.
  for (const std::string command : {"calibrate", "recalibrate"}) {
    const CliRun forgot = run_cli(command + " " + rates.string() + " " + kLat + " --strict");
    EXPECT_EQ(forgot.exit_code, 3) << command << "\n" << forgot.output;
    EXPECT_NE(forgot.output.find("they look like rates in deg/s — give --gyro-unit deg/s"),
              std::string::npos)
        << command << "\n"
        << forgot.output;
  }
  // Declared rad/s: the rest norm is 57.3 x the Earth rate; the error names the unit.
  const CliRun bad = run_cli("calibrate " + rates.string() + " " + kLat + " --gyro-unit rad/s");
  EXPECT_EQ(bad.exit_code, 4) << bad.output;
  EXPECT_NE(bad.output.find("give --gyro-unit deg/s"), std::string::npos) << bad.output;
  // allan takes --gyro-unit: the first dwell of both files gives the same deviation.
  const std::string window = " --start 0 --end 38 --axes gx,gy,gz --bootstrap 0";
  const nlohmann::json a0 = run_json("allan", dph, "--gyro-unit deg/h" + window);
  const nlohmann::json a1 = run_json("allan", rates, "--gyro-unit deg/s" + window);
  ASSERT_FALSE(a0.empty() || a1.empty());
  EXPECT_EQ(a1["unit"]["raw_gyro"], "deg/s");
  for (const char* axis : {"gx", "gy", "gz"}) {
    EXPECT_EQ(a0["axes"][axis]["adev"], a1["axes"][axis]["adev"]) << axis;
  }
}

// The experiment as fogcal's IMU CSV (its data lines) and coefficients calibrated from it, for
// navigate.
struct NavInputs {
  fs::path imu, coef;
  std::vector<std::string> lines;

  NavInputs() {
    const Experiment& e = Experiment::get();
    imu = e.dir / "rot_imu.csv";
    coef = e.dir / "coef.json";
    CliRun r = run_cli(
        "simulate static --samples --rotations --dwell 40 --rate 50 --seed 11 "
        "--format imu-csv --out " +
        imu.string());
    EXPECT_EQ(r.exit_code, 0) << r.output;
    r = run_cli("calibrate " + e.canonical.string() + " " + kLat + " --out " + coef.string());
    EXPECT_EQ(r.exit_code, 0) << r.output;
    std::ifstream in(imu);
    for (std::string l; std::getline(in, l);) {
      if (!l.empty() && l[0] != '#' && l.rfind("t_s", 0) != 0) lines.push_back(l);
    }
  }
  static const NavInputs& get() {
    static const NavInputs n;
    return n;
  }
  std::string flags() const {
    return "--coefficients " + coef.string() +
           " --max-duration-s 30 --no-prediction --position 45.7 126.6 0";
  }
};

void expect_same_navigation(const nlohmann::json& a, const nlohmann::json& b) {
  ASSERT_FALSE(a.empty() || b.empty());
  for (const char* key : {"final_position_error_m", "max_position_error_m", "final_north_error_m",
                          "final_east_error_m", "samples", "alignment"}) {
    EXPECT_EQ(a[key], b[key]) << key;
  }
}

TEST(CsvLayoutsCli, NavigateReadsAVendorCsvAsItsImuCsv) {
  const Experiment& e = Experiment::get();
  const NavInputs& n = NavInputs::get();
  // The IMU CSV's rows under vendor names, semicolons, no header line of fogcal's.
  const fs::path vendor = e.dir / "nav_vendor.csv";
  {
    std::ofstream out(vendor);
    out << "timestamp;gyro_x;gyro_y;gyro_z;acc_x;acc_y;acc_z\n";
    for (std::string l : n.lines) {
      std::replace(l.begin(), l.end(), ',', ';');
      out << l << '\n';
    }
  }
  expect_same_navigation(run_json("navigate", n.imu, n.flags()),
                         run_json("navigate", vendor, n.flags() + " --format csv"));
}

// allan and navigate read through the streaming reader (allan a samples CSV too): a log in
// Forward-Right-Down read with --axes-map y,x,-z gives the canonical log's figures exactly.
TEST(CsvLayoutsCli, AllanAndNavigateTakeTheAxesMap) {
  const Experiment& e = Experiment::get();
  auto neg = [](const std::string& v) { return v[0] == '-' ? v.substr(1) : "-" + v; };
  auto frd = [&neg](const Row& r) {
    return fmt::format("{},{},{},{},{},{},{}", r[0], r[2], r[1], neg(r[3]), r[5], r[4], neg(r[6]));
  };
  // A delimited CSV (the stream) and a samples CSV (Ngx.. names: read whole), each against the
  // canonical axes in its own format (the two paths convert accelerations differently, in the
  // last bits).
  const fs::path stream = e.write("frd_stream.csv", "t,gx,gy,gz,ax,ay,az\n", frd);
  const fs::path samples = e.write("frd_samples.csv", "t,Ngx,Ngy,Ngz,ax,ay,az\n", frd);
  const fs::path rfu_stream = e.write("rfu_stream.csv", "t,gx,gy,gz,ax,ay,az\n", [](const Row& r) {
    return fmt::format("{},{},{},{},{},{},{}", r[0], r[1], r[2], r[3], r[4], r[5], r[6]);
  });
  const std::string window = " --start 0 --end 38 --bootstrap 0";
  const char* axes[] = {"gx", "gy", "gz", "ax", "ay", "az"};
  for (const auto& [file, reference] :
       {std::pair(stream, rfu_stream), std::pair(samples, e.canonical)}) {
    const nlohmann::json a0 = run_json("allan", reference, window);
    const nlohmann::json a1 = run_json("allan", file, "--axes-map y,x,-z" + window);
    ASSERT_FALSE(a0.empty() || a1.empty()) << file;
    for (const char* axis : axes) {
      EXPECT_EQ(a0["axes"][axis]["adev"], a1["axes"][axis]["adev"]) << file << " " << axis;
    }
    // Without the map fogcal's x is the file's x (the canonical y): another curve.
    const nlohmann::json unmapped = run_json("allan", file, window);
    ASSERT_FALSE(unmapped.empty()) << file;
    EXPECT_NE(a0["axes"]["gx"]["adev"], unmapped["axes"]["gx"]["adev"]) << file;
    EXPECT_NE(a0["axes"]["ax"]["adev"], unmapped["axes"]["ax"]["adev"]) << file;
  }
  // navigate: the IMU CSV's rows in FRD.
  const NavInputs& n = NavInputs::get();
  const fs::path nav = e.dir / "nav_frd.csv";
  {
    std::ofstream out(nav);
    out << "t,gx,gy,gz,ax,ay,az\n";
    for (const std::string& l : n.lines) {
      Row r;
      std::stringstream ss(l);
      for (std::string f; std::getline(ss, f, ',');) r.push_back(f);
      ASSERT_EQ(r.size(), 7u) << l;
      out << frd(r) << '\n';
    }
  }
  const nlohmann::json canonical = run_json("navigate", n.imu, n.flags());
  expect_same_navigation(canonical,
                         run_json("navigate", nav, n.flags() + " --format csv --axes-map y,x,-z"));
  const nlohmann::json unmapped = run_json("navigate", nav, n.flags() + " --format csv");
  ASSERT_FALSE(unmapped.empty());
  EXPECT_NE(canonical["final_position_error_m"], unmapped["final_position_error_m"]);
  // A mirror is refused on both, naming the flag.
  for (const std::string& command : {"allan " + stream.string(), "navigate " + nav.string()}) {
    const CliRun bad = run_cli(command + " --axes-map y,x,z");
    EXPECT_EQ(bad.exit_code, 5) << bad.output;
    EXPECT_NE(bad.output.find("--axes-map"), std::string::npos) << bad.output;
  }
}

TEST(CsvLayoutsCli, BadValuesNameTheLineAndColumn) {
  const Experiment& e = Experiment::get();
  std::size_t k = 0;
  const fs::path bad = e.write("inf.csv", "time,gx,gy,gz,ax,ay,az\n", [&k](const Row& r) {
    return fmt::format("{},{},{},{},{},{},{}", r[0], r[1], ++k == 1000 ? "inf" : r[2], r[3], r[4],
                       r[5], r[6]);
  });
  const CliRun r = run_cli("calibrate " + bad.string() + " " + kLat);
  EXPECT_EQ(r.exit_code, 4) << r.output;
  EXPECT_NE(r.output.find("inf.csv:1001:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("column 3 'gy'"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace fogcal::testing::csv_layouts
