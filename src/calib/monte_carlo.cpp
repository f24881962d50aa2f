#include "fogcal/calib/monte_carlo.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>

#include <fmt/format.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "fogcal/core/error.hpp"
#include "fogcal/core/seed.hpp"

namespace fogcal::calib {

void MonteCarloOptions::validate() const {
  if (runs < 1) throw_option_error("runs", fmt::format("must be at least 1, got {}", runs));
  if (threads < 0) throw_option_error("threads", fmt::format("must be >= 0, got {}", threads));
}

std::vector<Coefficients> MonteCarloResult::estimates() const {
  std::vector<Coefficients> e;
  e.reserve(runs.size());
  for (const auto& r : runs) e.push_back(r.estimate);
  return e;
}

CoefficientStats coefficient_stats(const std::vector<Coefficients>& estimates,
                                   const std::optional<Coefficients>& truth) {
  CoefficientStats s;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double n = static_cast<double>(estimates.size());
  for (std::size_t i = 0; i < kNumCoefficients; ++i) {
    double sum = 0.0;
    for (const auto& e : estimates) sum += e.v[i];
    const double mean = n > 0 ? sum / n : nan;
    double ss = 0.0, se = 0.0;
    for (const auto& e : estimates) {
      ss += (e.v[i] - mean) * (e.v[i] - mean);
      if (truth) se += (e.v[i] - truth->v[i]) * (e.v[i] - truth->v[i]);
    }
    s.mean[i] = mean;
    s.std[i] = n > 1 ? std::sqrt(ss / (n - 1)) : nan;
    s.rmse[i] = truth && n > 0 ? std::sqrt(se / n) : nan;
    s.relative_error[i] =
        truth && truth->v[i] != 0.0 ? std::abs(mean - truth->v[i]) / std::abs(truth->v[i]) : nan;
  }
  return s;
}

StaticPositions monte_carlo_data(const MonteCarloSource& source, std::uint64_t master_seed,
                                 int index) {
  const std::uint64_t run_seed = derive_seed(master_seed, static_cast<std::uint64_t>(index));
  if (source.scenario) {
    StaticSimOptions sim = *source.scenario;
    sim.seed = derive_seed(run_seed, 0);
    return simulate_static(sim).positions;
  }
  if (!source.data) throw_option_error("source", "neither a scenario nor a data set given");
  if (!source.bootstrap) return *source.data;
  Rng rng(derive_seed(run_seed, 2));
  const int m = source.data->size();
  std::uniform_int_distribution<int> pick(0, m - 1);
  std::vector<int> rows(static_cast<std::size_t>(m));
  for (auto& r : rows) r = pick(rng);
  return source.data->select(rows);
}

std::uint64_t monte_carlo_estimator_seed(std::uint64_t master_seed, int index) {
  return derive_seed(derive_seed(master_seed, static_cast<std::uint64_t>(index)), 1);
}

MonteCarloResult run_monte_carlo(const MonteCarloSource& source, const Estimator& estimator,
                                 const MonteCarloOptions& options,
                                 const ProgressCallback& progress) {
  options.validate();
  if (!source.scenario && !source.data) {
    throw_option_error("source", "give a simulated scenario or a data set");
  }
  if (source.scenario) source.scenario->validate();
  if (!estimator) throw_option_error("estimator", "no estimator given");

  MonteCarloResult res;
  res.truth = source.truth;
  if (!res.truth && source.scenario) res.truth = source.scenario->truth;
  res.runs.resize(static_cast<std::size_t>(options.runs));

  std::mutex progress_mutex;
  int done = 0;
  const auto t0 = std::chrono::steady_clock::now();
  auto body = [&](int r) {
    const StaticPositions data = monte_carlo_data(source, options.seed, r);
    res.runs[static_cast<std::size_t>(r)] =
        estimator(data, monte_carlo_estimator_seed(options.seed, r));
    if (progress) {
      std::lock_guard<std::mutex> lock(progress_mutex);
      ++done;
      progress(done, options.runs);
    }
  };
  const int threads =
      options.threads > 0 ? options.threads : tbb::this_task_arena::max_concurrency();
  tbb::task_arena arena(threads);
  arena.execute([&] { tbb::parallel_for(0, options.runs, [&](int r) { body(r); }); });
  res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  double evals = 0.0;
  for (const auto& r : res.runs) evals += static_cast<double>(r.evaluations);
  res.evaluations_per_run = evals / options.runs;
  res.stats = coefficient_stats(res.estimates(), res.truth);
  for (std::size_t i = 0; i < kNumCoefficients; ++i) {
    int held = 0;
    for (const auto& r : res.runs) held += r.at_bound[i] ? 1 : 0;
    res.stats.at_bound_fraction[i] = static_cast<double>(held) / options.runs;
  }
  return res;
}

}  // namespace fogcal::calib
