/// @file
/// Positions CSV (docs/formats.md): header `position,dwell_s,Ngx,Ngy,Ngz`, one row per static
/// position with the mean output in output units; optional `start_s` (start of the dwell, s:
/// without it the dwells are taken as back to back in file order) and `roll_deg,pitch_deg,
/// yaw_deg` when the attitude is known (turntable data).
#pragma once

#include <filesystem>

#include "fogcal/model/static_positions.hpp"

namespace fogcal {

/// Reads and validates (>= 9 positions, positive dwell, finite values, unique labels).
StaticPositions read_positions_csv(const std::filesystem::path& path);
/// Writes with 17 significant digits (exact round trip). Atomic, refuses to overwrite without
/// force.
void write_positions_csv(const std::filesystem::path& path, const StaticPositions& positions,
                         bool force);
/// The CSV text itself.
std::string positions_csv_text(const StaticPositions& positions);

}  // namespace fogcal
