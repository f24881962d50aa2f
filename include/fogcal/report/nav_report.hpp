/// @file
/// JSON of navigation runs.
#pragma once

#include <nlohmann/json.hpp>

#include "fogcal/nav/navigate.hpp"

namespace fogcal::report {

/// The summary keys: alignment {method, roll_deg, pitch_deg, yaw_deg, lat_est_deg, samples},
/// initial_position {lat_deg, lon_deg, h_m}, duration_s, samples, final/max/rms_position_error_m,
/// final_north_error_m, final_east_error_m, final_position_error_nmi, error_reference, wall_s.
nlohmann::ordered_json navigate_json(const nav::NavigateResult& r);

}  // namespace fogcal::report
