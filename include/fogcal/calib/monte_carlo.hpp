/// @file
/// Monte Carlo driver (algorithms.md §7): R independent runs of an estimator, in parallel with
/// TBB, each run r with its own seeds derived from the master seed and r (core/seed.hpp):
///
///   run seed  s_r = derive_seed(master, r)
///   noise     derive_seed(s_r, 0)   - simulated scenario: a fresh noise realisation
///   estimator derive_seed(s_r, 1)   - swarm seeds
///   bootstrap derive_seed(s_r, 2)   - data file: resampling of the positions (optional)
///
/// Results are stored by run index, so the output is identical whatever the thread count.
/// Statistics per coefficient: mean, std (n - 1), RMSE and relative error |mean - truth| /
/// |truth| against the truth when it is known. The library never prints: progress goes to a
/// callback, called from worker threads under a lock.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "fogcal/model/coefficients.hpp"
#include "fogcal/model/static_positions.hpp"
#include "fogcal/sim/static_simulator.hpp"

namespace fogcal::calib {

/// Where each run's data comes from: a simulated scenario (fresh noise per run) or one data set
/// (optionally bootstrapped over positions).
struct MonteCarloSource {
  std::optional<StaticSimOptions> scenario;  ///< its seed is replaced per run
  std::optional<StaticPositions> data;
  std::optional<Coefficients> truth;  ///< scenario: defaults to scenario->truth
  bool bootstrap = false;             ///< data mode: resample positions with replacement
};

/// What one estimator run returns.
struct RunOutput {
  Coefficients estimate;
  double indicator = 0.0;        ///< final indicator (or cost), NaN when not applicable
  std::int64_t evaluations = 0;  ///< objective / residual evaluations
  int iterations = 0;            ///< cycles or LM steps
  std::array<bool, kNumCoefficients> at_bound{};  ///< swarms: held by the search box
};

/// An estimator: data of the run and its seed -> estimate. Must be thread-safe (it is called
/// concurrently on different runs).
using Estimator = std::function<RunOutput(const StaticPositions& data, std::uint64_t seed)>;
/// Progress: runs done, runs total.
using ProgressCallback = std::function<void(int done, int total)>;

struct MonteCarloOptions {
  int runs = 100;
  std::uint64_t seed = 1;
  int threads = 0;        ///< 0 = TBB's default (all cores)
  void validate() const;  ///< OptionError naming the field
};

struct CoefficientStats {
  std::array<double, kNumCoefficients> mean{};
  std::array<double, kNumCoefficients> std{};                ///< sample std (n - 1)
  std::array<double, kNumCoefficients> rmse{};               ///< against the truth; NaN without one
  std::array<double, kNumCoefficients> relative_error{};     ///< |mean - truth| / |truth|
  std::array<double, kNumCoefficients> at_bound_fraction{};  ///< runs held by the box
};

/// Statistics of a set of estimates (truth optional).
CoefficientStats coefficient_stats(const std::vector<Coefficients>& estimates,
                                   const std::optional<Coefficients>& truth);

struct MonteCarloResult {
  std::vector<RunOutput> runs;  ///< by run index
  CoefficientStats stats;
  std::optional<Coefficients> truth;
  double wall_s = 0.0;
  double evaluations_per_run = 0.0;
  std::vector<Coefficients> estimates() const;
};

/// The data of run `index` (simulation or bootstrap), exactly as run_monte_carlo sees it.
StaticPositions monte_carlo_data(const MonteCarloSource& source, std::uint64_t master_seed,
                                 int index);
/// Seed handed to the estimator in run `index`.
std::uint64_t monte_carlo_estimator_seed(std::uint64_t master_seed, int index);

MonteCarloResult run_monte_carlo(const MonteCarloSource& source, const Estimator& estimator,
                                 const MonteCarloOptions& options,
                                 const ProgressCallback& progress = {});

}  // namespace fogcal::calib
