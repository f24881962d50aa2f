#include "fogcal/sim/attitudes.hpp"

#include <charconv>
#include <cmath>
#include <random>
#include <string>

#include <fmt/format.h>
#include <Eigen/Geometry>

#include "fogcal/core/error.hpp"
#include "fogcal/core/seed.hpp"
#include "fogcal/geo/units.hpp"
#include "fogcal/io/attitudes_csv.hpp"

namespace fogcal {

namespace {

// Face-up attitudes (roll, pitch) putting +z, -z, +y, -y, +x, -x of the body up.
constexpr double kFaces[6][2] = {{0, 0}, {180, 0}, {0, 90}, {0, -90}, {-90, 0}, {90, 0}};

std::vector<Attitude> cube(std::initializer_list<double> headings) {
  std::vector<Attitude> out;
  for (const auto& f : kFaces) {
    for (double h : headings) out.push_back({f[0], f[1], h});
  }
  return out;
}

}  // namespace

std::vector<Attitude> cube_attitudes_24() {
  return cube({0.0, 90.0, 180.0, 270.0});
}

std::vector<Attitude> cube_attitudes_12() {
  return cube({0.0, 90.0});
}

std::vector<Attitude> random_attitudes(int count, std::uint64_t seed) {
  if (count < 1) throw_option_error("positions", "random:N needs N >= 1");
  Rng rng(seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  std::vector<Attitude> out;
  for (int i = 0; i < count; ++i) {
    // A normalised 4-D Gaussian is a uniformly distributed unit quaternion.
    Eigen::Quaterniond q(n01(rng), n01(rng), n01(rng), n01(rng));
    q.normalize();
    out.push_back(attitude_from_dcm(q.toRotationMatrix()));
  }
  return out;
}

std::vector<Attitude> attitudes_from_spec(std::string_view spec, std::uint64_t seed) {
  if (spec == "24") return cube_attitudes_24();
  if (spec == "12") return cube_attitudes_12();
  if (spec.substr(0, 7) == "random:") {
    const std::string_view digits = spec.substr(7);
    int n = 0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), n);
    if (ec != std::errc() || end != digits.data() + digits.size() || n < 1 || n > 100000) {
      throw_option_error("positions",
                         fmt::format("'{}': expected random:N with N a whole number", spec));
    }
    return random_attitudes(n, seed);
  }
  return read_attitudes_csv(std::filesystem::path(std::string(spec)));
}

}  // namespace fogcal
