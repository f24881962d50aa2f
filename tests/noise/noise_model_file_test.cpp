#include "fogcal/noise/noise_model_file.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "fogcal/core/error.hpp"
#include "fogcal/noise/datasheet.hpp"

namespace fogcal::noise {
namespace {

using nlohmann::json;

std::string error_of(const json& j) {
  try {
    noise_model_from_json(j, "N.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(NoiseModelFile, PerAxisRoundTripThroughAFile) {
  ImuNoiseModel m = paper_gyro_noise();
  m.gyro[1].random_walk = datasheet::random_walk_from_rrw_dph_rth(0.01);
  m.gyro[2].quantisation = 0.3;
  m.gyro[2].ramp = datasheet::ramp_from_dph_per_h(0.02);
  m.gyro[0].gauss_markov = {0.004, 100.0};
  std::array<NoiseTerms, 3> a{};
  a[0].white = datasheet::white_from_vrw_ug_rthz(50.0);
  a[1].flicker = datasheet::accel_from_ug(20.0);
  a[2].random_walk = datasheet::accel_from_ug(0.5);
  m.accel = a;
  m.flicker = {0.5, 1e5, 3};
  const auto dir = std::filesystem::temp_directory_path() / "fogcal_noise_model_test";
  std::filesystem::create_directories(dir);
  const auto path = dir / "N.json";
  write_noise_model(path, m, true);
  EXPECT_THROW(write_noise_model(path, m, false), InputError);  // exists, no --force
  const ImuNoiseModel r = read_noise_model(path);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(r.gyro[i].white, m.gyro[i].white, 1e-15);
    EXPECT_NEAR(r.gyro[i].flicker, m.gyro[i].flicker, 1e-15);
    EXPECT_NEAR(r.gyro[i].random_walk, m.gyro[i].random_walk, 1e-15);
    EXPECT_NEAR(r.gyro[i].quantisation, m.gyro[i].quantisation, 1e-15);
    EXPECT_NEAR(r.gyro[i].ramp, m.gyro[i].ramp, 1e-18);
    ASSERT_TRUE(r.accel.has_value());
    EXPECT_NEAR((*r.accel)[i].white, a[i].white, 1e-18);
    EXPECT_NEAR((*r.accel)[i].flicker, a[i].flicker, 1e-18);
    EXPECT_NEAR((*r.accel)[i].random_walk, a[i].random_walk, 1e-18);
  }
  EXPECT_DOUBLE_EQ(r.gyro[0].gauss_markov.sigma, 0.004);
  EXPECT_DOUBLE_EQ(r.gyro[0].gauss_markov.tau_s, 100.0);
  EXPECT_EQ(r.flicker, m.flicker);
  // Datasheet units on disk.
  const json j = to_json(m);
  EXPECT_DOUBLE_EQ(j["gyro"]["gx"]["arw_deg_rth"].get<double>(), 0.0005);
  EXPECT_NEAR(j["gyro"]["gy"]["rrw_dph_rth"].get<double>(), 0.01, 1e-15);
  EXPECT_NEAR(j["accel"]["ax"]["vrw_ug_rthz"].get<double>(), 50.0, 1e-12);
  EXPECT_NEAR(j["accel"]["ay"]["bias_instability_ug"].get<double>(), 20.0, 1e-12);
  std::filesystem::remove_all(dir);
}

TEST(NoiseModelFile, ShorthandForAllAxesAndDefaults) {
  const json j = json::parse(R"({"gyro": {"arw_deg_rth": 0.0005, "bias_instability_dph": 0.005}})");
  const ImuNoiseModel m = noise_model_from_json(j, "N.json");
  for (const auto& t : m.gyro) {
    EXPECT_DOUBLE_EQ(t.white, 0.03);
    EXPECT_DOUBLE_EQ(t.flicker, 0.005);
    EXPECT_EQ(t.random_walk, 0.0);
  }
  EXPECT_FALSE(m.accel.has_value());
  EXPECT_EQ(m.flicker, FlickerBand{});
  // The paper's sensor is exactly this shorthand.
  const ImuNoiseModel p = paper_gyro_noise();
  EXPECT_DOUBLE_EQ(p.gyro[2].white, 0.03);
  EXPECT_DOUBLE_EQ(p.gyro[2].flicker, 0.005);
}

TEST(NoiseModelFile, ErrorsNameTheFileAndField) {
  auto has = [](const std::string& msg, const std::string& what) {
    return msg.find(what) != std::string::npos && msg.find("N.json") != std::string::npos;
  };
  EXPECT_TRUE(has(error_of(json::parse(R"({"gyro": {"gx": {"arw": 1}, "gy": {}, "gz": {}}})")),
                  "gyro.gx.arw"));
  EXPECT_TRUE(has(error_of(json::parse(R"({"gyro": {"arw_deg_rth": 1}, "magnetometer": {}})")),
                  "magnetometer"));
  EXPECT_TRUE(has(error_of(json::parse(R"({"gyro": {"arw_deg_rth": -0.1}})")), "gyro.arw_deg_rth"));
  EXPECT_TRUE(has(error_of(json::parse(R"({"gyro": {"gx": {}, "gy": {"rrw_dph_rth": -1},
                                          "gz": {}}})")),
                  "gyro.gy.rrw_dph_rth"));
  json nan_model = json::parse(R"({"gyro": {"arw_deg_rth": 0.1}, "accel": {"ax": {}, "ay": {},
                                   "az": {}}})");
  nan_model["accel"]["az"]["vrw_ug_rthz"] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(has(error_of(nan_model), "accel.az.vrw_ug_rthz"));
  EXPECT_TRUE(
      has(error_of(json::parse(R"({"gyro": {"arw_deg_rth": "0.1"}})")), "gyro.arw_deg_rth"));
  EXPECT_TRUE(has(error_of(json::parse(R"({"gyro": {"gx": {}, "arw_deg_rth": 1}})")), "mixes"));
  EXPECT_TRUE(has(error_of(json::parse(R"({"gyro": {"gx": {}, "gy": {}}})")), "'gz'"));
  EXPECT_TRUE(has(error_of(json::parse(R"({"accel": {"vrw_ug_rthz": 1}})")), "'gyro'"));
  EXPECT_TRUE(has(error_of(json::parse(R"({"gyro": {}, "flicker": {"per_decade": 0}})")),
                  "flicker.per_decade"));
  EXPECT_TRUE(
      has(error_of(json::parse(R"({"gyro": {"gauss_markov_dph": 0.1}})")), "gauss_markov_tau_s"));
  // Beyond any physical sensor (1e300 deg/sqrt(h) made the simulation write NaN samples).
  const std::string huge = error_of(json::parse(R"({"gyro": {"arw_deg_rth": 1e300}})"));
  EXPECT_TRUE(has(huge, "gyro.arw_deg_rth")) << huge;
  EXPECT_TRUE(has(huge, "beyond any physical sensor")) << huge;
  EXPECT_TRUE(has(error_of(json::parse(R"({"gyro": {"gx": {}, "gy": {}, "gz": {"gauss_markov_dph":
                                          0.1, "gauss_markov_tau_s": 1e200}}})")),
                  "gyro.gz.gauss_markov_tau_s"));
  EXPECT_EQ(error_of(json::parse(R"({"gyro": {"arw_deg_rth": 1e6}})")), "");  // the bound itself
  // A file that is not JSON: the file name and "not valid JSON".
  const auto path = std::filesystem::temp_directory_path() / "fogcal_noise_bad.json";
  std::ofstream(path) << "{gyro:";
  try {
    read_noise_model(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("fogcal_noise_bad.json"), std::string::npos);
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace fogcal::noise
