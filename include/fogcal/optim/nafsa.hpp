/// @file
/// Novel artificial fish swarm algorithm, "NAFSA" (Yazdani et al. 2013; paper §2.3, eqs. 4-10;
/// algorithms.md §5), minimisation. Visual is a vector v (one half-width per dimension,
/// absolute units; default the box half-width). Step, crowd factor and bulletin are dropped.
///
///   eq. 4   CF = CFmin + (CFmax - CFmin) rand        one CF per iteration [choice]
///   eq. 5   v_d <- max(CF v_d, v_min,d)               once per iteration, after the group
///                                                    behaviour (floor v_min, default 0)
///   eqs. 6-7 individual: up to try_number times X_j = X_i + v ⊙ U(-1,1)^D from the previous
///           position; the first with f(X_j) <= f(X_i) is taken (greedy). If all fail, the
///           random move X_i <- X_i + v ⊙ U(-1,1)^D, accepted even if worse - except the
///           current best fish, which never makes it.
///   eqs. 8-9 group: X_c = mean of all fish (once per iteration [choice]). For every fish but
///           the best: if f(X_c) < f(X_i), X_i <- X_i + U(0,1)^D ⊙ (X_c - X_i), else
///           X_i <- X_i + U(0,1)^D ⊙ (X_best - X_i). Not greedy.
///   eq. 10  if f(X_c) < f(X_best) the best fish jumps to X_c.
///
/// Loop: initialise -> best = argmin f -> repeat {individual for all; group for all; eq. 5}.
/// Every candidate is clipped into the box before evaluation. X_best in the group behaviour is
/// the best fish at the start of the group phase. The behaviours are in nafsa.cpp (declared in
/// src/optim/detail/nafsa_behaviours.hpp); the run loop is the swarm driver's.
#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "fogcal/optim/problem.hpp"

namespace fogcal::optim {

struct NafsaOptions {
  /// Swarm size N (paper Table 1: 50).
  int fish = 50;
  /// Initial Visual per dimension, absolute units; empty = the box half-width.
  Eigen::VectorXd visual;
  /// Range of the contraction factor (the paper's: 1e-6, 0.999999). CF ~ U(0,1) shrinks Visual by
  /// about e per iteration: after 60 iterations it is ~1e-26 of its start.
  double cf_min = 1e-6;
  double cf_max = 0.999999;
  /// Floor of Visual per dimension (absolute units); empty = 0 (the paper). A floor keeps the
  /// individual behaviour exploring, at the price of the final precision.
  Eigen::VectorXd visual_min;
  /// Individual-behaviour attempts before the random move (paper gives none) [choice].
  int try_number = 3;
  StopCriteria stop{.max_evaluations = 0, .max_iterations = 60};
  std::uint64_t seed = 1;

  void validate() const;  ///< OptionError naming the field (sizes checked against the problem)
};

/// Runs NAFSA. Deterministic for a given seed.
OptimResult nafsa(const Problem& problem, const NafsaOptions& options);

}  // namespace fogcal::optim
