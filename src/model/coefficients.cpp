#include "fogcal/model/coefficients.hpp"

#include "fogcal/model/imu_coefficients.hpp"

#include <cmath>

#include <fmt/format.h>
#include <Eigen/LU>
#include <nlohmann/json.hpp>

#include "fogcal/core/error.hpp"
#include "fogcal/core/json_file.hpp"
#include "fogcal/core/output_file.hpp"

namespace fogcal {

std::string_view coefficient_unit(int index) {
  if (index <= Kgz) return "out/(deg/h)";
  if (index <= wzo) return "deg/h";
  return "rad";
}

int coefficient_index(std::string_view name) {
  for (int i = 0; i < kNumCoefficients; ++i) {
    if (kCoefficientNames[static_cast<std::size_t>(i)] == name) return i;
  }
  return -1;
}

std::array<int, 6> category_indices(Category c, int* count) {
  switch (c) {
    case Category::scale_factor:
      *count = 3;
      return {Kgx, Kgy, Kgz, 0, 0, 0};
    case Category::bias:
      *count = 3;
      return {wxo, wyo, wzo, 0, 0, 0};
    case Category::misalignment:
      *count = 6;
      return {Egxy, Egxz, Egyx, Egyz, Egzx, Egzy};
  }
  *count = 0;
  return {};
}

Eigen::Matrix3d Coefficients::K() const {
  return Eigen::Vector3d(v[Kgx], v[Kgy], v[Kgz]).asDiagonal();
}

Eigen::Vector3d Coefficients::w0_dph() const {
  return {v[wxo], v[wyo], v[wzo]};
}

Eigen::Matrix3d Coefficients::E() const {
  Eigen::Matrix3d e;
  e << 1.0, v[Egxy], v[Egxz], v[Egyx], 1.0, v[Egyz], v[Egzx], v[Egzy], 1.0;
  return e;
}

Coefficients Coefficients::ideal(double k) {
  Coefficients c;
  c[Kgx] = c[Kgy] = c[Kgz] = k;
  return c;
}

Coefficients Coefficients::paper_preset() {
  Coefficients c;
  c.v = {643.50373651, 645.62852456, 645.17583651,  // K, bit*h/deg
         0.01562779,   0.03213767,   0.02793626,    // w0, deg/h
         0.00099183,   0.00010717,   -0.00037044,   // Egxy Egxz Egyx
         0.00014048,   0.00010505,   -0.00041586};  // Egyz Egzx Egzy
  return c;
}

void Coefficients::validate(std::string_view source) const {
  for (int i = 0; i < kNumCoefficients; ++i) {
    if (!std::isfinite(v[static_cast<std::size_t>(i)])) {
      throw_input_error(source, 0,
                        fmt::format("coefficient '{}' is not a finite number",
                                    kCoefficientNames[static_cast<std::size_t>(i)]));
    }
  }
  for (int i = Kgx; i <= Kgz; ++i) {
    if (!(v[static_cast<std::size_t>(i)] > 0.0)) {
      throw_input_error(source, 0,
                        fmt::format("scale factor '{}' must be positive, got {}",
                                    kCoefficientNames[static_cast<std::size_t>(i)],
                                    v[static_cast<std::size_t>(i)]));
    }
  }
  if (std::abs(E().determinant()) < 1e-6) {
    throw_input_error(source, 0, "misalignment matrix E is singular");
  }
}

Coefficients coefficients_from_json(const nlohmann::json& j, std::string_view source) {
  if (!j.is_object()) throw_input_error(source, 0, "expected a JSON object of the 12 coefficients");
  Coefficients c;
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (coefficient_index(it.key()) < 0) {
      throw_input_error(source, 0,
                        fmt::format("unknown coefficient '{}' (expected Kgx Kgy Kgz wxo wyo wzo "
                                    "Egxy Egxz Egyx Egyz Egzx Egzy)",
                                    it.key()));
    }
  }
  for (int i = 0; i < kNumCoefficients; ++i) {
    const std::string name(kCoefficientNames[static_cast<std::size_t>(i)]);
    auto it = j.find(name);
    if (it == j.end()) throw_input_error(source, 0, fmt::format("missing coefficient '{}'", name));
    if (!it->is_number()) {
      throw_input_error(source, 0, fmt::format("coefficient '{}' must be a number", name));
    }
    c[i] = it->get<double>();
  }
  c.validate(source);
  return c;
}

Coefficients read_coefficients(const std::filesystem::path& path) {
  return read_imu_coefficients(path).gyro;  // every form a coefficients file can take
}

void write_coefficients(const std::filesystem::path& path, const Coefficients& c, bool force) {
  const nlohmann::ordered_json j = c;
  write_text_file(path, j.dump(2) + "\n", force);
}

}  // namespace fogcal
