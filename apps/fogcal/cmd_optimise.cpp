// fogcal optimise: R independent runs of each optimiser on a benchmark function; prints the
// median / IQR of the error at evaluation milestones, final mean / std, success rate and expected
// running time to the target (statistics computed in optim/benchmark_study.hpp).
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli_options.hpp"
#include "commands.hpp"
#include "fogcal/core/output_file.hpp"
#include "fogcal/optim/benchmark_study.hpp"

namespace fogcal::cli {

namespace {

struct OptimiseArgs {
  optim::BenchmarkStudyOptions study;
  std::string json;
  bool force = false;
};

/// JSON number, or null when not finite (JSON has no infinity).
nlohmann::ordered_json number(double v) {
  if (!std::isfinite(v)) return nullptr;
  return v;
}

nlohmann::ordered_json to_json(const optim::BenchmarkStudyResult& r) {
  nlohmann::ordered_json j;
  j["function"] = r.options.function;
  j["problem"] = r.problem_name;
  j["dim"] = r.options.dim;
  j["known_minimum"] = r.known_minimum;
  j["runs"] = r.options.runs;
  j["max_evaluations"] = r.max_evaluations;
  j["population"] = r.options.population;
  j["seed"] = r.options.seed;
  j["target"] = r.options.target;
  j["error"] = "best ever f - known minimum";
  auto methods = nlohmann::ordered_json::array();
  for (const auto& m : r.methods) {
    nlohmann::ordered_json jm;
    jm["method"] = m.method;
    auto ms = nlohmann::ordered_json::array();
    for (std::size_t k = 0; k < m.milestone_evaluations.size(); ++k) {
      ms.push_back({{"fraction", r.milestone_fractions[k]},
                    {"evaluations", m.milestone_evaluations[k]},
                    {"median", number(m.median_error[k])},
                    {"q1", number(m.q1_error[k])},
                    {"q3", number(m.q3_error[k])}});
    }
    jm["milestones"] = ms;
    jm["final_mean"] = number(m.final_mean);
    jm["final_std"] = number(m.final_std);
    jm["success_rate"] = m.success_rate;
    jm["expected_evaluations_to_target"] = number(m.expected_evaluations_to_target);
    jm["mean_seconds"] = m.mean_seconds;
    auto errors = nlohmann::ordered_json::array();
    for (double e : m.final_errors) errors.push_back(number(e));
    jm["final_errors"] = errors;
    methods.push_back(jm);
  }
  j["methods"] = methods;
  return j;
}

void print_table(const optim::BenchmarkStudyResult& r) {
  fmt::print("{} (D = {}), {} runs per method, {} evaluations per run, population {}, seed {}\n",
             r.problem_name, r.options.dim, r.options.runs, r.max_evaluations, r.options.population,
             r.options.seed);
  fmt::print("error = best f - known minimum ({}); success: error <= {:g}\n\n", r.known_minimum,
             r.options.target);
  fmt::print("median error [q1, q3] at evaluation milestones\n");
  fmt::print("{:>6} {:>9}", "budget", "evals");
  for (const auto& m : r.methods) fmt::print(" {:>30}", m.method);
  fmt::print("\n");
  for (std::size_t k = 0; k < r.milestone_fractions.size(); ++k) {
    fmt::print("{:>5.0f}% {:>9}", 100.0 * r.milestone_fractions[k],
               r.methods.front().milestone_evaluations[k]);
    for (const auto& m : r.methods) {
      fmt::print(" {:>30}", fmt::format("{:.3e} [{:.2e}, {:.2e}]", m.median_error[k], m.q1_error[k],
                                        m.q3_error[k]));
    }
    fmt::print("\n");
  }
  fmt::print("\n{:<8} {:>12} {:>12} {:>9} {:>14} {:>10}\n", "method", "final mean", "final std",
             "success", "ERT (evals)", "s / run");
  for (const auto& m : r.methods) {
    fmt::print("{:<8} {:>12.4e} {:>12.4e} {:>8.1f}% {:>14} {:>10.4f}\n", m.method, m.final_mean,
               m.final_std, 100.0 * m.success_rate,
               std::isfinite(m.expected_evaluations_to_target)
                   ? fmt::format("{:.0f}", m.expected_evaluations_to_target)
                   : std::string("-"),
               m.mean_seconds);
  }
}

void run(const OptimiseArgs& a) {
  declare_outputs({a.json}, {}, a.force);  // fail before the runs, not after
  const optim::BenchmarkStudyResult r = optim::run_benchmark_study(a.study);
  print_table(r);
  if (!a.json.empty()) {
    write_text_file(a.json, to_json(r).dump(2) + "\n", a.force);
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
