#include "fogcal/calib/least_squares.hpp"

#include <cmath>

#include <ceres/ceres.h>
#include <fmt/format.h>

#include "fogcal/calib/observability.hpp"
#include "fogcal/calib/residual_noise.hpp"
#include "fogcal/core/error.hpp"
#include "fogcal/model/indicator.hpp"
#include "optim/detail/ceres_options.hpp"

namespace fogcal::calib {

namespace {

// All M residuals in one block (q has 9 parameters), whitened: L^-1 r with the lower factor L
// of their covariance (forward substitution on the Jets; diagonal and unit weights are the
// special cases of a diagonal L).
struct WhitenedNormResiduals {
  const OutputMatrix* N;
  const Eigen::MatrixXd* L;  // lower-triangular, M x M
  GaugeVector gauge;

  template <typename T>
  bool operator()(const T* q, T* r) const {
    T p[kNumCoefficients];
    coefficients_from_observable(q, gauge, p);
    const CompensationMap<T> m = make_compensation_map(p);
    const Eigen::Index rows = N->rows();
    for (Eigen::Index k = 0; k < rows; ++k) {
      const double n[3] = {(*N)(k, 0), (*N)(k, 1), (*N)(k, 2)};
      T x = norm_residual(m, n);
      for (Eigen::Index j = 0; j < k; ++j) {
        const double l = (*L)(k, j);
        if (l != 0.0) x -= l * r[j];
      }
      r[k] = x / (*L)(k, k);
    }
    return true;
  }
};

Eigen::MatrixXd weight_factor(const StaticPositions& data, const Coefficients& at,
                              const LeastSquaresOptions& o, bool& correlated) {
  const int m = data.size();
  correlated = false;
  if (o.weighting == Weighting::unit) return Eigen::MatrixXd::Identity(m, m);
  const ResidualNoise rn = residual_noise(data, at, o.noise);
  if (o.weighting == Weighting::diagonal) return Eigen::MatrixXd(rn.sigma().asDiagonal());
  correlated = rn.correlated;
  return rn.cholesky;
}

}  // namespace

void LeastSquaresOptions::validate() const {
  if (max_iterations < 1) throw_option_error("max_iterations", "must be at least 1");
  require_in_range("function_tolerance", function_tolerance, 0.0, 1.0);
  require_in_range("parameter_tolerance", parameter_tolerance, 0.0, 1.0);
  require_in_range("gradient_tolerance", gradient_tolerance, 0.0, 1.0);
  noise.validate();
}

std::string LeastSquaresResult::summary() const {
  return fmt::format(
      "lm: cost {:.6g} -> {:.6g} in {} iterations ({} evaluations), reduced chi2 "
      "{:.3g}, {} ({})",
      initial_cost, final_cost, iterations, evaluations, reduced_chi2,
      converged ? "converged" : "NOT converged", termination);
}

LeastSquaresResult recalibrate_least_squares(const StaticPositions& data,
                                             const Coefficients& preset,
                                             const LeastSquaresOptions& options) {
  options.validate();
  preset.validate("preset");
  if (options.check_observability) {
    data.check_determinable("static data");
    require_observable(analyse_observability(data, preset), "static data");
  } else if (data.size() < kNumObservable) {
    throw_input_error("static data", 0, "fewer than 9 positions");
  }
  const int m = data.size();
  LeastSquaresResult res;
  const Eigen::MatrixXd L = weight_factor(data, preset, options, res.correlated);

  WhitenedNormResiduals functor{&data.N, &L, gauge_part(preset)};
  ObservableVector q = observable_part(preset);

  ceres::Problem::Options popt;
  popt.cost_function_ownership = ceres::TAKE_OWNERSHIP;
  ceres::Problem problem(popt);
  auto* cost =
      new ceres::AutoDiffCostFunction<WhitenedNormResiduals, ceres::DYNAMIC, kNumObservable>(
          new WhitenedNormResiduals(functor), m);
  problem.AddResidualBlock(cost, nullptr, q.data());

  const ceres::Solver::Options sopt =
      optim::detail::lm_solver_options({options.max_iterations, options.function_tolerance,
                                        options.gradient_tolerance, options.parameter_tolerance});
  // Scale factors (~645) and misalignment sums (~1e-4) in one vector: Jacobi scaling is on by
  // default in Ceres and handles it.
  ceres::Solver::Summary summary;
  ceres::Solve(sopt, &problem, &summary);

  res.observable = q;
  res.coefficients = coefficients_from_observable(q, functor.gauge);
  res.initial_cost = summary.initial_cost;
  res.final_cost = summary.final_cost;
  res.iterations = summary.num_successful_steps;
  res.evaluations = summary.num_residual_evaluations + summary.num_jacobian_evaluations;
  res.converged = summary.termination_type == ceres::CONVERGENCE;
  res.termination = summary.message;
  res.reduced_chi2 = m > kNumObservable ? 2.0 * res.final_cost / (m - kNumObservable) : 0.0;

  // Covariance (J^T C^-1 J)^-1 at the solution.
  const Eigen::MatrixXd j = residual_jacobian_observable(data.N, res.coefficients);
  const GaugeCovariance g =
      gauge_covariance(L.triangularView<Eigen::Lower>().solve(j), "static data");
  res.covariance = g.covariance;
  res.std_observable = g.std_observable;
  res.std_coefficients = g.std_coefficients;
  return res;
}

}  // namespace fogcal::calib
