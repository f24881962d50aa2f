// NAFSA (nafsa.hpp): its behaviours, paper eqs. 4-10, and the loop body the swarm driver runs.
#include "fogcal/optim/nafsa.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "fogcal/core/error.hpp"
#include "optim/detail/nafsa_behaviours.hpp"
#include "optim/detail/random.hpp"
#include "optim/detail/swarm_driver.hpp"

namespace fogcal::optim {

void NafsaOptions::validate() const {
  if (fish < 2) throw_option_error("fish", fmt::format("{} fish; need at least 2", fish));
  for (Eigen::Index k = 0; k < visual.size(); ++k) {
    if (!std::isfinite(visual[k]) || !(visual[k] > 0.0)) {
      throw_option_error("visual",
                         fmt::format("entry {} is {}; need a positive number", k, visual[k]));
    }
  }
  for (Eigen::Index k = 0; k < visual_min.size(); ++k) {
    if (!std::isfinite(visual_min[k]) || visual_min[k] < 0.0) {
      throw_option_error("visual_min", fmt::format("entry {} is {}; need >= 0", k, visual_min[k]));
    }
  }
  if (!(cf_min > 0.0 && cf_min < 1.0))
    throw_option_error("cf_min", fmt::format("{} must lie in (0, 1)", cf_min));
  if (!(cf_max > 0.0 && cf_max < 1.0))
    throw_option_error("cf_max", fmt::format("{} must lie in (0, 1)", cf_max));
  if (!(cf_min <= cf_max))
    throw_option_error("cf_max", fmt::format("{} is below cf_min {}", cf_max, cf_min));
  if (try_number < 1) throw_option_error("try_number", "must be at least 1");
  stop.validate();
}

namespace detail::nafsa {

void FishSwarm::update_best() {
  best = static_cast<int>(std::min_element(f.begin(), f.end()) - f.begin());
}

Context::Context(RunTracker& tracker_, SwarmRng& rng_, int try_number_)
    : tracker(tracker_), rng(rng_), bounds(tracker_.problem().bounds()), try_number(try_number_) {
  trial.resize(bounds.dim());
  u.resize(bounds.dim());
  centre.resize(bounds.dim());
  best_x.resize(bounds.dim());
}

void initialise(Context& ctx, FishSwarm& s, int n_fish) {
  initialise_uniform(ctx.rng, ctx.tracker, n_fish, s.x, s.f);
  s.update_best();
}

double contraction_factor(SwarmRng& rng, double cf_min, double cf_max) {
  return cf_min + (cf_max - cf_min) * uniform(rng, 0.0, 1.0);  // paper eq. 4
}

void contraction(Eigen::VectorXd& visual, double cf, const Eigen::VectorXd& visual_min) {
  visual *= cf;  // paper eq. 5
  if (visual_min.size() == visual.size()) visual = visual.cwiseMax(visual_min);
}

void random_move(Context& ctx, FishSwarm& s, int i) {
  auto& x = s.x[static_cast<std::size_t>(i)];
  // paper eq. 7: a random move within Visual, accepted even if worse.
  fill_uniform_pm1(ctx.rng, ctx.u);
  x += s.visual.cwiseProduct(ctx.u);
  ctx.bounds.clip(x);
  ++ctx.random_moves;
  s.f[static_cast<std::size_t>(i)] = ctx.tracker.evaluate(x);
  if (s.f[static_cast<std::size_t>(i)] < s.f[static_cast<std::size_t>(s.best)]) s.best = i;
}

void individual(Context& ctx, FishSwarm& s, int i) {
  auto& x = s.x[static_cast<std::size_t>(i)];
  double& fi = s.f[static_cast<std::size_t>(i)];
  for (int t = 0; t < ctx.try_number; ++t) {
    // paper eq. 6: a trial within Visual of the previous position.
    fill_uniform_pm1(ctx.rng, ctx.u);
    ctx.trial = x + s.visual.cwiseProduct(ctx.u);
    ctx.bounds.clip(ctx.trial);
    const double fj = ctx.tracker.evaluate(ctx.trial);
    if (fj <= fi) {  // greedy: move there and stop trying
      x.swap(ctx.trial);
      fi = fj;
      if (fi < s.f[static_cast<std::size_t>(s.best)]) s.best = i;
      return;
    }
  }
  // All tries failed: the random move, except for the best fish (the best is never lost).
  if (i != s.best) random_move(ctx, s, i);
}

void group(Context& ctx, FishSwarm& s) {
  // paper eq. 8: the centre of all fish, evaluated once.
  ctx.centre.setZero();
  for (const auto& x : s.x) ctx.centre += x;
  ctx.centre /= static_cast<double>(s.size());
  ctx.bounds.clip(ctx.centre);
  const double fc = ctx.tracker.evaluate(ctx.centre);
  const int best = s.best;
  ctx.best_x = s.x[static_cast<std::size_t>(best)];
  for (int i = 0; i < s.size(); ++i) {
    if (i == best) continue;
    auto& x = s.x[static_cast<std::size_t>(i)];
    // eq. 8 toward the centre when it is better, else eq. 9 toward the best fish. Not greedy.
    const Eigen::VectorXd& target = fc < s.f[static_cast<std::size_t>(i)] ? ctx.centre : ctx.best_x;
    fill_uniform01(ctx.rng, ctx.u);
    x += ctx.u.cwiseProduct(target - x);
    ctx.bounds.clip(x);
    s.f[static_cast<std::size_t>(i)] = ctx.tracker.evaluate(x);
  }
  // paper eq. 10: the best fish jumps to the centre when the centre is better.
  if (fc < s.f[static_cast<std::size_t>(best)]) {
    s.x[static_cast<std::size_t>(best)] = ctx.centre;
    s.f[static_cast<std::size_t>(best)] = fc;
  }
  s.update_best();
}

}  // namespace detail::nafsa

namespace {

/// NAFSA for the swarm driver: initialise, then per iteration one CF (eq. 4), the individual
/// behaviour of every fish, the group behaviour, and the contraction of Visual (eq. 5).
class NafsaSwarm {
 public:
  NafsaSwarm(detail::SwarmRun& run, const NafsaOptions& options)
      : options_(options), rng_(run.rng), ctx_(run.tracker, run.rng, options.try_number) {
    const Problem& problem = run.tracker.problem();
    fish_.visual =
        options.visual.size() == problem.dim() ? options.visual : problem.bounds().half_width();
  }

  void initialise() { detail::nafsa::initialise(ctx_, fish_, options_.fish); }

  void iterate() {
    namespace b = detail::nafsa;
    const double cf = b::contraction_factor(rng_, options_.cf_min, options_.cf_max);
    for (int i = 0; i < fish_.size(); ++i) b::individual(ctx_, fish_, i);
    b::group(ctx_, fish_);
    b::contraction(fish_.visual, cf, options_.visual_min);
  }

  double current_best() const { return detail::min_value(fish_.f); }

 private:
  const NafsaOptions& options_;
  detail::SwarmRng& rng_;
  detail::nafsa::Context ctx_;
  detail::nafsa::FishSwarm fish_;
};

}  // namespace

OptimResult nafsa(const Problem& problem, const NafsaOptions& options) {
  options.validate();
  auto check_size = [d = problem.dim()](std::string_view field, const Eigen::VectorXd& v) {
    if (v.size() != 0 && v.size() != d) {
      throw_option_error(field,
                         fmt::format("has {} entries; the problem has {} dimensions", v.size(), d));
    }
  };
  check_size("visual", options.visual);
  check_size("visual_min", options.visual_min);
  return detail::run_swarm<NafsaSwarm>(problem, options, "nafsa");
}

}  // namespace fogcal::optim
