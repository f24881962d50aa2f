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
/// clipped into the box (Bounds::clip) before it is evaluated.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "fogcal/core/seed.hpp"
#include "fogcal/optim/detail/run_tracker.hpp"
#include "fogcal/optim/problem.hpp"
#include "fogcal/optim/swarm_rng.hpp"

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

/// The behaviours of SAFSA, exposed for OAFSA (same behaviours, scheduled Visual/Step) and for
/// unit tests.
namespace safsa_behaviours {

/// Positions (absolute units) and their objective values.
struct FishSwarm {
  std::vector<Eigen::VectorXd> x;
  std::vector<double> f;
  int size() const { return static_cast<int>(x.size()); }
  double best_f() const;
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
  Context(detail::RunTracker& tracker, SwarmRng& rng, double visual, double step,
          double crowd_factor, int try_number);

  detail::RunTracker& tracker;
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

}  // namespace safsa_behaviours
}  // namespace fogcal::optim
