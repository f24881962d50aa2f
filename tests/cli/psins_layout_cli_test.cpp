// The PSINS binary layout (psins-bin64) of the simulated experiment of csv_layouts_cli_test.cpp
// calibrates to the coefficients of the samples CSV it was written from: records of angle
// increments (rad), velocity increments (m/s) and the time, written so that the reader's
// physical rates (deg/h) are numerically the raw counts (a count taken as 1 deg/h) and its
// specific force the CSV's m/s^2. Both runs start from the canonical run's preset (physical
// units would otherwise start from K = 1). A PSINS log has no position column: the reference is
// the same CSV without it, so that both runs detect the same dwells.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_test_util.hpp"
#include "fogcal/geo/units.hpp"
#include "fogcal/io/imu_samples.hpp"
#include "rotation_experiment.hpp"

// A namespace of its own: the CLI tests are compiled in unity batches.
namespace fogcal::testing::psins_layout {
namespace {

namespace fs = std::filesystem;

using Row = RotationExperiment::Row;  // t,Ngx,Ngy,Ngz,ax,ay,az,position

const std::string kLat = "--lat 45.7";

// The largest difference of a coefficient of a and b, relative to the larger of its magnitude
// and its standard deviation in a (an absolute measure for the coefficients near zero).
double max_scaled_difference(const nlohmann::json& a, const nlohmann::json& b) {
  double worst = 0.0;
  for (const char* key : {"gyro", "accel"}) {
    for (const auto& [name, value] : a.at(key).items()) {
      const double x = value.get<double>(), y = b.at(key).at(name).get<double>();
      const double scale = std::max(std::abs(x), a.at("std").at(key).at(name).get<double>());
      worst = std::max(worst, x == y ? 0.0 : std::abs(x - y) / scale);
    }
  }
  return worst;
}

// The largest difference of a coefficient of a and b in units of its standard deviation in a.
double max_difference_in_std(const nlohmann::json& a, const nlohmann::json& b) {
  double worst = 0.0;
  for (const char* key : {"gyro", "accel"}) {
    for (const auto& [name, value] : a.at(key).items()) {
      const double d = std::abs(value.get<double>() - b.at(key).at(name).get<double>());
      worst = std::max(worst, d / a.at("std").at(key).at(name).get<double>());
    }
  }
  return worst;
}

TEST(PsinsLayoutCli, Bin64IncrementsCalibrateAsTheSamplesCsv) {
  const RotationExperiment e("psins_layout");
  ASSERT_FALSE(e.rows.empty());
  std::vector<double> t;
  for (const Row& r : e.rows) t.push_back(std::stod(r[0]));
  // The interval the reader divides the increments by (the mean regular step of the stamps).
  const double dt = nominal_interval(t, e.canonical.string());
  ASSERT_NEAR(dt, 0.02, 1e-12);

  // The same samples without the position column, and as PSINS float64 records.
  const fs::path detected = e.dir / "rot_detected.csv", bin = e.dir / "rot.bin64";
  {
    std::ofstream csv(detected);
    csv << "t,Ngx,Ngy,Ngz,ax,ay,az\n";
    std::ofstream out(bin, std::ios::binary);
    for (std::size_t k = 0; k < e.rows.size(); ++k) {
      const Row& r = e.rows[k];
      csv << fmt::format("{},{},{},{},{},{},{}\n", r[0], r[1], r[2], r[3], r[4], r[5], r[6]);
      double v[7];
      for (int i = 0; i < 3; ++i) {
        v[i] = std::stod(r[1 + i]) * (dt * units::kDph);  // a count as 1 deg/h, over dt
        v[3 + i] = std::stod(r[4 + i]) * dt;              // m/s^2 over dt
      }
      v[6] = t[k];
      out.write(reinterpret_cast<const char*>(v), sizeof v);  // the build host is little-endian
    }
  }
  ASSERT_EQ(fs::file_size(bin), e.rows.size() * 56u);

  // The canonical run's starting point (its default preset, K = 644.85 per deg/h) for both.
  const nlohmann::json canonical = run_json("calibrate", e.canonical, kLat);
  ASSERT_FALSE(canonical.empty());
  ASSERT_FALSE(canonical["preset_given"].get<bool>());
  const fs::path preset = e.dir / "preset.json";
  std::ofstream(preset) << canonical["preset"].dump(2);
  const std::string flags = kLat + " --preset " + preset.string();

  const nlohmann::json a = run_json("calibrate", detected, flags);
  const nlohmann::json b = run_json("calibrate", bin, flags);
  ASSERT_FALSE(a.empty() || b.empty());
  EXPECT_EQ(b["format"], "psins-bin64");
  EXPECT_EQ(b["gyro_unit"], "deg/h");
  EXPECT_EQ(b["preset"], a["preset"]);
  // The same dwells detected in both.
  ASSERT_EQ(a["dwells"].size(), b["dwells"].size());
  EXPECT_EQ(a["dwells"].size(), canonical["dwells"].size());
  for (std::size_t i = 0; i < a["dwells"].size(); ++i) {
    EXPECT_EQ(a["dwells"][i]["start_s"], b["dwells"][i]["start_s"]) << i;
    EXPECT_EQ(a["dwells"][i]["dwell_s"], b["dwells"][i]["dwell_s"]) << i;
  }
  const double d = max_scaled_difference(a, b);
  std::cout << fmt::format(
      "psins-bin64 vs samples CSV (detected dwells): largest coefficient "
      "difference {:.3g} (relative, or in std near zero)\n",
      d);
  ::testing::Test::RecordProperty("max_scaled_difference_psins_bin64", fmt::format("{:.3g}", d));
  EXPECT_LE(d, 1e-9);

  // Against the labelled canonical run: the detector's dwells are shorter by their margins (and
  // the turns longer), so the coefficients move, by a fraction of their standard deviation.
  const nlohmann::json labelled = run_json("calibrate", e.canonical, flags);
  ASSERT_FALSE(labelled.empty());
  const double s = max_difference_in_std(labelled, b);
  std::cout << fmt::format(
      "psins-bin64 vs the labelled samples CSV: largest difference {:.3g} "
      "std\n",
      s);
  ::testing::Test::RecordProperty("max_std_difference_psins_bin64_vs_labelled",
                                  fmt::format("{:.3g}", s));
  EXPECT_GT(s, 1e-6);  // the labels do matter
  EXPECT_LT(s, 0.5);
}

}  // namespace
}  // namespace fogcal::testing::psins_layout
