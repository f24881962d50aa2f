#include "optim/detail/run_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace fogcal::optim::detail {

RunTracker::RunTracker(const Problem& problem, const StopCriteria& stop)
    : problem_(problem), stop_(stop), best_x_(problem.bounds().centre()) {
  log_.reserve(static_cast<std::size_t>(std::max(stop.max_iterations, 64)) + 2);
}

bool RunTracker::count_external() {
  if (stop_.max_evaluations > 0 && evaluations_ >= stop_.max_evaluations) return false;
  ++evaluations_;
  return true;
}

std::int64_t RunTracker::remaining_evaluations() const {
  if (stop_.max_evaluations <= 0) return std::numeric_limits<std::int64_t>::max();
  return std::max<std::int64_t>(0, stop_.max_evaluations - evaluations_);
}

double RunTracker::progress() const {
  double p = 0.0;
  if (stop_.max_iterations > 0) {
    p = std::max(p, static_cast<double>(iteration_) / stop_.max_iterations);
  }
  if (stop_.max_evaluations > 0) {
    p = std::max(p, static_cast<double>(evaluations_) / static_cast<double>(stop_.max_evaluations));
  }
  return std::min(p, 1.0);
}

void RunTracker::log_row(double current_best) {
  log_.push_back(LogEntry{evaluations_, iteration_, current_best, best_f_});
  if (log_.size() == 1 || best_at_last_improvement_ - best_f_ > stop_.stagnation_tolerance) {
    best_at_last_improvement_ = best_f_;
    stagnant_iterations_ = 0;
  } else {
    ++stagnant_iterations_;
  }
}

void RunTracker::log_partial(double current_best) {
  if (!log_.empty() && log_.back().evaluations == evaluations_) return;
  log_.push_back(LogEntry{evaluations_, iteration_, current_best, best_f_});
}

bool RunTracker::should_stop() {
  if (best_f_ <= stop_.target) {
    reason_ = StopReason::target_reached;
    return true;
  }
  if (stop_.max_iterations > 0 && iteration_ >= stop_.max_iterations) {
    reason_ = StopReason::max_iterations;
    return true;
  }
  if (stop_.max_evaluations > 0 && evaluations_ >= stop_.max_evaluations) {
    reason_ = StopReason::max_evaluations;
    return true;
  }
  if (stop_.stagnation_iterations > 0 && stagnant_iterations_ >= stop_.stagnation_iterations) {
    reason_ = StopReason::stagnation;
    return true;
  }
  return false;
}

OptimResult RunTracker::finish(std::string method, bool budget_exhausted) {
  OptimResult r;
  r.method = std::move(method);
  r.best_x = best_x_;
  r.best_f = best_f_;
  r.evaluations = evaluations_;
  r.iterations = iteration_;
  r.stop = budget_exhausted ? StopReason::max_evaluations : reason_;
  if (budget_exhausted && best_f_ <= stop_.target) r.stop = StopReason::target_reached;
  r.log = std::move(log_);
  return r;
}

}  // namespace fogcal::optim::detail
