/// @file
/// Numeric constants shared by every module.
#pragma once

#include <limits>

namespace fogcal {

/// "Not available": a missing value in results and tables (written as null in JSON).
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace fogcal
