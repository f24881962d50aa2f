/// @file
/// Renderings of the experiment planner (calib/planner.hpp): the table of the bound against
/// dwell time per attitude set, its JSON, the per-coefficient CSV and the log-log figure (one
/// panel per group: scale factor ppm, bias deg/h, misalignment arcsec; one line per attitude
/// set, the target as a dashed line).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "fogcal/calib/planner.hpp"
#include "fogcal/report/figure.hpp"

namespace fogcal::report {

/// Per attitude set: dwell, experiment time, worst K (ppm), worst bias (deg/h) against a
/// constant bias and against the experiment's average, the wander over the horizon, worst
/// misalignment (arcsec), and whether the target is met; a plain-text table with a note on
/// the bias columns.
std::string plan_table(const calib::PlanResult& r);

/// site, preset, noise (datasheet figures), transition_s, target, and per set: name,
/// attitudes, points [{dwell_s, experiment_h, scale_factor_ppm, bias_dph,
/// misalignment_arcsec, bias_vs_experiment_dph, bias_wander_dph, gyro_bias (per axis, as
/// calibrate's), meets_target, std: {Kgx.. wzo}}], dwell_reaching_target_s (null when
/// not reached), limiting_term; horizon_h.
nlohmann::ordered_json plan_json(const calib::PlanResult& r);

/// One row per set per dwell: set,dwell_s,experiment_s, then the 12 bounds (canonical names,
/// the coefficients' units; the misalignments gauge-fixed; wxo..wzo against a constant bias),
/// then bias_vs_experiment_dph and bias_wander_dph (worst axis).
std::string plan_csv(const calib::PlanResult& r);

/// Three log-log panels, bound against dwell time per set, targets dashed.
FigurePage plan_figure(const calib::PlanResult& r);

}  // namespace fogcal::report
