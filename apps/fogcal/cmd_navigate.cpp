// fogcal navigate: re-navigate an IMU log with one or several coefficient sets (one reading of
// the log) and report the positioning errors with the linear model's prediction (paper §5).
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cli_options.hpp"
#include "cli_progress.hpp"
#include "commands.hpp"
#include "fogcal/core/output_file.hpp"
#include "fogcal/io/reference_csv.hpp"
#include "fogcal/judge/log_verdict.hpp"
#include "fogcal/report/nav_figures.hpp"
#include "fogcal/report/nav_report.hpp"
#include "input_flags.hpp"

namespace fogcal::cli {

namespace {

struct NavigateArgs {
  std::string imu, reference, out, json, plot;
  InputFlags input;
  std::vector<std::string> coefficients;
  nav::NavigateOptions o;
  bool no_prediction = false, force = false;
  ProgressFlags progress;
};

void run(NavigateArgs& a) {
  const report::NavigatePlotPaths plot = report::navigate_plot_paths(a.plot);
  declare_outputs({a.out, a.json},
                  a.plot.empty() ? std::vector<std::string>() : plot.images(!a.reference.empty()),
                  a.force);
  if (!a.out.empty() && a.coefficients.size() > 1) {
    throw_option_error("--out", "writes one trajectory: give one coefficient set");
  }
  const auto reader =
      map_axes(open_imu_reader(a.imu, a.input.format, a.input.delimited()), a.input.axes());
  const std::vector<judge::CoefficientSet> sets = judge::read_coefficient_sets(a.coefficients);
  std::optional<TrajectoryLog> ref;
  if (!a.reference.empty()) ref = read_reference_csv(a.reference);
  a.o.keep_trajectory = !a.plot.empty() && ref;
  fmt::print(stderr, "{}: samples at {} s, {} coefficient set(s){}\n", a.imu, reader->header().dt_s,
             sets.size(), ref ? ", reference " + a.reference : std::string());
  std::optional<ReferenceCsvWriter> out;
  if (!a.out.empty()) out.emplace(a.out, a.force, true, true);
  report::ProgressReporter progress(stderr, a.progress.options());
  const judge::LogVerdict v = judge::navigate_sets(
      *reader, sets, a.o, ref ? &*ref : nullptr, !a.no_prediction,
      [&](std::size_t, const TrajectoryPoint& p) {
        if (out) out->write(p);
      },
      progress.fraction("navigate"));
  progress.finish();
  fmt::print("{}\n{}\n{}", v.runs.front().alignment.summary(), v.runs.front().summary(),
             report::navigate_sets_text(v, sets));
  if (const std::string w = v.runs.front().gap_warning(); !w.empty()) {
    fmt::print(stderr, "warning: {}\n", w);
  }
  if (out) out->commit();
  if (!a.json.empty()) {
    const std::string first = a.coefficients.empty() ? "" : a.coefficients.front();
    const auto j = report::navigate_sets_json(v, sets, {a.imu, first, a.reference});
    write_text_file(a.json, j.dump(2) + "\n", a.force);
  }
  if (a.plot.empty()) return;
  for (const auto& p :
       report::write_navigate_figures(v, sets, ref ? &*ref : nullptr, plot, a.force)) {
    fmt::print("wrote {}\n", p.string());
  }
}

}  // namespace

void register_navigate(CLI::App& app) {
  auto a = std::make_shared<NavigateArgs>();
  CLI::App* sub = app.add_subcommand(
      "navigate",
      "Navigate an IMU log with one or several coefficient sets (one reading of the "
      "log) and report the positioning errors with the linear model's prediction");
  sub->add_option("IMU", a->imu, "IMU log")->required()->check(CLI::ExistingFile);
  a->input.add(*sub);
  a->input.add_axes_map(*sub);
  sub->add_option("--coefficients", a->coefficients,
                  "Coefficients JSON files, comma-separated (required for raw outputs); a "
                  "recalibration result also gives its covariance")
      ->delimiter(',')
      ->check(CLI::ExistingFile);
  add_enum(*sub, "--align", a->o.alignment.method, nav::kAlignmentMethodNames, "Alignment");
  sub->add_option("--align-s", a->o.alignment.align_s, "Alignment window, s")
      ->capture_default_str();
  sub->add_option("--reference", a->reference,
                  "Reference CSV t_s,lat_deg,lon_deg,h_m[,...] (GNSS/DGPS or truth): errors "
                  "against it; without it, against the start position")
      ->check(CLI::ExistingFile);
  add_position_option(*sub, "--position", a->o.initial_position,
                      "Initial LAT_DEG LON_DEG H_M (default: the log header)");
  sub->add_option("--max-duration-s", a->o.max_duration_s, "Stop after this long (0 = whole log)");
  sub->add_option("--output-interval-s", a->o.output_interval_s, "Trajectory/error interval, s")
      ->capture_default_str();
  sub->add_option("--max-gap", a->o.max_gap_s,
                  "Longest gap in the log integrated across without --on-gap bridge, s (default "
                  "0: 5 sample intervals)")
      ->capture_default_str();
  add_enum(*sub, "--on-gap", a->o.on_gap, nav::kOnGapNames,
           "At a longer gap: refuse the log, or bridge it (integrate across with the gap's time "
           "step, with a warning)");
  sub->add_flag("--no-prediction", a->no_prediction,
                "Skip the linear model (12 extra navigations of the first set)");
  sub->add_option("--out", a->out, "Trajectory CSV to write (one set; reference CSV layout)");
  sub->add_option("--json", a->json, "Summary JSON to write");
  sub->add_option("--plot", a->plot,
                  "Error figure F.png or F.svg (and F_trajectory.png|svg with --reference)");
  sub->add_flag("--force", a->force, "Overwrite existing outputs");
  a->progress.add(*sub);
  sub->callback([a] { run(*a); });
}

}  // namespace fogcal::cli
