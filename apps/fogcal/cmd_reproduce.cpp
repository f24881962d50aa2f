// fogcal reproduce: the paper's whole study in one command, one report with figures.
#include <filesystem>
#include <memory>

#include <fmt/format.h>

#include "cli_progress.hpp"
#include "commands.hpp"
#include "fogcal/core/output_file.hpp"
#include "fogcal/geo/units.hpp"
#include "fogcal/report/reproduce.hpp"

namespace fogcal::cli {

namespace {

struct ReproduceArgs {
  std::string out = "fogcal-report";
  report::ReproduceOptions options;
  bool force = false;
  ProgressFlags progress;
};

void run(ReproduceArgs& a) {
  a.options.validate();
  a.options.command_line = invocation();
  // Check every output before the long computation: nothing half-written, nothing overwritten;
  // the folder appears, whole, when the command succeeded (with --force: in one swap).
  create_report_folder(a.out, report::reproduction_outputs(a.out), a.force);
  report::ProgressReporter progress(stderr, a.progress.options());
  const report::ReproduceResult r = report::run_reproduction(a.options, progress.staged());
  progress.stage("writing the report");
  report::write_reproduction(r, a.out, a.force);
  progress.finish();
  fmt::print(
      "fogcal reproduce: {} Monte Carlo runs, {} navigation realisations, seed {}, {:.1f} s\n",
      r.table3.runs, r.static24h.runs, r.options.seed, r.wall_s);
  fmt::print("Table 5 (24 h static, final error mean +- std, nmi):");
  for (const auto& s : r.static24h.sets) {
    fmt::print(" {} {:.2f}+-{:.2f}", s.name, s.final_error_m.mean / units::kNauticalMile,
               s.final_error_m.std / units::kNauticalMile);
  }
  fmt::print("\nTable 6 (lake, final error mean +- std, m):");
  for (const auto& s : r.lake.sets) {
    fmt::print(" {} {:.0f}+-{:.0f}", s.name, s.final_error_m.mean, s.final_error_m.std);
  }
  fmt::print("\nreport: {0}/report.md, {0}/report.html\n", a.out);
}

}  // namespace

void register_reproduce(CLI::App& app) {
  auto a = std::make_shared<ReproduceArgs>();
  report::ReproduceOptions& o = a->options;
  CLI::App* sub = app.add_subcommand(
      "reproduce",
      "The paper's whole study on built-in defaults: Table 3 with the CRLB (paper set-up and a "
      "drifted truth), Figs. 1-4, the 24 h static (Table 5, Fig. 6) and lake (Table 6, Fig. 7) "
      "navigation verdicts over noise realisations; report.md, report.html, results.json");
  sub->add_option("--out", a->out, "Output folder")->capture_default_str();
  sub->add_option("--runs", o.runs, "Monte Carlo runs per Table 3 study")->capture_default_str();
  sub->add_option("--nav-runs", o.nav_runs, "Noise realisations per navigation experiment")
      ->capture_default_str();
  sub->add_option("--seed", o.seed, "Master seed")->capture_default_str();
  sub->add_option("--threads", o.threads, "Threads (0 = all cores)")->capture_default_str();
  sub->add_flag("--quick", o.quick,
                "12 Table 3 runs, 5 navigation realisations, no sample-rate check");
  sub->add_option("--static-hours", o.static_hours, "Static navigation time, h (the paper: 24)")
      ->capture_default_str();
  sub->add_option("--static-rate-hz", o.static_rate_hz,
                  "Sample rate of the static Monte Carlo, Hz (the bench log: 100)")
      ->capture_default_str();
  sub->add_flag("--force", a->force, "Overwrite existing outputs");
  a->progress.add(*sub);
  sub->callback([a] { run(*a); });
}

}  // namespace fogcal::cli
