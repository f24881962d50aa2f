/// @file
/// The behaviours of SAFSA (safsa.hpp has the maths; implemented in safsa.cpp), internal: for
/// the SAFSA and OAFSA drivers (OAFSA runs the same behaviours with scheduled Visual and Step)
/// and their unit tests.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "fogcal/optim/problem.hpp"
#include "optim/detail/random.hpp"
#include "optim/detail/run_tracker.hpp"

namespace fogcal::optim::detail::safsa {

/// Positions (absolute units) and their objective values.
struct FishSwarm {
  std::vector<Eigen::VectorXd> x;
  std::vector<double> f;
  int size() const { return static_cast<int>(x.size()); }
  double best_f() const;  ///< +infinity while empty
  int best_index() const;
};

/// A proposed new position and its value.
struct Candidate {
  Eigen::VectorXd x;
  double f = 0.0;
};

/// The fish within Visual of fish i (itself excluded).
struct Neighbourhood {
  int count = 0;           ///< n_f
  int best = -1;           ///< index of the best neighbour, -1 when none
  Eigen::VectorXd centre;  ///< X_c, mean of the neighbours (after neighbour_centre)
  Eigen::VectorXd mask;    ///< 1 for the fish within Visual, else 0
};

/// Parameters of the current iteration (Visual, Step scaled), the RNG, the evaluation tracker
/// and scratch buffers, so no behaviour allocates.
struct Context {
  Context(RunTracker& tracker, SwarmRng& rng, double visual, double step, double crowd_factor,
          int try_number);

  RunTracker& tracker;
  SwarmRng& rng;
  const Bounds& bounds;
  Eigen::VectorXd half_width;      ///< h
  Eigen::VectorXd inv_half_width;  ///< 1 / h
  double visual;
  double step;
  double crowd_factor;
  int try_number;
  // scratch
  Eigen::VectorXd trial;
  Eigen::VectorXd u;  ///< uniform draws
  Neighbourhood neighbourhood;
  Candidate swarm_candidate;
  Candidate follow_candidate;
  Eigen::MatrixXd scaled;             ///< N x D mirror of the positions divided by h
  Eigen::VectorXd squared_distances;  ///< scaled squared distances to the current fish

  /// |a - b| in the scaled space.
  double scaled_distance(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const;
  double uniform(double lo, double hi);
};

/// Fish uniform in the box, evaluated.
void initialise(Context& ctx, FishSwarm& s, int n_fish);
/// Random move: out = clip(X_i + Visual h ⊙ U(-1,1)^D), evaluated.
void random_move(Context& ctx, const Eigen::VectorXd& xi, Candidate& out);
/// out = clip(X_i + rand Step (target - X_i) / |target - X_i|_s), not evaluated.
void step_toward(Context& ctx, const Eigen::VectorXd& xi, const Eigen::VectorXd& target,
                 Eigen::VectorXd& out);
/// Prey behaviour (try_number attempts, then the random move), evaluated.
void prey(Context& ctx, const Eigen::VectorXd& xi, double fi, Candidate& out);
/// The crowding test: n_f / N >= δ.
bool is_crowded(int neighbours, int fish, double crowd_factor);
/// Refreshes ctx.scaled from the swarm (move_all_fish does it; call it before find_neighbours
/// when using the behaviours directly).
void sync_scaled_positions(Context& ctx, const FishSwarm& s);
/// Neighbours of fish i within Visual (scaled distance), from ctx.scaled.
void find_neighbours(Context& ctx, const FishSwarm& s, int i, Neighbourhood& out);
/// X_c, the mean of the neighbours, into nb.centre (nb.count > 0).
void neighbour_centre(const Context& ctx, Neighbourhood& nb);
/// Swarm behaviour of fish i: toward the neighbours' centre unless crowded, else prey.
void swarm(Context& ctx, const FishSwarm& s, int i, Neighbourhood& nb, Candidate& out);
/// Follow behaviour of fish i: toward the best neighbour unless crowded, else prey.
void follow(Context& ctx, const FishSwarm& s, int i, const Neighbourhood& nb, Candidate& out);
/// One iteration: every fish evaluates swarm and follow and takes the better candidate.
void move_all_fish(Context& ctx, FishSwarm& s);

}  // namespace fogcal::optim::detail::safsa
