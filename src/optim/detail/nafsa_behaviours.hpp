/// @file
/// The behaviours of NAFSA (nafsa.hpp has the maths; implemented in nafsa.cpp), internal: for
/// the NAFSA driver and its unit tests.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "fogcal/optim/problem.hpp"
#include "optim/detail/random.hpp"
#include "optim/detail/run_tracker.hpp"

namespace fogcal::optim::detail::nafsa {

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
  Context(RunTracker& tracker, SwarmRng& rng, int try_number);
  RunTracker& tracker;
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

}  // namespace fogcal::optim::detail::nafsa
