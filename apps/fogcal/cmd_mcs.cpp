// fogcal mcs: the paper's simulated Monte Carlo study (Table 3, Figs. 1-4) with the Cramer-Rao
// bound beside every estimator (calib/mcs_study.hpp).
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "commands.hpp"
#include "fogcal/calib/mcs_study.hpp"
#include "fogcal/core/error.hpp"
#include "fogcal/core/output_file.hpp"
#include "fogcal/report/figure.hpp"
#include "fogcal/report/mcs_report.hpp"
#include "fogcal/report/progress_bar.hpp"

namespace fogcal::cli {

namespace {

struct McsArgs {
  std::string scenario;
  std::string methods = "nafsa,oafsa,safsa,lm";
  int runs = 100;
  std::uint64_t seed = 1;
  int threads = 0;
  std::string indicator;
  std::string phases;
  int max_cycles = 0;
  bool no_traces = false;
  std::string traces;
  std::string json;
  std::string table;
  std::string plots;
  bool force = false;
};

std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

void run(const McsArgs& a, const CLI::App& sub) {
  calib::McsStudyOptions o;
  if (!a.scenario.empty()) o = calib::read_mcs_scenario(a.scenario);
  // Command-line flags given explicitly override the scenario file.
  if (sub.count("--methods") || a.scenario.empty()) o.methods = split_list(a.methods);
  if (sub.count("--runs") || a.scenario.empty()) o.runs = a.runs;
  if (sub.count("--seed") || a.scenario.empty()) o.seed = a.seed;
  o.threads = a.threads;
  if (!a.indicator.empty()) o.three_phase.indicator = parse_indicator(a.indicator, "--indicator");
  if (!a.phases.empty()) o.three_phase.mode = calib::parse_phase_mode(a.phases, "--phases");
  if (a.max_cycles > 0) o.three_phase.max_cycles = a.max_cycles;
  if (!a.traces.empty()) o.trace_methods = split_list(a.traces);
  if (a.no_traces) o.trace_methods.clear();
  o.validate();

  // Every output path is checked before the computation.
  for (const std::string& p : {a.json, a.table}) {
    if (!p.empty()) check_output_path(p, a.force);
  }
  if (!a.plots.empty()) {
    if (!report::gnuplot_available()) throw_input_error("--plots", 0, "gnuplot is not on PATH");
    std::filesystem::create_directories(a.plots);
    for (const auto& p : report::mcs_figure_paths(a.plots, !o.trace_methods.empty())) {
      check_output_path(p, a.force);
    }
  }

  std::unique_ptr<report::ProgressBar> bar;
  std::string current;
  const calib::McsStudyResult r =
      calib::run_mcs_study(o, [&](const std::string& method, int done, int total) {
        if (method != current) {
          if (bar) std::fputs(bar->finish().c_str(), stderr);
          bar = std::make_unique<report::ProgressBar>(method);
          current = method;
        }
        const std::string s = bar->update(done, total);
        if (!s.empty()) std::fputs(s.c_str(), stderr);
      });
  if (bar) std::fputs(bar->finish().c_str(), stderr);

  const std::string table = report::table3_markdown(r);
  fmt::print("{}", table);
  if (!a.json.empty()) write_text_file(a.json, report::mcs_study_json(r).dump(2) + "\n", a.force);
  if (!a.table.empty()) write_text_file(a.table, table, a.force);
  if (!a.plots.empty()) report::write_mcs_figures(r, a.plots, a.force);
}

}  // namespace

void register_mcs(CLI::App& app) {
  auto args = std::make_shared<McsArgs>();
  auto* sub = app.add_subcommand(
      "mcs",
      "The paper's simulated Monte Carlo study: Table 3 per method with the Cramer-Rao bound, "
      "Figs. 1-4");
  sub->add_option(
         "--scenario", args->scenario,
         "Scenario JSON (truth, preset, lat_deg, dwell_s, attitudes, noise, ...); default: "
         "paper Table 4 sensor, 24 positions, 45.7 deg N, 300 s, truth = paper preset")
      ->check(CLI::ExistingFile);
  sub->add_option("--methods", args->methods,
                  "Comma-separated: nafsa, oafsa, safsa, lm, turntable, pso, de, cmaes, ...")
      ->capture_default_str();
  sub->add_option("--runs", args->runs, "Monte Carlo runs")->capture_default_str();
  sub->add_option("--seed", args->seed, "Master seed")->capture_default_str();
  sub->add_option("--threads", args->threads, "Worker threads (0 = all cores)")
      ->capture_default_str();
  sub->add_option("--indicator", args->indicator, "sigma (default, paper) | rms");
  sub->add_option("--phases", args->phases, "paper (default) | joint");
  sub->add_option("--max-cycles", args->max_cycles, "Three-phase cycle cap (default 3)");
  sub->add_option(
      "--traces", args->traces,
      "Fig. 4: methods whose phase-1 convergence is traced (default safsa,oafsa,nafsa)");
  sub->add_flag("--no-traces", args->no_traces, "Skip the Fig. 4 convergence traces");
  sub->add_option("--json", args->json, "Write the study JSON here");
  sub->add_option("--table", args->table, "Write the Table 3 markdown here");
  sub->add_option("--plots", args->plots, "Write Figs. 1-4 (PNG + CSV + .gp) into this folder");
  sub->add_flag("--force", args->force, "Overwrite existing output files");
  sub->callback([args, sub] { run(*args, *sub); });
}

}  // namespace fogcal::cli
