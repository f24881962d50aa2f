/// @file
/// `fogcal inspect`: per-position mean outputs and norms of a static data set and, given
/// coefficients, the compensated norm, each position's residual and the indicators sigma and
/// rms, as a text table and JSON {file, positions, quadric_rank, rows [...], sigma, rms,
/// coefficients}.
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "fogcal/model/coefficients.hpp"
#include "fogcal/model/static_positions.hpp"

namespace fogcal::report {

struct InspectReport {
  std::string text;
  nlohmann::ordered_json json;
};

/// `file` and `coefficients_file` name the inputs in both outputs; without coefficients the
/// compensated columns and the indicators are left out.
InspectReport inspect_report(const StaticPositions& p, const std::string& file,
                             const std::optional<Coefficients>& c,
                             const std::string& coefficients_file);

}  // namespace fogcal::report
