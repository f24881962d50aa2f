/// @file
/// Standard artificial fish swarm algorithm, "SAFSA" (Li Xiaolei 2002; algorithms.md §3), in
/// minimisation form.
///
/// Distances, Visual and Step live in the *scaled* space: each dimension divided by the box
/// half-width h, so the box is [-1, 1]^D whatever the units **[choice]**. A fish at X_i (absolute
/// units) with value f_i:
///
///   prey:        up to try_number times X_j = X_i + Visual * h ⊙ U(-1,1)^D; the first with
///                f(X_j) < f_i gives X_i' = X_i + rand * Step * (X_j - X_i) / |X_j - X_i|_s;
///                if none, random move
///   swarm:       X_c = centre of the n_f neighbours (|X_j - X_i|_s < Visual); if f(X_c) < f_i
///                and n_f / N < δ (not crowded) step toward X_c as above, else prey
///   follow:      X_b = best neighbour; if f_b < f_i and n_f / N < δ step toward X_b, else prey
///   random move: X_i' = X_i + Visual * h ⊙ U(-1,1)^D
///
/// Each fish evaluates swarm and follow from the same X_i and takes the better candidate (even
/// if worse than f_i); the bulletin (RunTracker) keeps the best ever. Fish move in index order
/// and see the already-moved neighbours (asynchronous update) **[choice]**. Every candidate is
/// clipped into the box (Bounds::clip) before it is evaluated. The behaviours are in safsa.cpp
/// (declared in src/optim/detail/safsa_behaviours.hpp); the run loop is the swarm driver's.
#pragma once

#include <cstdint>

#include "fogcal/optim/problem.hpp"

namespace fogcal::optim {

struct SafsaOptions {
  /// Swarm size N.
  int fish = 50;
  /// Visual, the sight radius, in scaled units (1 = the box half-width).
  double visual = 0.5;
  /// Step, the largest move, in scaled units.
  double step = 0.2;
  /// Crowd factor δ in (0, 1): a neighbourhood holding at least δ N fish is crowded.
  double crowd_factor = 0.618;
  /// Prey attempts before the random move.
  int try_number = 5;
  StopCriteria stop{.max_evaluations = 0, .max_iterations = 60};
  std::uint64_t seed = 1;

  void validate() const;  ///< OptionError naming the field
};

/// Runs SAFSA. Deterministic for a given seed.
OptimResult safsa(const Problem& problem, const SafsaOptions& options);

}  // namespace fogcal::optim
