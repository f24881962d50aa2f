/// @file
/// Attitude sets for multi-position static data (conventions in geo/attitude.hpp).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "fogcal/geo/attitude.hpp"

namespace fogcal {

/// The 24 orientations of a cube: 6 faces up x 4 headings (0, 90, 180, 270 deg).
std::vector<Attitude> cube_attitudes_24();
/// A 12-position subset: each face up at headings 0 and 90 deg (determines all 12 coefficients
/// with known attitudes).
std::vector<Attitude> cube_attitudes_12();
/// `count` attitudes uniformly distributed over SO(3), seeded.
std::vector<Attitude> random_attitudes(int count, std::uint64_t seed);
/// "24" | "12" | "random:N" | an attitudes CSV file (io/attitudes_csv.hpp).
std::vector<Attitude> attitudes_from_spec(std::string_view spec, std::uint64_t seed);

}  // namespace fogcal
