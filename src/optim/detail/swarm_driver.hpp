/// @file
/// The run every fish swarm shares (algorithms.md §6), so that nafsa.cpp, safsa.cpp and
/// oafsa.cpp hold only their behaviours. One run:
///
///   engine SwarmRng(seed), tracker RunTracker(problem, stop), swarm S(run, options)
///   initialise                           iteration 0, then one log row
///   while no budget is met:
///     begin_iteration; iterate           the swarm's behaviours for one iteration
///     log row (current swarm's best)
///     after_log                          optional: e.g. OAFSA's secondary initialisation
///   BudgetExhausted (the call that would exceed max_evaluations is not made):
///     a last, partial log row; stop reason max_evaluations (or target_reached)
///
/// A swarm type S is constructed from (SwarmRun&, const Options&) and must not draw random
/// numbers or evaluate in its constructor: the draws start with initialise(), in the same order
/// for a given seed whatever the caller.
#pragma once

#include <algorithm>
#include <concepts>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "fogcal/optim/problem.hpp"
#include "optim/detail/random.hpp"
#include "optim/detail/run_tracker.hpp"

namespace fogcal::optim::detail {

/// The engine and the evaluation tracker of one run.
struct SwarmRun {
  SwarmRun(const Problem& problem, const StopCriteria& stop, std::uint64_t seed)
      : rng(seed), tracker(problem, stop) {}
  SwarmRng rng;
  RunTracker tracker;
};

/// What the driver asks of a swarm.
template <typename S>
concept Swarm = requires(S& s, const S& cs) {
  s.initialise();  ///< the initial swarm, evaluated (iteration 0)
  s.iterate();     ///< one iteration of the behaviours
  { cs.current_best() } -> std::convertible_to<double>;  ///< +inf while the swarm is empty
};

/// A swarm with a hook after each iteration's log row (OAFSA's restarts).
template <typename S>
concept SwarmWithAfterLog = Swarm<S> && requires(S& s) {
  s.after_log();
};

/// Runs swarm S on `problem` with `options` (fields stop, seed) and returns the result named
/// `method`. Options are validated by the caller.
template <Swarm S, typename Options>
OptimResult run_swarm(const Problem& problem, const Options& options, std::string method) {
  SwarmRun run(problem, options.stop, options.seed);
  S swarm(run, options);
  RunTracker& tracker = run.tracker;
  bool exhausted = false;
  try {
    swarm.initialise();
    tracker.log_row(swarm.current_best());
    while (!tracker.should_stop()) {
      tracker.begin_iteration();
      swarm.iterate();
      tracker.log_row(swarm.current_best());
      if constexpr (SwarmWithAfterLog<S>) swarm.after_log();
    }
  } catch (const BudgetExhausted&) {
    exhausted = true;
    tracker.log_partial(swarm.current_best());
  }
  return tracker.finish(std::move(method), exhausted);
}

/// The smallest value, +infinity when there is none (a swarm not yet initialised).
inline double min_value(const std::vector<double>& f) {
  return f.empty() ? std::numeric_limits<double>::infinity()
                   : *std::min_element(f.begin(), f.end());
}

/// The initial swarm of NAFSA and SAFSA: n_fish positions uniform in the box, drawn fish by fish
/// and dimension by dimension, each evaluated once drawn. f is +infinity until evaluated, so a
/// budget cut short leaves the unevaluated fish out of the current best.
inline void initialise_uniform(SwarmRng& rng, RunTracker& tracker, int n_fish,
                               std::vector<Eigen::VectorXd>& x, std::vector<double>& f) {
  const Bounds& bounds = tracker.problem().bounds();
  const int d = bounds.dim();
  x.assign(static_cast<std::size_t>(n_fish), Eigen::VectorXd(d));
  f.assign(static_cast<std::size_t>(n_fish), std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < x.size(); ++i) {
    for (int k = 0; k < d; ++k) x[i][k] = uniform(rng, bounds.lower[k], bounds.upper[k]);
    bounds.clip(x[i]);
    f[i] = tracker.evaluate(x[i]);
  }
}

}  // namespace fogcal::optim::detail
