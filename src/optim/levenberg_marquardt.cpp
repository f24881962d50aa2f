#include "fogcal/optim/levenberg_marquardt.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <ceres/ceres.h>
#include <fmt/format.h>

#include "fogcal/core/error.hpp"
#include "optim/detail/ceres_options.hpp"
#include "optim/detail/run_tracker.hpp"

namespace fogcal::optim {

void LevenbergMarquardtOptions::validate() const {
  require_in_range("function_tolerance", function_tolerance, 0.0, 1.0);
  require_in_range("gradient_tolerance", gradient_tolerance, 0.0, 1.0);
  require_in_range("parameter_tolerance", parameter_tolerance, 0.0, 1.0);
  for (Eigen::Index k = 0; k < initial.size(); ++k) {
    if (!std::isfinite(initial[k]))
      throw_option_error("initial", fmt::format("entry {} is not finite", k));
  }
  stop.validate();
}

namespace {

/// Residuals through the tracker's budget; false (failure) once the budget is used up.
struct ResidualFunctor {
  const Problem* problem;
  detail::RunTracker* tracker;
  mutable Eigen::VectorXd x;
  mutable Eigen::VectorXd r;

  bool operator()(double const* const* parameters, double* residuals) const {
    if (!tracker->count_external()) return false;
    for (Eigen::Index k = 0; k < x.size(); ++k) x[k] = parameters[0][k];
    problem->bounds().clip(x);
    problem->residuals(x, r);
    for (Eigen::Index k = 0; k < r.size(); ++k) residuals[k] = r[k];
    return true;
  }
};

/// Logs f at the accepted point once per LM iteration and applies fogcal's stop criteria.
class LogCallback : public ceres::IterationCallback {
 public:
  LogCallback(detail::RunTracker& tracker, const double* params, int dim)
      : tracker_(tracker), params_(params), x_(dim) {}

  ceres::CallbackReturnType operator()(const ceres::IterationSummary& summary) override {
    if (summary.iteration == 0) return ceres::SOLVER_CONTINUE;  // start point logged already
    for (Eigen::Index k = 0; k < x_.size(); ++k) x_[k] = params_[k];
    tracker_.problem().bounds().clip(x_);
    tracker_.begin_iteration();
    try {
      const double f = tracker_.evaluate(x_);
      tracker_.log_row(f);
    } catch (const detail::BudgetExhausted&) {
      exhausted = true;
      tracker_.log_partial(tracker_.best_f());
      return ceres::SOLVER_ABORT;
    }
    if (tracker_.should_stop()) return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
    return ceres::SOLVER_CONTINUE;
  }

  bool exhausted = false;

 private:
  detail::RunTracker& tracker_;
  const double* params_;
  Eigen::VectorXd x_;
};

}  // namespace

OptimResult levenberg_marquardt(const Problem& problem, const LevenbergMarquardtOptions& options) {
  options.validate();
  if (!problem.has_residuals()) {
    throw_option_error("residuals",
                       fmt::format("problem '{}' has no residual form for LM", problem.name()));
  }
  const int d = problem.dim();
  if (options.initial.size() != 0 && options.initial.size() != d) {
    throw_option_error(
        "initial", fmt::format("has {} entries; the problem has {}", options.initial.size(), d));
  }
  detail::RunTracker tracker(problem, options.stop);
  Eigen::VectorXd x0 = options.initial.size() == d ? options.initial : problem.bounds().centre();
  problem.bounds().clip(x0);
  std::vector<double> params(x0.data(), x0.data() + d);

  bool exhausted = false;
  bool converged = false;
  try {
    tracker.log_row(tracker.evaluate(x0));
  } catch (const detail::BudgetExhausted&) {
    exhausted = true;
  }
  if (!exhausted && !tracker.should_stop()) {
    auto* functor = new ResidualFunctor{&problem, &tracker, Eigen::VectorXd(d), Eigen::VectorXd()};
    auto* cost =
        new ceres::DynamicNumericDiffCostFunction<ResidualFunctor, ceres::CENTRAL>(functor);
    cost->AddParameterBlock(d);
    cost->SetNumResiduals(problem.residual_count());
    ceres::Problem cp;
    cp.AddResidualBlock(cost, nullptr, params.data());
    for (int k = 0; k < d; ++k) {
      cp.SetParameterLowerBound(params.data(), k, problem.bounds().lower[k]);
      cp.SetParameterUpperBound(params.data(), k, problem.bounds().upper[k]);
    }
    LogCallback callback(tracker, params.data(), d);
    ceres::Solver::Options so = detail::lm_solver_options(
        {options.stop.max_iterations > 0 ? options.stop.max_iterations : 1000000,
         options.function_tolerance, options.gradient_tolerance, options.parameter_tolerance});
    so.update_state_every_iteration = true;
    so.callbacks.push_back(&callback);
    ceres::Solver::Summary summary;
    ceres::Solve(so, &cp, &summary);
    exhausted = callback.exhausted || tracker.remaining_evaluations() == 0;
    tracker.log_partial(tracker.best_f());  // evaluations made after the last callback
    if (!exhausted && !tracker.should_stop()) converged = true;
  }
  OptimResult r = tracker.finish("lm", exhausted);
  if (converged) r.stop = StopReason::stagnation;  // Ceres' tolerances met before any budget
  return r;
}

}  // namespace fogcal::optim
