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
/// the best fish at the start of the group phase.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "fogcal/core/seed.hpp"
#include "fogcal/optim/detail/run_tracker.hpp"
#include "fogcal/optim/problem.hpp"
#include "fogcal/optim/swarm_rng.hpp"

namespace fogcal::optim {

struct NafsaOptions {
  /// Swarm size N (paper Table 1: 50).
  int fish = 50;
  /// Initial Visual per dimension, absolute units; empty = the box half-width.
  Eigen::VectorXd visual;
  /// Range of the contraction factor (paper: 1e-6, 0.999999). CF ~ U(0,1) shrinks Visual by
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

/// The behaviours of NAFSA, exposed for unit tests.
namespace nafsa_behaviours {

struct FishSwarm {
  std::vector<Eigen::VectorXd> x;
  std::vector<double> f;
  int best = 0;            ///< index of the current best fish
  Eigen::VectorXd visual;  ///< v, absolute units
  int size() const { return static_cast<int>(x.size()); }
  void update_best();  ///< best = argmin f
};

/// RNG, tracker and scratch buffers.
struct Context {
  Context(detail::RunTracker& tracker, SwarmRng& rng, int try_number);
  detail::RunTracker& tracker;
  SwarmRng& rng;
  const Bounds& bounds;
  int try_number;
  Eigen::VectorXd trial;
  Eigen::VectorXd u;  ///< uniform draws
  Eigen::VectorXd centre;
  Eigen::VectorXd best_x;
  int random_moves = 0;  ///< count of random moves (diagnostics, tests)
};

/// Fish uniform in the box, evaluated; best = argmin.
void initialise(Context& ctx, FishSwarm& s, int n_fish);
/// eq. 4: CF = CFmin + (CFmax - CFmin) rand.
double contraction_factor(SwarmRng& rng, double cf_min, double cf_max);
/// eq. 5: v_d <- max(CF v_d, v_min,d) (v_min empty = no floor).
void contraction(Eigen::VectorXd& visual, double cf, const Eigen::VectorXd& visual_min);
/// Random move of fish i: X_i <- clip(X_i + v ⊙ U(-1,1)^D), accepted even if worse. Never
/// called for the best fish.
void random_move(Context& ctx, FishSwarm& s, int i);
/// eqs. 6-7: individual behaviour (prey, then the random move unless i is the best fish).
void individual(Context& ctx, FishSwarm& s, int i);
/// eqs. 8-10: group behaviour of all fish (centre evaluated once), then best = argmin.
void group(Context& ctx, FishSwarm& s);

}  // namespace nafsa_behaviours
}  // namespace fogcal::optim
