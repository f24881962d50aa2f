// A report embedding a noise model (`fogcal allan --json`) is read as a noise model file.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include "fogcal/core/error.hpp"
#include "fogcal/noise/datasheet.hpp"
#include "fogcal/noise/noise_model_file.hpp"

namespace fogcal::noise {
namespace {

using nlohmann::json;

std::string report_error_of(const json& j) {
  try {
    noise_model_from_json(j, "A.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

ImuNoiseModel example() {
  ImuNoiseModel m = paper_gyro_noise();
  m.gyro[2].random_walk = datasheet::random_walk_from_rrw_dph_rth(0.02);
  m.gyro[1].quantisation = 0.4;
  std::array<NoiseTerms, 3> a{};
  for (auto& t : a) t.white = datasheet::white_from_vrw_ug_rthz(40.0);
  m.accel = a;
  m.flicker = {0.5, 1e5, 3};
  return m;
}

TEST(NoiseModelInReport, EmbeddedModelRoundTripsThroughAFile) {
  const ImuNoiseModel m = example();
  // What `fogcal allan --json` writes: its own members plus `noise_model`.
  json report = {{"tool", "fogcal allan"},
                 {"input", "log.imu"},
                 {"axes", {{"gx", {{"fit", {{"arw_deg_rth", 0.0005}}}}}}},
                 {"noise_model", to_json(m)}};
  const auto dir = std::filesystem::temp_directory_path() /
                   ("fogcal_noise_report_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto path = dir / "allan.json";
  {
    std::ofstream out(path);
    out << report.dump(2);
  }
  const ImuNoiseModel r = read_noise_model(path);
  std::filesystem::remove_all(dir);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_DOUBLE_EQ(r.gyro[i].white, m.gyro[i].white);
    EXPECT_DOUBLE_EQ(r.gyro[i].flicker, m.gyro[i].flicker);
    EXPECT_NEAR(r.gyro[i].random_walk, m.gyro[i].random_walk, 1e-18);
    EXPECT_DOUBLE_EQ(r.gyro[i].quantisation, m.gyro[i].quantisation);
    ASSERT_TRUE(r.accel.has_value());
    EXPECT_NEAR((*r.accel)[i].white, (*m.accel)[i].white, 1e-18);
  }
  EXPECT_EQ(r.flicker, m.flicker);
}

TEST(NoiseModelInReport, ErrorsNameTheMemberAndAReportWithoutAModelIsRefused) {
  json report = {{"axes", json::object()}, {"noise_model", to_json(example())}};
  report["noise_model"]["gyro"]["gx"]["arw_deg_rth"] = -1.0;
  std::string e = report_error_of(report);
  EXPECT_NE(e.find("A.json (noise_model)"), std::string::npos) << e;
  EXPECT_NE(e.find("gyro.gx.arw_deg_rth"), std::string::npos) << e;
  // The report states why it has no model; the reader says so.
  const json partial = {{"axes", {{"gz", json::object()}}},
                        {"noise_model_note", "no noise_model: only some gyro axes were analysed"}};
  e = report_error_of(partial);
  EXPECT_NE(e.find("an Allan report without a noise model"), std::string::npos) << e;
  EXPECT_NE(e.find("only some gyro axes"), std::string::npos) << e;
  // A plain model file is unchanged; a stray key in it is still an error.
  EXPECT_EQ(report_error_of(to_json(example())), "");
  json stray = to_json(example());
  stray["axes"] = json::object();
  EXPECT_NE(report_error_of(stray).find("unknown key 'axes'"), std::string::npos)
      << report_error_of(stray);
}

}  // namespace
}  // namespace fogcal::noise
