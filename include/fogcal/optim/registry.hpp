/// @file
/// The optimiser registry: the one place that knows the methods `optimise` runs (optimiser.hpp).
/// Each entry names a method, describes it in one line (for help texts), says whether it needs
/// the problem's residuals (lm), gives the smallest population it accepts and runs it from the
/// common MethodOptions. `available_methods()`, `MethodOptions::validate()`, `optimise()` and
/// the pagmo2 peers' validation all read this table, so adding an optimiser adds one entry here
/// (in registry.cpp) and its own files.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "fogcal/optim/optimiser.hpp"
#include "fogcal/optim/problem.hpp"

namespace fogcal::optim {

/// Where a method comes from.
enum class MethodFamily {
  fish_swarm,  ///< ours: nafsa, oafsa, safsa
  pagmo,       ///< a pagmo2 peer (pagmo_peers.hpp)
  ceres,       ///< Ceres Solver (levenberg_marquardt.hpp)
};

struct MethodInfo {
  std::string_view name;         ///< MethodOptions::method, `--methods` of the CLI
  std::string_view description;  ///< one line, for help texts
  MethodFamily family = MethodFamily::fish_swarm;
  bool needs_residuals = false;  ///< runs only on problems with residuals (Problem::set_residuals)
  int min_population = 2;        ///< smallest MethodOptions::population accepted
  /// Runs the method with options.population, stop, seed (and its own fields of MethodOptions).
  OptimResult (*run)(const Problem& problem, const MethodOptions& options) = nullptr;
};

/// Every method: ours first (nafsa, oafsa, safsa), then the pagmo2 peers, lm last.
const std::vector<MethodInfo>& optimiser_registry();

/// The entry named `name`; OptionError naming `field` ("'x' is not one of nafsa | ...")
/// otherwise.
const MethodInfo& find_method(std::string_view name, std::string_view field = "method");

/// "nafsa | oafsa | ... | lm": every method name, in registry order, for help texts.
std::string method_choices();

/// OptionError naming `field` when `population` is below the method's min_population.
void require_population(const MethodInfo& method, int population,
                        std::string_view field = "population");

}  // namespace fogcal::optim
