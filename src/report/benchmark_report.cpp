#include "fogcal/report/benchmark_report.hpp"

#include <cmath>
#include <iterator>
#include <string>
#include <utility>

#include <fmt/format.h>

#include "fogcal/core/json_file.hpp"

namespace fogcal::report {

nlohmann::ordered_json benchmark_json(const optim::BenchmarkStudyResult& r) {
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
                    {"median", finite_or_null(m.median_error[k])},
                    {"q1", finite_or_null(m.q1_error[k])},
                    {"q3", finite_or_null(m.q3_error[k])}});
    }
    jm["milestones"] = ms;
    jm["final_mean"] = finite_or_null(m.final_mean);
    jm["final_std"] = finite_or_null(m.final_std);
    jm["success_rate"] = m.success_rate;
    jm["expected_evaluations_to_target"] = finite_or_null(m.expected_evaluations_to_target);
    jm["mean_seconds"] = m.mean_seconds;
    auto errors = nlohmann::ordered_json::array();
    for (double e : m.final_errors) errors.push_back(finite_or_null(e));
    jm["final_errors"] = errors;
    methods.push_back(jm);
  }
  j["methods"] = methods;
  return j;
}

std::string benchmark_table(const optim::BenchmarkStudyResult& r) {
  std::string out;
  fmt::format_to(
      std::back_inserter(out),
      "{} (D = {}), {} runs per method, {} evaluations per run, population {}, seed {}\n",
      r.problem_name, r.options.dim, r.options.runs, r.max_evaluations, r.options.population,
      r.options.seed);
  fmt::format_to(std::back_inserter(out),
                 "error = best f - known minimum ({}); success: error <= {:g}\n\n", r.known_minimum,
                 r.options.target);
  fmt::format_to(std::back_inserter(out), "median error [q1, q3] at evaluation milestones\n");
  fmt::format_to(std::back_inserter(out), "{:>6} {:>9}", "budget", "evals");
  for (const auto& m : r.methods) fmt::format_to(std::back_inserter(out), " {:>30}", m.method);
  fmt::format_to(std::back_inserter(out), "\n");
  for (std::size_t k = 0; k < r.milestone_fractions.size(); ++k) {
    fmt::format_to(std::back_inserter(out), "{:>5.0f}% {:>9}", 100.0 * r.milestone_fractions[k],
                   r.methods.front().milestone_evaluations[k]);
    for (const auto& m : r.methods) {
      fmt::format_to(
          std::back_inserter(out), " {:>30}",
          fmt::format("{:.3e} [{:.2e}, {:.2e}]", m.median_error[k], m.q1_error[k], m.q3_error[k]));
    }
    fmt::format_to(std::back_inserter(out), "\n");
  }
  fmt::format_to(std::back_inserter(out), "\n{:<8} {:>12} {:>12} {:>9} {:>14} {:>10}\n", "method",
                 "final mean", "final std", "success", "ERT (evals)", "s / run");
  for (const auto& m : r.methods) {
    fmt::format_to(std::back_inserter(out),
                   "{:<8} {:>12.4e} {:>12.4e} {:>8.1f}% {:>14} {:>10.4f}\n", m.method, m.final_mean,
                   m.final_std, 100.0 * m.success_rate,
                   std::isfinite(m.expected_evaluations_to_target)
                       ? fmt::format("{:.0f}", m.expected_evaluations_to_target)
                       : std::string("-"),
                   m.mean_seconds);
  }
  return out;
}

}  // namespace fogcal::report
