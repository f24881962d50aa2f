/// @file
/// Rendering of the Monte Carlo study: JSON, the Table 3 markdown (per method: truth, mean,
/// relative error - K in ppm, the rest as plain ratios -, std, RMSE, CRLB, std/CRLB; plus the
/// observable misalignment sums), and the figures (paper Figs. 1-3: estimates over the runs;
/// Fig. 4: phase-1 indicator vs iteration, current-swarm best).
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "fogcal/calib/mcs_study.hpp"
#include "fogcal/noise/noise_model_file.hpp"
#include "fogcal/report/figure.hpp"

namespace fogcal::report {

/// The gyro noise model as JSON (per-axis datasheet keys, the bias model, jitter) and as one
/// line of text.
nlohmann::ordered_json noise_json(const GyroNoiseOptions& noise);
std::string noise_text(const GyroNoiseOptions& noise);

/// JSON: truth, preset, crlb, observability, scenario, methods.<name>.{parameters, std, rmse,
/// relative_error, observable, evaluations_per_run, wall_s}.
nlohmann::ordered_json mcs_study_json(const calib::McsStudyResult& r);

/// Markdown with one Table 3 per method.
std::string table3_markdown(const calib::McsStudyResult& r);

/// (file stem, figure) pairs: fig1_scale_factors, fig2_biases, fig3_misalignments,
/// fig4_indicator (the last only when traces were run).
std::vector<std::pair<std::string, Figure>> mcs_figures(const calib::McsStudyResult& r);

/// Every file write_mcs_figures would create in `dir` (for checking before the computation).
std::vector<std::filesystem::path> mcs_figure_paths(const std::filesystem::path& dir,
                                                    bool with_traces);

/// Writes all figures (CSV, .gp, PNG) into `dir`.
void write_mcs_figures(const calib::McsStudyResult& r, const std::filesystem::path& dir,
                       bool force);

}  // namespace fogcal::report
