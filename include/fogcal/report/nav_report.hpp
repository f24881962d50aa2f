/// @file
/// JSON and text of navigation runs (`fogcal navigate`).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "fogcal/judge/log_verdict.hpp"
#include "fogcal/nav/error_sensitivity.hpp"
#include "fogcal/nav/navigate.hpp"

namespace fogcal::report {

/// The summary keys: alignment {method, roll_deg, pitch_deg, yaw_deg, lat_est_deg, samples},
/// initial_position {lat_deg, lon_deg, h_m}, duration_s, samples, final/max/rms_position_error_m,
/// final_north_error_m, final_east_error_m, final_position_error_nmi, error_reference, wall_s.
nlohmann::ordered_json navigate_json(const nav::NavigateResult& r);

/// The linear error model (nav/error_sensitivity.hpp) as {note, at (the coefficients it was
/// measured at), steps (the forward-difference steps), H_m_per_unit {name: [North, East]}}.
nlohmann::ordered_json sensitivity_json(const nav::ErrorSensitivity& s, const std::string& note);

/// The files a navigation read: keys imu, coefficients (the first set's file), reference.
struct NavigateInputs {
  std::string imu, coefficients, reference;
};

/// Several sets on one log: the first set's summary keys at the top (as navigate_json), then
/// sets [{name, source, covariance_from, <summary keys>, predicted_final_error_m {mean, std}}],
/// linear_model (sensitivity_json) when predicted, and the inputs' keys.
nlohmann::ordered_json navigate_sets_json(const judge::LogVerdict& v,
                                          const std::vector<judge::CoefficientSet>& sets,
                                          const NavigateInputs& inputs = {});

/// One line per set: final, max, North, East and the prediction ± its propagated std.
std::string navigate_sets_text(const judge::LogVerdict& v,
                               const std::vector<judge::CoefficientSet>& sets);

}  // namespace fogcal::report
