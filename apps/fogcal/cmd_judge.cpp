// fogcal judge: which coefficient set navigates better, with what confidence -- R noise
// realisations of a trajectory simulated with the true coefficients, each navigated with every
// set (judge/judge.hpp).
#include <cmath>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cli_options.hpp"
#include "cli_progress.hpp"
#include "commands.hpp"
#include "fogcal/core/output_file.hpp"
#include "fogcal/judge/judge.hpp"
#include "fogcal/report/judge_report.hpp"

namespace fogcal::cli {

namespace {

const CLI::Validator kPositiveRate(
    [](std::string& text) {
      char* end = nullptr;
      const double v = std::strtod(text.c_str(), &end);
      const bool ok = end != text.c_str() && *end == '\0' && std::isfinite(v) && v > 0.0;
      return ok ? std::string() : "'" + text + "' is not a sample rate (a positive number of Hz)";
    },
    "HZ");

struct JudgeArgs {
  std::string trajectory = "static24h", truth, json, plot;
  std::vector<std::string> coefficients;
  double static_hours = judge::kStaticHours, rate_hz = 0.0;
  bool force = false;
  NoiseFlags noise;
  ProgressFlags progress;
  judge::JudgeOptions o;
};

void run(JudgeArgs& a, const CLI::App& sub) {
  declare_outputs({a.json}, {a.plot}, a.force);
  a.o.trajectory = judge::judge_trajectory(a.trajectory, a.static_hours, a.rate_hz);
  a.o.truth = read_coefficients(a.truth);
  a.o.simulation.gyro_noise = a.noise.options(sub);
  const std::vector<judge::CoefficientSet> sets = judge::read_coefficient_sets(a.coefficients);
  report::ProgressReporter progress(stderr, a.progress.options());
  const judge::JudgeResult r = judge::judge(a.o, sets, progress.counter("judge: realisations"));
  progress.finish();
  fmt::print("{}", report::judge_text(r));
  if (!a.json.empty()) {
    write_text_file(a.json, report::judge_json(r).dump(2) + "\n", a.force);
    fmt::print("wrote {}\n", a.json);
  }
  if (!a.plot.empty()) {
    report::write_figure(
        report::judge_figure(r, fmt::format("fogcal judge: {}, {} realisations",
                                            report::gnuplot_literal(r.trajectory), r.runs)),
        a.plot, a.force);
    fmt::print("wrote {}\n", report::figure_files(a.plot).image.string());
  }
}

}  // namespace

void register_judge(CLI::App& app) {
  auto a = std::make_shared<JudgeArgs>();
  CLI::App* sub = app.add_subcommand(
      "judge",
      "Which coefficient set navigates better, with what confidence: R noise "
      "realisations of a trajectory with the true coefficients, each navigated with "
      "every set (and with the truth: the noise floor)");
  sub->add_option("--trajectory", a->trajectory,
                  "static24h (the bench, --static-hours of navigation after a 600 s alignment), "
                  "lake, or a segments JSON file")
      ->capture_default_str();
  sub->add_option("--truth", a->truth, "The triad's true ('now') coefficients JSON")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--coefficients", a->coefficients, "Coefficient sets to judge, comma-separated")
      ->required()
      ->delimiter(',')
      ->check(CLI::ExistingFile);
  sub->add_option("--runs", a->o.runs, "Noise realisations")->capture_default_str();
  sub->add_option("--seed", a->o.seed, "Master seed (realisation r: derived from it and r)")
      ->capture_default_str();
  sub->add_option("--threads", a->o.threads, "Threads (0 = all cores)")->capture_default_str();
  sub->add_option("--static-hours", a->static_hours, "static24h: navigation hours")
      ->capture_default_str();
  sub->add_option("--rate-hz", a->rate_hz, "Sample rate override, Hz (default: the trajectory's)")
      ->check(kPositiveRate);  // 0 or -5 would silently mean "the trajectory's rate"
  a->noise.add(*sub, "of the simulated triad");
  sub->add_option("--json", a->json, "Verdict JSON to write");
  sub->add_option("--plot", a->plot, "Figure F.png or F.svg (with F.csv and F.gp beside it)");
  sub->add_flag("--force", a->force, "Overwrite existing outputs");
  a->progress.add(*sub);
  sub->callback([a, sub] { run(*a, *sub); });
}

}  // namespace fogcal::cli
