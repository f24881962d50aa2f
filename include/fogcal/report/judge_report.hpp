/// @file
/// Rendering of a navigation verdict (judge/judge.hpp): its JSON, its tables, its text summary
/// and its figure.
///
/// JSON (`fogcal judge --json`): trajectory, duration_s, rate_hz, runs, seed, alignment,
/// error_reference, wall_s, sets [{name, source, coefficients (the 12 gyro coefficients),
/// covariance_from, final_error_m, max_error_m, final_north_m, final_east_m (each {mean, std,
/// p5, p50, p95}), predicted_final_error_m {mean, std}, noise_free_final_error_m,
/// noise_free_final_north_m, noise_free_final_east_m, runs_final_error_m [...]}], pairwise
/// [{a, b, p_a_better, ci95 [low, high], median_difference_m}], linear_model {at, steps, H}.
///
/// Figure (static): horizontal, North and East error against time, per set the median over
/// the realisations, the truth's 5-95 % band (the noise floor) behind them, and the final
/// errors per set as box plots beside the realisations. Moving: the DGPS track, the horizontal
/// error against the distance travelled, North and East against time, the final errors. Units on
/// every axis; sets keep their colour (report/figure_style.hpp).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "fogcal/judge/judge.hpp"
#include "fogcal/report/document.hpp"
#include "fogcal/report/figure.hpp"

namespace fogcal::report {

nlohmann::ordered_json judge_json(const judge::JudgeResult& r);

/// The unit the verdict is shown in: nmi for static runs (the paper's Table 5), m otherwise.
struct LengthUnit {
  double metres = 1.0;
  std::string name = "m";
};
LengthUnit judge_unit(const judge::JudgeResult& r);

/// Per set: final error mean ± std and 5/50/95 %, max error median, the linear model's
/// prediction ± its propagated std, the noise-free error.
Table judge_table(const judge::JudgeResult& r);
/// Final North and East errors per set (mean ± std), for the lake run's Table 6.
Table judge_north_east_table(const judge::JudgeResult& r);
/// P(row ends closer than column) over the realisations, with the 95 % interval.
Table judge_pairwise_table(const judge::JudgeResult& r);

/// A few lines for the terminal: per set the final error, per pair P(a better).
std::string judge_text(const judge::JudgeResult& r);

/// See the file comment.
FigurePage judge_figure(const judge::JudgeResult& r, const std::string& title);
/// Small multiples: per set its own horizontal error band (5-95 %) and median, the truth's
/// median dashed for reference, one y scale for all.
FigurePage judge_sets_figure(const judge::JudgeResult& r, const std::string& title);

}  // namespace fogcal::report
