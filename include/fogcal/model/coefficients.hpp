/// @file
/// The 12 static error coefficients of a FOG triad (paper eq. 11), in the canonical order used
/// in every file, JSON object and table:
///
///   Kgx Kgy Kgz   scale factors, output units per deg/h (the paper's bit*h/deg, ~645)
///   wxo wyo wzo   biases, deg/h
///   Egxy Egxz Egyx Egyz Egzx Egzy   misalignments, dimensionless small angles (rad)
///
/// i.e. the paper's three categories in its phase order (K, w0, E).
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <string_view>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace fogcal {

inline constexpr int kNumCoefficients = 12;

/// Index of each coefficient in the canonical order.
enum Coef : int { Kgx, Kgy, Kgz, wxo, wyo, wzo, Egxy, Egxz, Egyx, Egyz, Egzx, Egzy };

/// The canonical names, in canonical order.
inline constexpr std::array<std::string_view, kNumCoefficients> kCoefficientNames = {
    "Kgx", "Kgy", "Kgz", "wxo", "wyo", "wzo", "Egxy", "Egxz", "Egyx", "Egyz", "Egzx", "Egzy"};

/// Unit of each coefficient, for tables ("out/(deg/h)", "deg/h", "rad").
std::string_view coefficient_unit(int index);

/// Index of a canonical name; -1 when unknown.
int coefficient_index(std::string_view name);

/// The categories of paper §3.3.1, in phase order.
enum class Category { scale_factor, bias, misalignment };
/// Canonical indices of a category's coefficients.
std::array<int, 6> category_indices(Category c, int* count);

/// A coefficient set. Plain value type; `v` is in canonical order.
struct Coefficients {
  std::array<double, kNumCoefficients> v{};

  double& operator[](int i) { return v[static_cast<std::size_t>(i)]; }
  double operator[](int i) const { return v[static_cast<std::size_t>(i)]; }
  const double* data() const { return v.data(); }
  double* data() { return v.data(); }

  Eigen::Matrix3d K() const;       ///< diag(Kgx, Kgy, Kgz)
  Eigen::Vector3d w0_dph() const;  ///< (wxo, wyo, wzo)
  Eigen::Matrix3d E() const;       ///< [1 Egxy Egxz; Egyx 1 Egyz; Egzx Egzy 1]

  /// An ideal triad: K = k on every axis, no bias, no misalignment.
  static Coefficients ideal(double k = 1.0);
  /// The preset ("truth") column of the paper's Table 3 (reproduction.md).
  static Coefficients paper_preset();
  /// Throws InputError naming `source` and the field when any value is non-finite or a scale
  /// factor is not positive.
  void validate(std::string_view source) const;

  bool operator==(const Coefficients&) const = default;
};

/// 12 values in canonical order as a JSON object keyed by the canonical names (estimates,
/// standard deviations, bounds): the one conversion of coefficient-indexed values to JSON.
template <typename Json = nlohmann::ordered_json>
Json coefficient_object(const std::array<double, kNumCoefficients>& v) {
  Json j = Json::object();
  for (std::size_t i = 0; i < v.size(); ++i) j[std::string(kCoefficientNames[i])] = v[i];
  return j;
}
/// Reads a JSON object with all 12 canonical names (numbers). `source` names the file/field in
/// errors; unknown keys are rejected so that typos cannot silently fall back to defaults.
Coefficients coefficients_from_json(const nlohmann::json& j, std::string_view source);
/// Reads the gyro coefficients of any coefficients file (the 12 keys, a result file with
/// `parameters`, or an IMU file {"gyro": ..., "accel": ...}: model/imu_coefficients.hpp).
Coefficients read_coefficients(const std::filesystem::path& path);
/// Writes a coefficients JSON file (atomic; refuses to overwrite without `force`).
void write_coefficients(const std::filesystem::path& path, const Coefficients& c, bool force);

}  // namespace fogcal

/// `json j = coefficients;` and `j.get<Coefficients>()` (strict: all 12 names, no others).
template <>
struct nlohmann::adl_serializer<fogcal::Coefficients> {
  template <typename Json>
  static void to_json(Json& j, const fogcal::Coefficients& c) {
    j = fogcal::coefficient_object<Json>(c.v);
  }
  template <typename Json>
  static void from_json(const Json& j, fogcal::Coefficients& c) {
    c = fogcal::coefficients_from_json(nlohmann::json(j), "JSON");
  }
};
