// fogcal optimise: R independent runs of each optimiser on a benchmark function; prints the
// median / IQR of the error at evaluation milestones, final mean / std, success rate and expected
// running time to the target (statistics computed in optim/benchmark_study.hpp).
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cli_options.hpp"
#include "commands.hpp"
#include "fogcal/core/output_file.hpp"
#include "fogcal/optim/benchmark_study.hpp"
#include "fogcal/report/benchmark_report.hpp"

namespace fogcal::cli {

namespace {

struct OptimiseArgs {
  optim::BenchmarkStudyOptions study;
  std::string json;
  bool force = false;
};

void run(const OptimiseArgs& a) {
  declare_outputs({a.json}, {}, a.force);  // fail before the runs, not after
  const optim::BenchmarkStudyResult r = optim::run_benchmark_study(a.study);
  fmt::print("{}", report::benchmark_table(r));
  if (!a.json.empty()) {
    write_text_file(a.json, report::benchmark_json(r).dump(2) + "\n", a.force);
    fmt::print("wrote {}\n", a.json);
  }
}

}  // namespace

void register_optimise(CLI::App& app) {
  auto args = std::make_shared<OptimiseArgs>();
  auto& s = args->study;
  CLI::App* sub = app.add_subcommand(
      "optimise",
      "Compare the optimisers on a benchmark function: R independent runs per method, "
      "median/IQR of the error at evaluation milestones, success rate, ERT");
  sub->add_option(
         "--function", s.function,
         "sphere, ellipsoid, rosenbrock, rastrigin, ackley, griewank or cec2014-N (N = 1..30)")
      ->capture_default_str();
  sub->add_option("--dim", s.dim, "Dimension D (cec2014: 2, 10, 20, 30, 50, 100)")
      ->capture_default_str();
  sub->add_option("--methods", s.methods,
                  "Comma-separated: nafsa, oafsa, safsa, pso, de, sade, cmaes, abc, gwo, xnes")
      ->delimiter(',')
      ->capture_default_str();
  sub->add_option("--runs", s.runs, "Independent runs per method")->capture_default_str();
  sub->add_option("--max-evals", s.max_evaluations, "Evaluations per run (0 = 10000 D)")
      ->capture_default_str();
  sub->add_option("--population", s.population, "Fish / particles / individuals")
      ->capture_default_str();
  sub->add_option("--seed", s.seed, "Master seed; run r uses derive_seed(seed, r)")
      ->capture_default_str();
  sub->add_option("--target", s.target, "Success threshold on the error f - f*")
      ->capture_default_str();
  sub->add_option("--threads", s.threads, "Worker threads (0 = all); results do not depend on it")
      ->capture_default_str();
  sub->add_option("--shift-seed", s.shift_seed,
                  "Non-zero: move the optimum of the classical functions off the box centre")
      ->capture_default_str();
  sub->add_option("--json", args->json, "Write the statistics as JSON");
  sub->add_flag("--force", args->force, "Overwrite an existing output");
  sub->callback([args] { run(*args); });
}

}  // namespace fogcal::cli
