// OAFSA (oafsa.hpp): the attenuation schedule (paper eqs. 1-3) and the secondary initialisation
// on top of SAFSA's behaviours (safsa.cpp), and the loop body the swarm driver runs.
#include "fogcal/optim/oafsa.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "fogcal/core/error.hpp"
#include "optim/detail/oafsa_behaviours.hpp"
#include "optim/detail/safsa_behaviours.hpp"
#include "optim/detail/swarm_driver.hpp"

namespace fogcal::optim {

void OafsaOptions::validate() const {
  if (fish < 2) throw_option_error("fish", fmt::format("{} fish; need at least 2", fish));
  require_positive("visual0", visual0);
  require_positive("step0", step0);
  require_in_range("visual_min", visual_min, 0.0, 1e300);
  require_in_range("step_min", step_min, 0.0, 1e300);
  if (attenuation_exponent < 2)
    throw_option_error("attenuation_exponent", "must be an integer > 1");
  if (!(crowd_factor > 0.0 && crowd_factor < 1.0)) {
    throw_option_error("crowd_factor", fmt::format("{} must lie in (0, 1)", crowd_factor));
  }
  if (try_number < 1) throw_option_error("try_number", "must be at least 1");
  if (reinit_patience < 1) throw_option_error("reinit_patience", "must be at least 1");
  if (max_reinits < 0) throw_option_error("max_reinits", "must be >= 0");
  if (reinit_iteration < 1) throw_option_error("reinit_iteration", "must be at least 1");
  if (!(reinit_scale > 0.0 && reinit_scale <= 1.0)) {
    throw_option_error("reinit_scale", fmt::format("{} must lie in (0, 1]", reinit_scale));
  }
  stop.validate();
}

namespace detail::oafsa {

double attenuation(double t, int s) {
  return std::exp(-30.0 * std::pow(std::clamp(t, 0.0, 1.0), s));  // paper eq. 1
}

double attenuated(double value0, double lambda, double floor) {
  return value0 * lambda + floor;
}

void secondary_initialisation(safsa::Context& ctx, safsa::FishSwarm& s, double visual0) {
  const Eigen::VectorXd centre = ctx.tracker.best_x();  // a copy: evaluate() may update it
  s.x[0] = centre;                                      // the stored best is kept
  s.f[0] = ctx.tracker.best_f();
  for (int i = 1; i < s.size(); ++i) s.f[static_cast<std::size_t>(i)] = s.f[0];  // until evaluated
  for (int i = 1; i < s.size(); ++i) {
    auto& x = s.x[static_cast<std::size_t>(i)];
    for (Eigen::Index k = 0; k < x.size(); ++k) {
      x[k] = centre[k] + visual0 * ctx.half_width[k] * ctx.uniform(-1.0, 1.0);
    }
    ctx.bounds.clip(x);
    s.f[static_cast<std::size_t>(i)] = ctx.tracker.evaluate(x);
  }
}

}  // namespace detail::oafsa

namespace {

/// OAFSA for the swarm driver: per iteration, Visual and Step from the schedule (eqs. 1-3) on
/// the progress since the last (re-)initialisation, then SAFSA's move_all_fish; after the
/// iteration's log row, the secondary-initialisation trigger.
class OafsaSwarm {
 public:
  OafsaSwarm(detail::SwarmRun& run, const OafsaOptions& options)
      : options_(options),
        tracker_(run.tracker),
        ctx_(run.tracker, run.rng, options.visual0, options.step0, options.crowd_factor,
             options.try_number),
        visual0_(options.visual0),
        step0_(options.step0) {}

  void initialise() {
    detail::safsa::initialise(ctx_, fish_, options_.fish);
    stored_best_ = tracker_.best_f();
  }

  void iterate() {
    namespace ob = detail::oafsa;
    const double t = (tracker_.progress() - schedule_start_) / (1.0 - schedule_start_);
    const double lambda = ob::attenuation(t, options_.attenuation_exponent);
    ctx_.visual = ob::attenuated(visual0_, lambda, options_.visual_min);
    ctx_.step = ob::attenuated(step0_, lambda, options_.step_min);
    detail::safsa::move_all_fish(ctx_, fish_);
  }

  double current_best() const { return fish_.best_f(); }

  /// Secondary initialisation when the current swarm has not improved on the stored best for
  /// reinit_patience iterations (automatic) or at reinit_iteration (fixed), budget left.
  void after_log() {
    const double current = fish_.best_f();
    if (current < stored_best_) {
      stored_best_ = current;
      non_improving_ = 0;
    } else {
      ++non_improving_;
    }
    const bool trigger =
        (options_.secondary_init == SecondaryInit::automatic && reinits_ < options_.max_reinits &&
         non_improving_ >= options_.reinit_patience) ||
        (options_.secondary_init == SecondaryInit::at_iteration && reinits_ == 0 &&
         tracker_.iteration() == options_.reinit_iteration);
    if (!trigger || !(tracker_.progress() < 1.0)) return;
    ++reinits_;
    non_improving_ = 0;
    visual0_ *= options_.reinit_scale;
    step0_ *= options_.reinit_scale;
    schedule_start_ = tracker_.progress();
    detail::oafsa::secondary_initialisation(ctx_, fish_, visual0_);
    stored_best_ = tracker_.best_f();
  }

 private:
  const OafsaOptions& options_;
  detail::RunTracker& tracker_;
  detail::safsa::Context ctx_;
  detail::safsa::FishSwarm fish_;
  double visual0_;
  double step0_;
  double schedule_start_ = 0.0;  // p0: progress at the last (re-)initialisation
  double stored_best_ = 0.0;
  int reinits_ = 0;
  int non_improving_ = 0;
};

}  // namespace

OptimResult oafsa(const Problem& problem, const OafsaOptions& options) {
  options.validate();
  return detail::run_swarm<OafsaSwarm>(problem, options, "oafsa");
}

}  // namespace fogcal::optim
