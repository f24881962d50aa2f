/// @file
/// The bounded-problem contract shared by every optimiser in fogcal (ours and the pagmo2 /
/// Ceres peers), algorithms.md §6: a box and an objective (optionally residuals). Optimisers are
/// judged by evaluations, not iterations: each run counts every call of the objective (and of the
/// residuals) against its budget and reports the count in OptimResult::evaluations.
///
/// Bounds policy (one, documented, tested): every candidate is clipped into the box after every
/// move, before it is evaluated.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "fogcal/core/enum_names.hpp"

namespace fogcal::optim {

/// An axis-aligned search box lower <= x <= upper.
struct Bounds {
  Eigen::VectorXd lower;
  Eigen::VectorXd upper;

  int dim() const { return static_cast<int>(lower.size()); }
  Eigen::VectorXd centre() const { return 0.5 * (lower + upper); }
  Eigen::VectorXd half_width() const { return 0.5 * (upper - lower); }
  /// Clips x into the box (the bounds policy).
  void clip(Eigen::Ref<Eigen::VectorXd> x) const { x = x.cwiseMax(lower).cwiseMin(upper); }
  bool contains(const Eigen::VectorXd& x) const {
    return (x.array() >= lower.array()).all() && (x.array() <= upper.array()).all();
  }
  /// Box centre +- half-width per dimension.
  static Bounds around(const Eigen::VectorXd& centre, const Eigen::VectorXd& half_width);
  /// Same box in every dimension.
  static Bounds uniform(int dim, double lo, double hi);
  /// OptionError naming `field` unless finite, same sizes, dim >= 1 and lower < upper.
  void validate(std::string_view field = "bounds") const;
};

/// A bounded minimisation problem. Not thread-safe unless its objective is (an objective may keep
/// buffers): one Problem per concurrent run (Monte Carlo runs make their own).
class Problem {
 public:
  using Objective = std::function<double(const Eigen::VectorXd& x)>;
  /// Residual form (optional) for least-squares peers: fills r (size residual_count).
  using Residuals = std::function<void(const Eigen::VectorXd& x, Eigen::VectorXd& r)>;

  Problem(Bounds bounds, Objective f, std::string name = "problem");

  /// Evaluates f(x). x must lie in the box (callers clip first).
  double operator()(const Eigen::VectorXd& x) const { return f_(x); }

  const Bounds& bounds() const { return bounds_; }
  int dim() const { return bounds_.dim(); }
  const std::string& name() const { return name_; }

  /// Attaches the residual form (least-squares peers, e.g. Levenberg-Marquardt); the objective
  /// should be a monotone function of |r|. `count` = number of residuals (>= 1).
  void set_residuals(Residuals r, int count);
  bool has_residuals() const { return static_cast<bool>(r_); }
  int residual_count() const { return residual_count_; }
  /// Evaluates the residuals at x (in the box) into r.
  void residuals(const Eigen::VectorXd& x, Eigen::VectorXd& r) const;

  /// Known optimum value, when there is one (benchmark functions), for error reporting.
  double known_minimum = std::numeric_limits<double>::quiet_NaN();

 private:
  Bounds bounds_;
  Objective f_;
  Residuals r_;
  int residual_count_ = 0;
  std::string name_;
};

/// Budgets; an optimiser stops at the first one met. 0 disables a budget (but at least one of
/// max_evaluations / max_iterations must be set).
struct StopCriteria {
  std::int64_t max_evaluations = 0;  ///< hard cap on objective calls (never exceeded)
  int max_iterations = 0;            ///< generations / swarm iterations
  double target = -std::numeric_limits<double>::infinity();  ///< stop once best <= target
  int stagnation_iterations = 0;      ///< stop after this many iterations without improvement
  double stagnation_tolerance = 0.0;  ///< ... of more than this (absolute)

  void validate() const;  ///< OptionError naming the field
};

enum class StopReason { max_evaluations, max_iterations, target_reached, stagnation };
inline constexpr EnumTable<StopReason, 4> kStopReasonNames{
    {{StopReason::max_evaluations, "max_evaluations"},
     {StopReason::max_iterations, "max_iterations"},
     {StopReason::target_reached, "target_reached"},
     {StopReason::stagnation, "stagnation"}}};
inline std::string_view to_string(StopReason r) {
  return enum_name(kStopReasonNames, r);
}

/// One convergence-log row, written once per iteration (and once after initialisation).
struct LogEntry {
  std::int64_t evaluations = 0;
  int iteration = 0;
  double current_best = 0.0;  ///< best of the current swarm/population (may rise: divergence)
  double best_ever = 0.0;     ///< bulletin (monotone non-increasing)
};

struct OptimResult {
  std::string method;
  Eigen::VectorXd best_x;
  double best_f = std::numeric_limits<double>::infinity();
  std::int64_t evaluations = 0;
  int iterations = 0;
  StopReason stop = StopReason::max_iterations;
  std::vector<LogEntry> log;

  /// One line: method, best f, evaluations, iterations, stop reason.
  std::string summary() const;
};

}  // namespace fogcal::optim
