/// @file
/// pagmo2 peers through fogcal's bounded-problem contract (algorithms.md §6): PSO, DE, SADE,
/// CMA-ES (force_bounds = true), ABC, GWO, xNES.
///
/// The user problem is wrapped in a pagmo user-defined problem whose fitness goes through the
/// same RunTracker as our swarms: it counts every call, clips the candidate into the box,
/// keeps the best ever and writes the log. The algorithm is evolved once, for
///   generations = max_iterations, or max_evaluations / evaluations_per_generation + 1
///                 when only an evaluation budget is set,
/// with evaluations_per_generation = population (ABC: 2 x population, employed + onlooker
/// bees). A log row is written after the initial population and after every
/// evaluations_per_generation calls ("an iteration" for a peer). The evaluation budget, target
/// and stagnation are enforced from inside the fitness: the call that would exceed
/// max_evaluations is not made, and pagmo's evolve is abandoned. pagmo's own ftol / xtol stops
/// are disabled (0) so that every method stops on the same criteria. Pagmo seeds are 32-bit:
/// derived from the 64-bit seed by SplitMix64.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "fogcal/optim/problem.hpp"

namespace fogcal::optim {

struct PagmoOptions {
  /// pso | de | sade | cmaes | abc | gwo | xnes
  std::string algorithm = "pso";
  /// Population, at least the registry's min_population (pagmo's constraints: de, cmaes, xnes
  /// >= 5, sade >= 7, others >= 2).
  int population = 50;
  StopCriteria stop{.max_evaluations = 0, .max_iterations = 60};
  std::uint64_t seed = 1;

  void validate() const;  ///< OptionError naming the field
};

/// The algorithm names PagmoOptions accepts: the registry's pagmo2 entries (registry.hpp).
std::vector<std::string> pagmo_algorithms();

/// Runs one pagmo2 algorithm on `problem`. Deterministic for a given seed.
OptimResult pagmo_peer(const Problem& problem, const PagmoOptions& options);

}  // namespace fogcal::optim
