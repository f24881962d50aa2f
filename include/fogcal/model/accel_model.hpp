/// @file
/// Accelerometer triad error model (spec/full-imu.md, IEEE Std 1293's second-order model):
///
///   N_a = K_a (E_a f + K2_a ∘ (E_a f)^2 + a_0)
///
/// f the specific force (m/s^2, body = accelerometer frame), K_a = diag(Kax, Kay, Kaz) in
/// output units per m/s^2 (1 for outputs in m/s^2), E_a unit lower-triangular
/// [1 0 0; Eayx 1 0; Eazx Eazy 1] (rad: the accelerometer frame is defined by its x axis and its
/// x-y plane, so Eaxy = Eaxz = Eayz = 0), a_0 the biases (m/s^2), K2_a the quadratic
/// coefficients ((m/s^2)^-1, optional: 0), ∘ element-wise.
///
/// Canonical order (files, JSON, tables), the gyro's pattern (K, bias, misalignment) plus the
/// quadratic terms: Kax Kay Kaz axo ayo azo Eayx Eazx Eazy K2ax K2ay K2az.
///
/// Compensation (the exact inverse): per axis y = N/K - a_0 = g + K2 g^2 with g = E_a f, so
/// g = 2 y / (1 + sqrt(1 + 4 K2 y)) (the root continuous at K2 = 0), then f = E_a^-1 g by
/// forward substitution. Templated on the scalar (double; Ceres Jets for least squares).
#pragma once

#include <array>
#include <cmath>
#include <string_view>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace fogcal {

inline constexpr int kNumAccelCoefficients = 12;

/// Index of each accelerometer coefficient in the canonical order.
enum AccelCoef : int { Kax, Kay, Kaz, axo, ayo, azo, Eayx, Eazx, Eazy, K2ax, K2ay, K2az };

inline constexpr std::array<std::string_view, kNumAccelCoefficients> kAccelCoefficientNames = {
    "Kax", "Kay", "Kaz", "axo", "ayo", "azo", "Eayx", "Eazx", "Eazy", "K2ax", "K2ay", "K2az"};

/// Unit of each accelerometer coefficient ("out/(m/s^2)", "m/s^2", "rad", "1/(m/s^2)").
std::string_view accel_coefficient_unit(int index);

struct AccelCoefficients {
  std::array<double, kNumAccelCoefficients> v{};

  double& operator[](int i) { return v[static_cast<std::size_t>(i)]; }
  double operator[](int i) const { return v[static_cast<std::size_t>(i)]; }
  const double* data() const { return v.data(); }
  double* data() { return v.data(); }

  /// An ideal triad: K = k, no bias, misalignment or quadratic term.
  static AccelCoefficients ideal(double k = 1.0);
  /// InputError naming `source` and the field when a value is not finite or K <= 0.
  void validate(std::string_view source) const;
  bool operator==(const AccelCoefficients&) const = default;
};

/// Forward model N_a of specific force f (m/s^2).
template <typename T, typename S>
void accel_forward(const T* p, const S* f, T* n) {
  const T g[3] = {T(f[0]), p[Eayx] * f[0] + f[1], p[Eazx] * f[0] + p[Eazy] * f[1] + f[2]};
  for (int i = 0; i < 3; ++i) n[i] = p[Kax + i] * (g[i] + p[K2ax + i] * g[i] * g[i] + p[axo + i]);
}

/// Compensation: specific force f (m/s^2) of output N_a (the exact inverse).
template <typename T, typename S>
void accel_inverse(const T* p, const S* n, T* f) {
  using std::sqrt;
  T g[3];
  for (int i = 0; i < 3; ++i) {
    const T y = n[i] / p[Kax + i] - p[axo + i];
    g[i] = T(2.0) * y / (T(1.0) + sqrt(T(1.0) + T(4.0) * p[K2ax + i] * y));
  }
  f[0] = g[0];
  f[1] = g[1] - p[Eayx] * f[0];
  f[2] = g[2] - p[Eazx] * f[0] - p[Eazy] * f[1];
}

Eigen::Vector3d accel_output(const AccelCoefficients& c, const Eigen::Vector3d& f_mps2);
Eigen::Vector3d compensate_accel(const AccelCoefficients& c, const Eigen::Vector3d& n);

/// JSON object keyed by the canonical names; reading accepts the 9 without K2 (then 0) and
/// rejects unknown keys (InputError naming `source`).
AccelCoefficients accel_coefficients_from_json(const nlohmann::json& j, std::string_view source);

}  // namespace fogcal

template <>
struct nlohmann::adl_serializer<fogcal::AccelCoefficients> {
  template <typename Json>
  static void to_json(Json& j, const fogcal::AccelCoefficients& c) {
    j = Json::object();
    for (std::size_t i = 0; i < c.v.size(); ++i) {
      j[std::string(fogcal::kAccelCoefficientNames[i])] = c.v[i];
    }
  }
  template <typename Json>
  static void from_json(const Json& j, fogcal::AccelCoefficients& c) {
    c = fogcal::accel_coefficients_from_json(nlohmann::json(j), "JSON");
  }
};
