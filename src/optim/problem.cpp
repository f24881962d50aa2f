#include "fogcal/optim/problem.hpp"

#include <cmath>
#include <utility>

#include <fmt/format.h>

#include "fogcal/core/error.hpp"

namespace fogcal::optim {

Bounds Bounds::around(const Eigen::VectorXd& centre, const Eigen::VectorXd& half_width) {
  return Bounds{centre - half_width, centre + half_width};
}

Bounds Bounds::uniform(int dim, double lo, double hi) {
  return Bounds{Eigen::VectorXd::Constant(dim, lo), Eigen::VectorXd::Constant(dim, hi)};
}

void Bounds::validate(std::string_view field) const {
  if (lower.size() < 1) throw_option_error(field, "dimension must be at least 1");
  if (lower.size() != upper.size()) {
    throw_option_error(field,
                       fmt::format("lower has {} entries, upper {}", lower.size(), upper.size()));
  }
  for (Eigen::Index i = 0; i < lower.size(); ++i) {
    if (!std::isfinite(lower[i]) || !std::isfinite(upper[i]) || !(lower[i] < upper[i])) {
      throw_option_error(field, fmt::format("dimension {}: need finite lower < upper, got [{}, {}]",
                                            i, lower[i], upper[i]));
    }
  }
}

Problem::Problem(Bounds bounds, Objective f, std::string name)
    : bounds_(std::move(bounds)), f_(std::move(f)), name_(std::move(name)) {
  bounds_.validate();
  if (!f_) throw_option_error("objective", "no objective function given");
}

void Problem::set_residuals(Residuals r, int count) {
  if (!r) throw_option_error("residuals", "no residual function given");
  if (count < 1) throw_option_error("residual_count", "must be at least 1");
  r_ = std::move(r);
  residual_count_ = count;
}

void Problem::residuals(const Eigen::VectorXd& x, Eigen::VectorXd& r) const {
  if (!r_) throw_option_error("residuals", fmt::format("problem '{}' has no residual form", name_));
  r.resize(residual_count_);
  r_(x, r);
}

void StopCriteria::validate() const {
  if (max_evaluations < 0) throw_option_error("max_evaluations", "must be >= 0");
  if (max_iterations < 0) throw_option_error("max_iterations", "must be >= 0");
  if (max_evaluations == 0 && max_iterations == 0) {
    throw_option_error("max_evaluations", "set max_evaluations or max_iterations (both are 0)");
  }
  if (stagnation_iterations < 0) throw_option_error("stagnation_iterations", "must be >= 0");
  if (!(stagnation_tolerance >= 0.0)) throw_option_error("stagnation_tolerance", "must be >= 0");
  if (std::isnan(target)) throw_option_error("target", "must not be NaN");
}

std::string OptimResult::summary() const {
  return fmt::format("{}: best f = {:.6g} after {} evaluations, {} iterations (stop: {})", method,
                     best_f, evaluations, iterations, to_string(stop));
}

}  // namespace fogcal::optim
