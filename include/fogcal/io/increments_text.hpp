/// @file
/// Text increments in the NED/FRD convention common to GNSS/INS post-processing tools:
/// one sample per line, 7 whitespace- (or comma-) separated numbers
///
///   t_s  dtheta_x dtheta_y dtheta_z (rad)  dv_x dv_y dv_z (m/s)
///
/// body frame Forward-Right-Down, t_s the end of the sample interval; '#' and '%' start
/// comment lines. Converted at the edge to fogcal's Right-Forward-Up body frame:
/// (R, F, U) = (y_FRD, x_FRD, -z_FRD). The sample interval is the first time step; steps must
/// stay within +-50 % of it (InputError naming file:line for gaps, non-increasing time, short
/// rows, non-finite values). Read as a stream (io/imu_reader.hpp).
#pragma once

#include <filesystem>
#include <string>

#include "fogcal/io/imu_log.hpp"

namespace fogcal {

/// Reads FRD increments into an RFU ImuLog.
ImuLog read_increments_text(const std::filesystem::path& path);
/// Writes the FRD text of an RFU ImuLog (17 significant digits), atomically.
void write_increments_text(const std::filesystem::path& path, const ImuLog& log, bool force);

}  // namespace fogcal
