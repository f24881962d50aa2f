/// @file
/// Rendering of the Monte Carlo study: JSON, the Table 3 tables and the figures.
///
/// Tables, one per topic (scale factors, biases, misalignments with their observable sums),
/// one row per coefficient and method: mean - truth, std, RMSE against the truth, the
/// Cramér-Rao bound, RMSE/CRLB and the share of runs held by the search box, in display units
/// (scale factors in ppm of the truth, biases in deg/h, misalignments in µrad).
///
/// Figures (paper Figs. 1-3, redrawn to show the answer): per coefficient one panel, per method
/// a box plot of the estimate errors (estimate - truth) over the runs beside the runs
/// themselves as a strip, the Cramér-Rao band ±1σ (grey) across the panel, each method's ±RMSE
/// as short lines, the search-box edges (dashed, swarms; "off scale" when far outside the
/// data) and the runs held by the box as open markers with their share written above.
/// Fig. 4: phase-1 indicator vs iteration, current-swarm best. Methods keep their colour and
/// marker everywhere (report/figure_style.hpp).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "fogcal/calib/mcs_study.hpp"
#include "fogcal/noise/noise_model_file.hpp"
#include "fogcal/report/document.hpp"
#include "fogcal/report/figure.hpp"

namespace fogcal::report {

/// The gyro noise model as JSON (per-axis datasheet keys, the bias model, jitter) and as one
/// line of text.
nlohmann::ordered_json noise_json(const GyroNoiseOptions& noise);
std::string noise_text(const GyroNoiseOptions& noise);

/// How coefficient `i` is shown: value * scale in `unit` (scale factors: ppm of `truth`).
struct DisplayUnit {
  double scale = 1.0;
  std::string unit;
};
DisplayUnit display_unit(int coefficient, const Coefficients& truth);

/// JSON: truth, preset, crlb, observability, scenario, methods.<name>.{parameters, std, rmse,
/// relative_error, observable, evaluations_per_run, wall_s}.
nlohmann::ordered_json mcs_study_json(const calib::McsStudyResult& r);

/// The study's description and its three tables (see the file comment) at heading `level`.
void add_mcs_tables(Document& doc, const calib::McsStudyResult& r, int level);
/// The same as Markdown on its own.
std::string table3_markdown(const calib::McsStudyResult& r);

/// (file stem, figure) pairs: fig1_scale_factors, fig2_biases, fig3_misalignments (each stem +
/// `suffix`), and fig4_indicator when traces were run. `study` names the set-up in titles.
std::vector<std::pair<std::string, FigurePage>> mcs_figures(const calib::McsStudyResult& r,
                                                            const std::string& suffix = "",
                                                            const std::string& study = "");

/// Every file write_mcs_figures would create in `dir` (for checking before the computation).
std::vector<std::filesystem::path> mcs_figure_paths(const std::filesystem::path& dir,
                                                    bool with_traces,
                                                    const std::string& suffix = "");

/// Writes all figures (CSV, .gp, PNG) into `dir`.
void write_mcs_figures(const calib::McsStudyResult& r, const std::filesystem::path& dir, bool force,
                       const std::string& suffix = "", const std::string& study = "");

}  // namespace fogcal::report
