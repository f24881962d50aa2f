/// @file
/// The coefficients of a whole IMU: the gyro triad's 12 (model/coefficients.hpp) and,
/// optionally, the accelerometer triad's (model/accel_model.hpp). The file `navigate` reads and
/// `calibrate` writes:
///
///   {"gyro": {"Kgx": ..., ...}, "accel": {"Kax": ..., ...}}
///
/// A gyro-only coefficients file (the 12 keys at the top, or a recalibration result with a
/// `parameters` object) is accepted as an IMU file without accelerometer coefficients, so every
/// file fogcal writes is readable wherever coefficients are read.
#pragma once

#include <filesystem>
#include <optional>
#include <string_view>

#include <nlohmann/json.hpp>

#include "fogcal/model/accel_model.hpp"
#include "fogcal/model/coefficients.hpp"

namespace fogcal {

struct ImuCoefficients {
  Coefficients gyro;
  std::optional<AccelCoefficients> accel;
  bool operator==(const ImuCoefficients&) const = default;
};

/// Any of the forms above (InputError naming `source`).
ImuCoefficients imu_coefficients_from_json(const nlohmann::json& j, std::string_view source);
ImuCoefficients read_imu_coefficients(const std::filesystem::path& path);
/// {"gyro": ..., "accel": ...} (accel only when present); atomic, refuses to overwrite without
/// `force`.
void write_imu_coefficients(const std::filesystem::path& path, const ImuCoefficients& c,
                            bool force);
nlohmann::ordered_json to_json(const ImuCoefficients& c);

}  // namespace fogcal
