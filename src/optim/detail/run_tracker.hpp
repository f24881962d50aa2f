/// @file
/// Book-keeping shared by every optimiser (algorithms.md §6): counts evaluations against the
/// budget, keeps the best ever (the "bulletin"), writes the convergence log and decides when to
/// stop. The budget max_evaluations is never exceeded: evaluate() throws BudgetExhausted instead
/// of making the call that would exceed it, and the driver catches it, logs the partial
/// iteration and returns. No allocation per evaluation (the best x is copied into a buffer).
#pragma once

#include <cstdint>
#include <limits>
#include <string>

#include <Eigen/Core>

#include "fogcal/optim/problem.hpp"

namespace fogcal::optim::detail {

/// Thrown by RunTracker::evaluate when the evaluation budget is used up.
struct BudgetExhausted {};

class RunTracker {
 public:
  RunTracker(const Problem& problem, const StopCriteria& stop);

  /// f(x), counted. NaN is treated as +infinity (never the best). Throws BudgetExhausted when
  /// max_evaluations calls have already been made. x must be inside the box.
  double evaluate(const Eigen::VectorXd& x) {  // inline: called once per evaluation
    if (stop_.max_evaluations > 0 && evaluations_ >= stop_.max_evaluations) throw BudgetExhausted{};
    ++evaluations_;
    double f = problem_(x);
    if (f != f) f = std::numeric_limits<double>::infinity();  // NaN
    if (f < best_f_) {
      best_f_ = f;
      best_x_ = x;  // same size: no allocation
    }
    return f;
  }
  /// Counts one call made through another route (residuals); false (and no count) at the cap.
  bool count_external();

  std::int64_t evaluations() const { return evaluations_; }
  std::int64_t remaining_evaluations() const;  ///< max int64 when unlimited
  int iteration() const { return iteration_; }
  double best_f() const { return best_f_; }
  const Eigen::VectorXd& best_x() const { return best_x_; }
  const Problem& problem() const { return problem_; }
  const StopCriteria& stop() const { return stop_; }

  /// Progress through the budget in [0, 1]: the larger of iteration / max_iterations and
  /// evaluations / max_evaluations (the budgets that are set).
  double progress() const;

  /// Starts the next iteration (the initialisation is iteration 0).
  void begin_iteration() { ++iteration_; }
  /// Writes one log row (evaluations, iteration, current best, best ever) and updates the
  /// stagnation counter. Called once after initialisation and once per iteration.
  void log_row(double current_best);
  /// Logs a last row for an iteration cut short by the budget, unless nothing happened since
  /// the last row.
  void log_partial(double current_best);
  /// True when a budget is met (iteration cap, target, stagnation, evaluations used up).
  bool should_stop();

  /// The result; stop reason from should_stop() or max_evaluations after BudgetExhausted.
  OptimResult finish(std::string method, bool budget_exhausted);

 private:
  const Problem& problem_;
  StopCriteria stop_;
  std::int64_t evaluations_ = 0;
  int iteration_ = 0;
  double best_f_ = std::numeric_limits<double>::infinity();
  Eigen::VectorXd best_x_;
  double best_at_last_improvement_ = std::numeric_limits<double>::infinity();
  int stagnant_iterations_ = 0;
  StopReason reason_ = StopReason::max_iterations;
  std::vector<LogEntry> log_;
};

}  // namespace fogcal::optim::detail
