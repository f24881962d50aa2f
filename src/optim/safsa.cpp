// SAFSA (safsa.hpp): Li's behaviours prey, swarm, follow and the random move, and the loop body
// the swarm driver runs. OAFSA (oafsa.cpp) reuses the behaviours.
#include "fogcal/optim/safsa.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include <fmt/format.h>

#include "fogcal/core/error.hpp"
#include "optim/detail/random.hpp"
#include "optim/detail/safsa_behaviours.hpp"
#include "optim/detail/swarm_driver.hpp"

namespace fogcal::optim {

void SafsaOptions::validate() const {
  if (fish < 2) throw_option_error("fish", fmt::format("{} fish; need at least 2", fish));
  require_positive("visual", visual);
  require_positive("step", step);
  if (!(crowd_factor > 0.0 && crowd_factor < 1.0)) {
    throw_option_error("crowd_factor", fmt::format("{} must lie in (0, 1)", crowd_factor));
  }
  if (try_number < 1) throw_option_error("try_number", "must be at least 1");
  stop.validate();
}

namespace detail::safsa {

double FishSwarm::best_f() const {
  return min_value(f);
}

int FishSwarm::best_index() const {
  return static_cast<int>(std::min_element(f.begin(), f.end()) - f.begin());
}

Context::Context(RunTracker& tracker_, SwarmRng& rng_, double visual_, double step_,
                 double crowd_factor_, int try_number_)
    : tracker(tracker_),
      rng(rng_),
      bounds(tracker_.problem().bounds()),
      half_width(bounds.half_width()),
      inv_half_width(half_width.cwiseInverse()),
      visual(visual_),
      step(step_),
      crowd_factor(crowd_factor_),
      try_number(try_number_) {
  const auto d = bounds.dim();
  trial.resize(d);
  u.resize(d);
  neighbourhood.centre.resize(d);
  swarm_candidate.x.resize(d);
  follow_candidate.x.resize(d);
}

double Context::scaled_distance(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const {
  return (a - b).cwiseProduct(inv_half_width).norm();
}

double Context::uniform(double lo, double hi) {
  return detail::uniform(rng, lo, hi);
}

void initialise(Context& ctx, FishSwarm& s, int n_fish) {
  initialise_uniform(ctx.rng, ctx.tracker, n_fish, s.x, s.f);
}

void random_move(Context& ctx, const Eigen::VectorXd& xi, Candidate& out) {
  // Li 2002 free move: anywhere within Visual.
  fill_uniform_pm1(ctx.rng, ctx.u);
  out.x = xi + ctx.visual * ctx.half_width.cwiseProduct(ctx.u);
  ctx.bounds.clip(out.x);
  out.f = ctx.tracker.evaluate(out.x);
}

void step_toward(Context& ctx, const Eigen::VectorXd& xi, const Eigen::VectorXd& target,
                 Eigen::VectorXd& out) {
  const double dist = ctx.scaled_distance(xi, target);
  if (!(dist > 0.0)) {
    out = xi;
    return;
  }
  // X_i + rand * Step * (X_t - X_i) / |X_t - X_i|: a move of at most Step (scaled).
  const double a = ctx.uniform(0.0, 1.0) * ctx.step / dist;
  out = xi + a * (target - xi);
  ctx.bounds.clip(out);
}

void prey(Context& ctx, const Eigen::VectorXd& xi, double fi, Candidate& out) {
  for (int t = 0; t < ctx.try_number; ++t) {
    fill_uniform_pm1(ctx.rng, ctx.u);
    ctx.trial = xi + ctx.visual * ctx.half_width.cwiseProduct(ctx.u);
    ctx.bounds.clip(ctx.trial);
    if (ctx.tracker.evaluate(ctx.trial) < fi) {
      step_toward(ctx, xi, ctx.trial, out.x);
      out.f = ctx.tracker.evaluate(out.x);
      return;
    }
  }
  random_move(ctx, xi, out);
}

bool is_crowded(int neighbours, int fish, double crowd_factor) {
  // Not crowded when n_f / N < δ.
  return !(static_cast<double>(neighbours) < crowd_factor * static_cast<double>(fish));
}

void sync_scaled_positions(Context& ctx, const FishSwarm& s) {
  ctx.scaled.resize(s.size(), ctx.bounds.dim());
  ctx.squared_distances.resize(s.size());
  ctx.neighbourhood.mask.resize(s.size());
  for (int j = 0; j < s.size(); ++j) {
    ctx.scaled.row(j) =
        s.x[static_cast<std::size_t>(j)].cwiseProduct(ctx.inv_half_width).transpose();
  }
}

void find_neighbours(Context& ctx, const FishSwarm& s, int i, Neighbourhood& out) {
  out.count = 0;
  out.best = -1;
  out.mask.resize(s.size());
  // |X_j - X_i|_s^2 for all j at once, one dimension at a time (contiguous over the fish).
  ctx.squared_distances.setZero();
  for (Eigen::Index k = 0; k < ctx.scaled.cols(); ++k) {
    ctx.squared_distances.array() += (ctx.scaled.col(k).array() - ctx.scaled(i, k)).square();
  }
  const double visual2 = ctx.visual * ctx.visual;
  for (int j = 0; j < s.size(); ++j) {
    const bool in_sight = j != i && ctx.squared_distances[j] < visual2;
    out.mask[j] = in_sight ? 1.0 : 0.0;
    if (!in_sight) continue;
    ++out.count;
    if (out.best < 0 ||
        s.f[static_cast<std::size_t>(j)] < s.f[static_cast<std::size_t>(out.best)]) {
      out.best = j;
    }
  }
}

void neighbour_centre(const Context& ctx, Neighbourhood& nb) {
  // X_c = h ⊙ (Z^T mask) / n_f: the mean of the neighbours, from the scaled mirror
  nb.centre.noalias() = ctx.scaled.transpose() * nb.mask;
  nb.centre = nb.centre.cwiseProduct(ctx.half_width) / static_cast<double>(nb.count);
}

void swarm(Context& ctx, const FishSwarm& s, int i, Neighbourhood& nb, Candidate& out) {
  const auto& xi = s.x[static_cast<std::size_t>(i)];
  const double fi = s.f[static_cast<std::size_t>(i)];
  if (nb.count > 0 && !is_crowded(nb.count, s.size(), ctx.crowd_factor)) {
    neighbour_centre(ctx, nb);  // only when it is used
    ctx.trial = nb.centre;
    ctx.bounds.clip(ctx.trial);
    if (ctx.tracker.evaluate(ctx.trial) < fi) {
      step_toward(ctx, xi, ctx.trial, out.x);  // toward the centre X_c
      out.f = ctx.tracker.evaluate(out.x);
      return;
    }
  }
  prey(ctx, xi, fi, out);
}

void follow(Context& ctx, const FishSwarm& s, int i, const Neighbourhood& nb, Candidate& out) {
  const auto& xi = s.x[static_cast<std::size_t>(i)];
  const double fi = s.f[static_cast<std::size_t>(i)];
  if (nb.best >= 0 && s.f[static_cast<std::size_t>(nb.best)] < fi &&
      !is_crowded(nb.count, s.size(), ctx.crowd_factor)) {
    step_toward(ctx, xi, s.x[static_cast<std::size_t>(nb.best)], out.x);  // toward X_b
    out.f = ctx.tracker.evaluate(out.x);
    return;
  }
  prey(ctx, xi, fi, out);
}

void move_all_fish(Context& ctx, FishSwarm& s) {
  sync_scaled_positions(ctx, s);
  for (int i = 0; i < s.size(); ++i) {
    find_neighbours(ctx, s, i, ctx.neighbourhood);
    swarm(ctx, s, i, ctx.neighbourhood, ctx.swarm_candidate);
    follow(ctx, s, i, ctx.neighbourhood, ctx.follow_candidate);
    Candidate& better =
        ctx.follow_candidate.f < ctx.swarm_candidate.f ? ctx.follow_candidate : ctx.swarm_candidate;
    std::swap(s.x[static_cast<std::size_t>(i)], better.x);  // buffer swap, no allocation
    s.f[static_cast<std::size_t>(i)] = better.f;
    ctx.scaled.row(i) =
        s.x[static_cast<std::size_t>(i)].cwiseProduct(ctx.inv_half_width).transpose();
  }
}

}  // namespace detail::safsa

namespace {

/// SAFSA for the swarm driver: initialise, then per iteration every fish moves (move_all_fish).
class SafsaSwarm {
 public:
  SafsaSwarm(detail::SwarmRun& run, const SafsaOptions& options)
      : n_fish_(options.fish),
        ctx_(run.tracker, run.rng, options.visual, options.step, options.crowd_factor,
             options.try_number) {}

  void initialise() { detail::safsa::initialise(ctx_, fish_, n_fish_); }
  void iterate() { detail::safsa::move_all_fish(ctx_, fish_); }
  double current_best() const { return fish_.best_f(); }

 private:
  int n_fish_;
  detail::safsa::Context ctx_;
  detail::safsa::FishSwarm fish_;
};

}  // namespace

OptimResult safsa(const Problem& problem, const SafsaOptions& options) {
  options.validate();
  return detail::run_swarm<SafsaSwarm>(problem, options, "safsa");
}

}  // namespace fogcal::optim
