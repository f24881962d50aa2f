/// @file
/// One entry point for every optimiser, by name, so pipelines (three-phase recalibration, the
/// `optimise` benchmark) can swap methods: nafsa, oafsa, safsa (ours), the pagmo2 peers and lm
/// (Ceres, problems with residuals); the list, with one-line descriptions and each method's
/// minimum population, is the registry (registry.hpp). Budgets are converted to evaluations for
/// every method and the log has the same shape. Method-specific parameters keep the paper's
/// values as defaults; the per-method Options structs (nafsa.hpp, ...) expose all of them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "fogcal/optim/problem.hpp"

namespace fogcal::optim {

struct MethodOptions {
  std::string method = "nafsa";
  int population = 50;  ///< fish / particles / individuals
  StopCriteria stop{.max_evaluations = 0, .max_iterations = 60};
  std::uint64_t seed = 1;

  // NAFSA only (NafsaOptions, nafsa.hpp); the defaults are NafsaOptions' own.
  /// Initial Visual per dimension (absolute units); empty = the box half-width.
  Eigen::VectorXd visual;
  /// Floor of Visual per dimension (absolute units); empty = 0, no floor (the paper).
  Eigen::VectorXd visual_min;
  /// Range of the contraction factor, eq. 4: the paper's 1e-6 and 0.999999.
  double cf_min = 1e-6;
  double cf_max = 0.999999;
  /// Individual-behaviour attempts before the random move (the paper gives none) [choice].
  int try_number = 3;

  /// OptionError naming the field: unknown method, population below the method's minimum, stop.
  void validate() const;
};

/// Runs `options.method` on `problem`. Deterministic for a given seed.
OptimResult optimise(const Problem& problem, const MethodOptions& options);

/// The method names `optimise` accepts, in registry order: ours first, "lm" last (it needs
/// Problem residuals).
std::vector<std::string> available_methods();
/// The methods that can run on `problem` (those needing residuals only when it has them).
std::vector<std::string> available_methods(const Problem& problem);

}  // namespace fogcal::optim
