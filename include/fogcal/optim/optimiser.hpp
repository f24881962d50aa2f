/// @file
/// One entry point for every optimiser, by name, so pipelines (three-phase recalibration, the
/// `optimise` benchmark) can swap methods: nafsa, oafsa, safsa (ours) and pso, de, sade, cmaes,
/// abc, gwo, xnes (pagmo2 peers), lm (Ceres, problems with residuals). Budgets are converted to
/// evaluations for every method and the log has the same shape. Method-specific parameters keep the
/// paper's values as defaults; the per-method Options structs (nafsa.hpp, ...) expose all of them.
#pragma once

#include <cstdint>
#include <optional>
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
  /// NAFSA's initial Visual per dimension (absolute units); empty = the box half-width.
  Eigen::VectorXd visual;
  /// NAFSA's contraction-factor range (the paper's: 1e-6, 0.999999), Visual floor per
  /// dimension (absolute units; empty = 0, the paper) and attempts of the individual behaviour.
  double cf_min = 1e-6;
  double cf_max = 0.999999;
  Eigen::VectorXd visual_min;
  int try_number = 3;
  void validate() const;  ///< OptionError naming the field (unknown method, population < 2 ...)
};

/// Runs `options.method` on `problem`. Deterministic for a given seed.
OptimResult optimise(const Problem& problem, const MethodOptions& options);

/// The method names `optimise` accepts, ours first, "lm" last (it needs Problem residuals).
std::vector<std::string> available_methods();
/// The methods that can run on `problem` ("lm" only when it has residuals).
std::vector<std::string> available_methods(const Problem& problem);

}  // namespace fogcal::optim
