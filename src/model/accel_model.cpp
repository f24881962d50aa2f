#include "fogcal/model/accel_model.hpp"

#include <fmt/format.h>

#include "fogcal/core/error.hpp"

namespace fogcal {

std::string_view accel_coefficient_unit(int i) {
  if (i <= Kaz) return "out/(m/s^2)";
  if (i <= azo) return "m/s^2";
  if (i <= Eazy) return "rad";
  return "1/(m/s^2)";
}

AccelCoefficients AccelCoefficients::ideal(double k) {
  AccelCoefficients c;
  c[Kax] = c[Kay] = c[Kaz] = k;
  return c;
}

void AccelCoefficients::validate(std::string_view source) const {
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i])) {
      throw_input_error(
          source, 0,
          fmt::format("accelerometer coefficient '{}' is not finite", kAccelCoefficientNames[i]));
    }
  }
  for (int i = Kax; i <= Kaz; ++i) {
    if (!(v[static_cast<std::size_t>(i)] > 0.0)) {
      throw_input_error(source, 0,
                        fmt::format("accelerometer scale factor '{}' must be positive, got {}",
                                    kAccelCoefficientNames[static_cast<std::size_t>(i)],
                                    v[static_cast<std::size_t>(i)]));
    }
  }
}

Eigen::Vector3d accel_output(const AccelCoefficients& c, const Eigen::Vector3d& f) {
  Eigen::Vector3d n;
  accel_forward(c.data(), f.data(), n.data());
  return n;
}

Eigen::Vector3d compensate_accel(const AccelCoefficients& c, const Eigen::Vector3d& n) {
  Eigen::Vector3d f;
  accel_inverse(c.data(), n.data(), f.data());
  return f;
}

AccelCoefficients accel_coefficients_from_json(const nlohmann::json& j, std::string_view source) {
  if (!j.is_object())
    throw_input_error(source, 0, "expected a JSON object of accelerometer coefficients");
  AccelCoefficients c;
  for (auto it = j.begin(); it != j.end(); ++it) {
    int idx = -1;
    for (std::size_t i = 0; i < kAccelCoefficientNames.size(); ++i) {
      if (kAccelCoefficientNames[i] == it.key()) idx = static_cast<int>(i);
    }
    if (idx < 0) {
      throw_input_error(source, 0,
                        fmt::format("unknown accelerometer coefficient '{}' (expected Kax Kay Kaz "
                                    "axo ayo azo Eayx Eazx Eazy [K2ax K2ay K2az])",
                                    it.key()));
    }
    if (!it->is_number()) {
      throw_input_error(source, 0,
                        fmt::format("accelerometer coefficient '{}' must be a number", it.key()));
    }
    c[idx] = it->get<double>();
  }
  for (int i = Kax; i <= Eazy; ++i) {
    if (!j.contains(std::string(kAccelCoefficientNames[static_cast<std::size_t>(i)]))) {
      throw_input_error(source, 0,
                        fmt::format("missing accelerometer coefficient '{}'",
                                    kAccelCoefficientNames[static_cast<std::size_t>(i)]));
    }
  }
  c.validate(source);
  return c;
}

}  // namespace fogcal
