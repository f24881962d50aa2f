/// @file
/// Attitudes CSV: header `roll_deg,pitch_deg,yaw_deg` (optionally `position`), one attitude per
/// row, PSINS Euler convention (geo/attitude.hpp). Errors name file:line:column.
#pragma once

#include <filesystem>
#include <vector>

#include "fogcal/geo/attitude.hpp"

namespace fogcal {

std::vector<Attitude> read_attitudes_csv(const std::filesystem::path& path);

}  // namespace fogcal
