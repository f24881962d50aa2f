// fogcal allan: noise identification from a static log -- Allan deviation with confidence
// intervals, the 5-term fit with bootstrap errors, JSON (a noise model file too), CSV, plot.
#include <memory>

#include <fmt/format.h>

#include "cli_options.hpp"
#include "cli_progress.hpp"
#include "commands.hpp"
#include "fogcal/report/allan_report.hpp"
#include "input_flags.hpp"

namespace fogcal::cli {

namespace {

struct AllanArgs {
  std::string file, coefficients;
  bool full_overlap = false, force = false;
  AllanInputOptions in;
  InputFlags input;
  report::AllanReportOptions o;
  report::AllanOutputs outputs;
  ProgressFlags progress;
};

void run(AllanArgs& a) {
  a.outputs.check(a.force);
  a.input.apply(a.in);
  if (!a.coefficients.empty()) {
    a.in.coefficients = read_coefficients(a.coefficients);
    a.in.coefficients_source = a.coefficients;
  }
  a.o.allan.overlap = a.full_overlap ? noise::AllanOverlap::full : noise::AllanOverlap::fast;
  a.o.validate();  // the library judges every value (a.in when reading)
  report::ProgressReporter progress(stderr, a.progress.options());
  AllanInput input = read_allan_input(a.file, a.in, progress.fraction("reading"));
  progress.finish();
  fmt::print("{}\n", input.summary());
  const report::AllanReport r =
      report::analyse_allan(std::move(input), a.o, progress.fraction("Allan deviation and fit"));
  progress.finish();
  fmt::print("{}{}", report::allan_console(r, a.o), a.outputs.write(r, a.force));
}

}  // namespace

void register_allan(CLI::App& app) {
  auto a = std::make_shared<AllanArgs>();
  CLI::App* sub = app.add_subcommand(
      "allan",
      "Noise identification from a static log: Allan deviation with confidence "
      "intervals, the IEEE 952 5-term fit (N, B, K, Q, R) with bootstrap errors; the "
      "JSON is also a --noise model file");
  sub->add_option("FILE", a->file,
                  "Static log: IMU CSV, PSINS .imu, PSINS binary, FRD increments, samples CSV or "
                  "delimited CSV")
      ->required()
      ->check(CLI::ExistingFile);
  a->input.add(*sub);
  a->input.add_axes_map(*sub);
  sub->add_option("--coefficients", a->coefficients,
                  "Coefficients JSON: compensate the gyro outputs to deg/h (needed for raw counts)")
      ->check(CLI::ExistingFile);
  add_enum(*sub, "--kind", a->o.allan.kind, noise::kAllanKindNames, "Deviation");
  sub->add_flag("--full-overlap", a->full_overlap,
                "Overlapping deviation at every cluster start (default: the fast strided mode)");
  sub->add_option("--per-decade", a->o.allan.per_decade, "Cluster times per decade (8..20)")
      ->capture_default_str();
  sub->add_option_function<std::string>(
      "--axes",
      [a](const std::string& s) {
        a->in.axes = parse_allan_axes(s);
        a->in.axes_explicit = true;
      },
      "Axes to analyse, comma-separated: gx,gy,gz,ax,ay,az (default: all the log has)");
  sub->add_option("--start", a->in.start_s, "Analyse from this time stamp on (s, the log's time)");
  sub->add_option("--end", a->in.end_s, "Analyse up to this time stamp (s, the log's time)");
  sub->add_option("--bootstrap", a->o.fit.bootstrap_replicates,
                  "Bootstrap replicates of the fit's errors (0 = naive errors, too small; >= 10)")
      ->capture_default_str();
  sub->add_option("--static-window", a->o.static_check.window_s,
                  "Window of the static check, s (shortened to give >= 10 windows)")
      ->capture_default_str();
  sub->add_option("--static-threshold", a->o.static_check.threshold_sigma,
                  "Static check: a window departs beyond this many robust spreads")
      ->capture_default_str();
  sub->add_option("--fit-tau-min", a->o.fit_tau_min_s,
                  "Fit only tau >= this (s): leave out what the power-law model does not describe");
  sub->add_option("--fit-tau-max", a->o.fit_tau_max_s, "Fit only tau <= this (s)");
  sub->add_option("--json", a->outputs.json,
                  "Write the report as JSON (also a --noise model file)");
  sub->add_option("--csv", a->outputs.csv, "Write axis,tau_s,adev,ci_low,ci_high,edf rows");
  sub->add_option("--plot", a->outputs.plot,
                  "Write the log-log plot (F.png or F.svg, with F.csv and F.gp beside it)");
  sub->add_flag("--force", a->force, "Overwrite existing outputs");
  sub->add_option("--seed", a->o.fit.seed, "Seed of the bootstrap")->capture_default_str();
  a->progress.add(*sub);
  sub->callback([a] { run(*a); });
}

}  // namespace fogcal::cli
