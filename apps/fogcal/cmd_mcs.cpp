// fogcal mcs: the simulated Monte Carlo study (Table 3, Figs. 1-4) with the Cramer-Rao bound
// beside every estimator (calib/mcs_study.hpp).
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cli_options.hpp"
#include "cli_progress.hpp"
#include "commands.hpp"
#include "fogcal/calib/mcs_study.hpp"
#include "fogcal/core/output_file.hpp"
#include "fogcal/report/mcs_report.hpp"
#include "swarm_flags.hpp"

namespace fogcal::cli {

namespace {

struct McsArgs {
  std::string scenario, json, table, plots;
  bool no_traces = false, force = false;
  NoiseFlags noise;
  ProgressFlags progress;
  calib::McsStudyOptions o;
};

void run(McsArgs& a, const CLI::App& sub) {
  calib::McsStudyOptions o = a.o;
  if (!a.scenario.empty()) {
    // The file first, then every flag given explicitly on the command line.
    o = calib::read_mcs_scenario(a.scenario, a.o);
    if (sub.count("--methods")) o.methods = a.o.methods;
    if (sub.count("--runs")) o.runs = a.o.runs;
    if (sub.count("--seed")) o.seed = a.o.seed;
    if (sub.count("--truth")) o.truth_mode = a.o.truth_mode;
    apply_given_swarm_flags(sub, a.o.estimators.three_phase, o.estimators.three_phase);
  }
  // The noise flags are one model: any one given replaces the scenario's noise as a whole.
  if (a.scenario.empty() || a.noise.given(sub)) o.scenario.noise = a.noise.options(sub);
  if (a.no_traces) o.trace_methods.clear();
  o.validate();
  std::vector<std::string> outputs{a.json, a.table};
  if (!a.plots.empty()) {
    require_gnuplot();
    create_output_folder(a.plots);
    for (const auto& p : report::mcs_figure_paths(a.plots, !o.trace_methods.empty())) {
      outputs.push_back(p.string());
    }
  }
  declare_outputs(outputs, {}, a.force);  // every output checked before the computation
  report::ProgressReporter progress(stderr, a.progress.options());
  const calib::McsStudyResult r = calib::run_mcs_study(o, progress.staged_counter());
  progress.finish();
  const std::string table = report::table3_markdown(r);
  fmt::print("{}", table);
  if (!a.json.empty()) write_text_file(a.json, report::mcs_study_json(r).dump(2) + "\n", a.force);
  if (!a.table.empty()) write_text_file(a.table, table, a.force);
  if (!a.plots.empty()) report::write_mcs_figures(r, a.plots, a.force);
}

}  // namespace

void register_mcs(CLI::App& app) {
  auto a = std::make_shared<McsArgs>();
  auto* sub = app.add_subcommand(
      "mcs",
      "Simulated Monte Carlo study: Table 3 per method with RMSE, the fraction held by the "
      "search box and the Cramer-Rao bound, Figs. 1-4");
  sub->add_option(
         "--scenario", a->scenario,
         "Scenario JSON (truth, preset, prior, box, lat_deg, dwell_s, attitudes, noise, "
         "nafsa, ...); default: the paper's Table 4 sensor, 24 positions, 45.7 deg N, "
         "300 s, truth drawn from the prior. Flags given beside it win over the file (any noise "
         "flag replaces the file's noise as a whole)")
      ->check(CLI::ExistingFile);
  sub->add_option("--methods", a->o.methods, calib::estimator_choices())
      ->delimiter(',')
      ->check(CLI::IsMember(calib::estimator_names()));
  add_enum(*sub, "--truth", a->o.truth_mode, calib::kTruthModeNames,
           "Where the truth comes from: drawn from the prior around the preset, or = preset (the "
           "paper's set-up, the truth at the centre of every box)");
  sub->add_option("--runs", a->o.runs, "Monte Carlo runs")->capture_default_str();
  sub->add_option("--seed", a->o.seed, "Master seed")->capture_default_str();
  sub->add_option("--threads", a->o.threads, "Worker threads (0 = all cores)")
      ->capture_default_str();
  add_swarm_flags(*sub, a->o.estimators.three_phase, false);
  a->noise.add(*sub, "of the simulated triad (and of the bound)");
  sub->add_option("--traces", a->o.trace_methods,
                  "Fig. 4: methods whose phase-1 convergence is traced")
      ->delimiter(',');
  sub->add_flag("--no-traces", a->no_traces, "Skip the Fig. 4 convergence traces");
  sub->add_option("--json", a->json, "Write the study JSON here");
  sub->add_option("--table", a->table, "Write the Table 3 markdown here");
  sub->add_option("--plots", a->plots, "Write Figs. 1-4 (PNG + CSV + .gp) into this folder");
  sub->add_flag("--force", a->force, "Overwrite existing output files");
  a->progress.add(*sub);
  sub->callback([a, sub] { run(*a, *sub); });
}

}  // namespace fogcal::cli
