#include "fogcal/optim/benchmark_study.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "fogcal/core/error.hpp"
#include "fogcal/core/seed.hpp"
#include "fogcal/optim/benchmark_functions.hpp"
#include "fogcal/optim/optimiser.hpp"
#include "fogcal/optim/registry.hpp"

namespace fogcal::optim {

void BenchmarkStudyOptions::validate() const {
  if (dim < 1) throw_option_error("dim", fmt::format("{} must be at least 1", dim));
  (void)make_benchmark_problem(function, dim, shift_seed);  // names "function" / "dim"
  if (methods.empty()) throw_option_error("methods", "no method given");
  for (const auto& m : methods) {
    const MethodInfo& info = find_method(m, "methods");
    if (info.needs_residuals) {
      throw_option_error("methods", fmt::format("'{}' needs residuals, which benchmark functions "
                                                "do not have",
                                                m));
    }
    require_population(info, population);
  }
  if (runs < 1) throw_option_error("runs", fmt::format("{} must be at least 1", runs));
  if (max_evaluations < 0) throw_option_error("max-evals", "must be >= 0 (0 = 10000 D)");
  if (population < 2) throw_option_error("population", "must be at least 2");
  if (budget() < population) {
    throw_option_error("max-evals",
                       fmt::format("budget {} is below the population {}", budget(), population));
  }
  if (!std::isfinite(target) || target < 0.0)
    throw_option_error("target", "must be a finite number >= 0");
  if (threads < 0) throw_option_error("threads", "must be >= 0 (0 = all)");
}

std::vector<double> milestone_fractions() {
  std::vector<double> f{0.01, 0.02, 0.03, 0.05};
  for (int k = 1; k <= 10; ++k) f.push_back(0.1 * k);
  return f;
}

double quantile(std::vector<double> values, double q) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  const double pos = std::clamp(q, 0.0, 1.0) * static_cast<double>(values.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const auto hi = std::min(lo + 1, values.size() - 1);
  const double w = pos - static_cast<double>(lo);
  if (w == 0.0) return values[lo];
  return values[lo] + w * (values[hi] - values[lo]);
}

double error_at(const std::vector<LogEntry>& log, std::int64_t evaluations, double known_minimum) {
  if (log.empty()) return std::numeric_limits<double>::quiet_NaN();
  double best = log.front().best_ever;
  for (const auto& row : log) {
    if (row.evaluations > evaluations) break;
    best = row.best_ever;
  }
  return best - known_minimum;
}

namespace {

struct RunOutcome {
  std::vector<LogEntry> log;
  double final_error = 0.0;
  std::int64_t evaluations = 0;
  std::int64_t evaluations_to_target = -1;
  double seconds = 0.0;
};

}  // namespace

BenchmarkStudyResult run_benchmark_study(const BenchmarkStudyOptions& options) {
  options.validate();
  BenchmarkStudyResult result;
  result.options = options;
  result.max_evaluations = options.budget();
  result.milestone_fractions = milestone_fractions();
  {
    const Problem p = make_benchmark_problem(options.function, options.dim, options.shift_seed);
    result.problem_name = p.name();
    result.known_minimum = p.known_minimum;
  }
  const double fmin = result.known_minimum;
  const std::size_t n_methods = options.methods.size();
  const auto n_runs = static_cast<std::size_t>(options.runs);
  std::vector<RunOutcome> outcomes(n_methods * n_runs);

  auto one_run = [&](std::size_t index) {
    const std::size_t m = index / n_runs;
    const std::size_t r = index % n_runs;
    const Problem problem =
        make_benchmark_problem(options.function, options.dim, options.shift_seed);
    MethodOptions mo;
    mo.method = options.methods[m];
    mo.population = options.population;
    mo.stop = StopCriteria{};
    mo.stop.max_evaluations = result.max_evaluations;
    mo.stop.target = fmin + options.target;
    mo.seed = derive_seed(options.seed, r);
    const auto t0 = std::chrono::steady_clock::now();
    OptimResult res = optimise(problem, mo);
    const auto t1 = std::chrono::steady_clock::now();
    RunOutcome& out = outcomes[index];
    out.seconds = std::chrono::duration<double>(t1 - t0).count();
    out.final_error = res.best_f - fmin;
    out.evaluations = res.evaluations;
    for (const auto& row : res.log) {
      if (row.best_ever - fmin <= options.target) {
        out.evaluations_to_target = row.evaluations;
        break;
      }
    }
    out.log = std::move(res.log);
  };
  auto all_runs = [&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, outcomes.size(), 1),
                      [&](const tbb::blocked_range<std::size_t>& range) {
                        for (std::size_t i = range.begin(); i != range.end(); ++i) one_run(i);
                      });
  };
  if (options.threads > 0) {
    tbb::task_arena arena(options.threads);
    arena.execute(all_runs);
  } else {
    all_runs();
  }

  for (std::size_t m = 0; m < n_methods; ++m) {
    MethodStatistics st;
    st.method = options.methods[m];
    const RunOutcome* runs = &outcomes[m * n_runs];
    for (double frac : result.milestone_fractions) {
      const auto e = static_cast<std::int64_t>(
          std::llround(frac * static_cast<double>(result.max_evaluations)));
      std::vector<double> errors(n_runs);
      for (std::size_t r = 0; r < n_runs; ++r) errors[r] = error_at(runs[r].log, e, fmin);
      st.milestone_evaluations.push_back(e);
      st.median_error.push_back(quantile(errors, 0.5));
      st.q1_error.push_back(quantile(errors, 0.25));
      st.q3_error.push_back(quantile(errors, 0.75));
    }
    double sum = 0.0, seconds = 0.0, evaluations_used = 0.0;
    int successes = 0;
    for (std::size_t r = 0; r < n_runs; ++r) {
      st.final_errors.push_back(runs[r].final_error);
      sum += runs[r].final_error;
      seconds += runs[r].seconds;
      if (runs[r].evaluations_to_target >= 0) {
        ++successes;
        evaluations_used += static_cast<double>(runs[r].evaluations_to_target);
      } else {
        evaluations_used += static_cast<double>(runs[r].evaluations);
      }
    }
    st.final_mean = sum / static_cast<double>(n_runs);
    double ss = 0.0;
    for (double e : st.final_errors) ss += (e - st.final_mean) * (e - st.final_mean);
    st.final_std = n_runs > 1 ? std::sqrt(ss / static_cast<double>(n_runs - 1)) : 0.0;
    st.success_rate = static_cast<double>(successes) / static_cast<double>(n_runs);
    st.expected_evaluations_to_target =
        successes > 0 ? evaluations_used / successes : std::numeric_limits<double>::infinity();
    st.mean_seconds = seconds / static_cast<double>(n_runs);
    result.methods.push_back(std::move(st));
  }
  return result;
}

}  // namespace fogcal::optim
