#include "fogcal/model/imu_coefficients.hpp"

#include "fogcal/core/error.hpp"
#include "fogcal/core/json_file.hpp"
#include "fogcal/core/output_file.hpp"

namespace fogcal {

ImuCoefficients imu_coefficients_from_json(const nlohmann::json& j, std::string_view source) {
  if (!j.is_object()) throw_input_error(source, 0, "expected a JSON object of coefficients");
  const std::string src(source);
  ImuCoefficients c;
  if (j.contains("gyro")) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      if (it.key() != "gyro" && it.key() != "accel") {
        throw_input_error(source, 0,
                          "an IMU coefficients file has the objects 'gyro' and 'accel' only, "
                          "found '" +
                              it.key() + "'");
      }
    }
    c.gyro = coefficients_from_json(j["gyro"], src + ": gyro");
    if (j.contains("accel")) c.accel = accel_coefficients_from_json(j["accel"], src + ": accel");
    return c;
  }
  if (j.contains("parameters") && j["parameters"].is_object()) {
    // A result file (recalibrate, calibrate): its parameters, and its accelerometer when there.
    c.gyro = coefficients_from_json(j["parameters"], src + ": parameters");
    if (j.contains("accel") && j["accel"].is_object()) {
      c.accel = accel_coefficients_from_json(j["accel"], src + ": accel");
    }
    return c;
  }
  c.gyro = coefficients_from_json(j, source);
  return c;
}

ImuCoefficients read_imu_coefficients(const std::filesystem::path& path) {
  return imu_coefficients_from_json(read_json_file(path), path.string());
}

nlohmann::ordered_json to_json(const ImuCoefficients& c) {
  nlohmann::ordered_json j;
  j["gyro"] = c.gyro;
  if (c.accel) j["accel"] = *c.accel;
  return j;
}

void write_imu_coefficients(const std::filesystem::path& path, const ImuCoefficients& c,
                            bool force) {
  write_text_file(path, to_json(c).dump(2) + "\n", force);
}

}  // namespace fogcal
