#include "fogcal/calib/imu_least_squares.hpp"

#include <cmath>
#include <limits>

#include <ceres/ceres.h>
#include <fmt/format.h>
#include <Eigen/Cholesky>

#include "core/detail/eigen_instances.hpp"
#include "fogcal/calib/information.hpp"
#include "fogcal/core/error.hpp"
#include "fogcal/core/numbers.hpp"
#include "fogcal/geo/units.hpp"
#include "optim/detail/ceres_options.hpp"

namespace fogcal::calib {

namespace {

// Selection order (see the header): what the norm already gives first, the gauge and the
// quadratic terms last.
constexpr std::array<int, kNumImuParameters> kSelectionOrder = {
    0, 1, 2, 3, 4, 5, 6, 7, 8, 12, 13, 14, 15, 16, 17, 18, 19, 20, 9, 10, 11, 21, 22, 23};

bool is_quadratic(int i) {
  return i >= kAccelOffset + K2ax;
}

// The ranks: the number of parameters the selection keeps (of all 24, of the gyro's 12, of the
// accelerometer's 12) -- the same decomposition that decides what is estimated, so a rank and
// the list of held parameters never disagree. The singular values of the scaled Jacobian are
// kept for the record.
void set_ranks(const Eigen::MatrixXd& js, SourceSetAnalysis& a) {
  a.singular_values = Eigen::JacobiSVD<Eigen::MatrixXd>(js).singularValues();
  a.gyro_rank = 0;
  a.accel_rank = 0;
  for (int i = 0; i < kNumImuParameters; ++i) {
    if (a.estimated[static_cast<std::size_t>(i)]) ++(i < kAccelOffset ? a.gyro_rank : a.accel_rank);
  }
  a.rank = a.gyro_rank + a.accel_rank;
}

// All residuals in one block, whitened by L (forward substitution).
class WhitenedImuCost : public ceres::CostFunction {
 public:
  WhitenedImuCost(const ImuProblem& p, const SourceSet& s, const Eigen::MatrixXd& L,
                  std::vector<int> free, const ImuParameters& base)
      : p_(p), s_(s), L_(L), free_(std::move(free)), base_(base) {
    set_num_residuals(p.residual_count(s));
    mutable_parameter_block_sizes()->push_back(static_cast<std::int32_t>(free_.size()));
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    ImuParameters z = base_;
    for (std::size_t i = 0; i < free_.size(); ++i) z[free_[i]] = parameters[0][i];
    const bool want = jacobians != nullptr && jacobians[0] != nullptr;
    Eigen::VectorXd r;
    Eigen::MatrixXd j;
    p_.evaluate(s_, z, r, want ? &j : nullptr);
    if (!r.allFinite()) return false;
    const auto tri = L_.triangularView<Eigen::Lower>();
    Eigen::Map<Eigen::VectorXd>(residuals, r.size()) = tri.solve(r);
    if (want) {
      Eigen::MatrixXd jf(j.rows(), static_cast<Eigen::Index>(free_.size()));
      for (std::size_t i = 0; i < free_.size(); ++i)
        jf.col(static_cast<Eigen::Index>(i)) = j.col(free_[i]);
      jf = tri.solve(jf);
      if (!jf.allFinite()) return false;
      Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
          jacobians[0], jf.rows(), jf.cols()) = jf;
    }
    return true;
  }

 private:
  const ImuProblem& p_;
  SourceSet s_;
  const Eigen::MatrixXd& L_;
  std::vector<int> free_;
  ImuParameters base_;
};

class IterationReporter : public ceres::IterationCallback {
 public:
  explicit IterationReporter(const std::function<void(int)>& f) : f_(f) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    if (f_) f_(s.iteration);
    return ceres::SOLVER_CONTINUE;
  }

 private:
  const std::function<void(int)>& f_;
};

std::vector<int> free_indices(const ImuParameterFlags& f) {
  std::vector<int> out;
  for (int i = 0; i < kNumImuParameters; ++i) {
    if (f[static_cast<std::size_t>(i)]) out.push_back(i);
  }
  return out;
}

}  // namespace

void ImuPrior::validate() const {
  gyro.validate();
  require_positive("prior.accel_scale_factor_ppm", accel_scale_factor_ppm);
  require_positive("prior.accel_bias_ug", accel_bias_ug);
  require_positive("prior.accel_misalignment_arcsec", accel_misalignment_arcsec);
  require_positive("prior.accel_quadratic_ug_per_g2", accel_quadratic_ug_per_g2);
}

ImuParameters ImuPrior::half_widths(const Coefficients& g, const AccelCoefficients& a) const {
  ImuParameters h;
  const double mis = gyro.misalignment_arcsec * units::kArcsec;
  for (int i = 0; i < 3; ++i) {
    h[Kgx + i] = 1e-6 * gyro.scale_factor_ppm * g[Kgx + i];
    h[wxo + i] = gyro.bias_dph;
    h[6 + i] = 2.0 * mis;  // a sum of two misalignments
    h[9 + i] = 2.0 * mis;
    h[kAccelOffset + Kax + i] = 1e-6 * accel_scale_factor_ppm * a[Kax + i];
    h[kAccelOffset + axo + i] = accel_bias_ug * units::kMicroG;
    h[kAccelOffset + Eayx + i] = accel_misalignment_arcsec * units::kArcsec;
    h[kAccelOffset + K2ax + i] = accel_quadratic_ug_per_g2 * units::kMicroG /
                                 (units::kStandardGravity * units::kStandardGravity);
  }
  return h;
}

void ImuSolveOptions::validate() const {
  lm.validate();
  accel_noise.validate();
  prior.validate();
  require_in_range("determination_threshold", determination_threshold, 1e-6, 1e6);
}

std::string ImuSolution::summary() const {
  return fmt::format(
      "lm: cost {:.6g} -> {:.6g} in {} iterations ({} evaluations), reduced chi2 {:.3g}, {} ({})",
      initial_cost, final_cost, iterations, evaluations, reduced_chi2,
      converged ? "converged" : "NOT converged", termination);
}

std::vector<std::string> SourceSetAnalysis::held() const {
  std::vector<std::string> out;
  for (int i = 0; i < kNumImuParameters; ++i) {
    if (!estimated[static_cast<std::size_t>(i)]) out.emplace_back(imu_parameter_name(i));
  }
  return out;
}

Eigen::MatrixXd imu_weight_factor(const ImuProblem& p, const SourceSet& s, const ImuParameters& z,
                                  const ImuSolveOptions& o) {
  const int rows = p.residual_count(s);
  if (o.lm.weighting == Weighting::unit) return Eigen::MatrixXd::Identity(rows, rows);
  const Eigen::MatrixXd cov = p.residual_covariance(s, z, o.lm.noise, o.accel_noise);
  if (!(cov.diagonal().minCoeff() > 0.0)) {
    throw_input_error("noise model", 0,
                      "a residual has zero variance (all noise terms zero?): the weights and the "
                      "bound are undefined");
  }
  if (o.lm.weighting == Weighting::diagonal)
    return Eigen::MatrixXd(cov.diagonal().cwiseSqrt().asDiagonal());
  const Eigen::LLT<Eigen::MatrixXd> llt(cov);
  if (llt.info() != Eigen::Success) {
    throw_input_error("noise model", 0, "the residual covariance is not positive definite");
  }
  return llt.matrixL();
}

CoefficientSpread coefficient_spread(
    const Eigen::MatrixXd& jw, const ImuParameterFlags& est, std::string_view what,
    Eigen::Matrix<double, kNumImuParameters, kNumImuParameters>* out) {
  const std::vector<int> free = free_indices(est);
  Eigen::MatrixXd jf(jw.rows(), static_cast<Eigen::Index>(free.size()));
  for (std::size_t i = 0; i < free.size(); ++i)
    jf.col(static_cast<Eigen::Index>(i)) = jw.col(free[i]);
  const Eigen::MatrixXd cf = inverse_information(
      jf, what, "the Fisher information of the estimated parameters is singular");
  Eigen::Matrix<double, kNumImuParameters, kNumImuParameters> cz =
      Eigen::Matrix<double, kNumImuParameters, kNumImuParameters>::Zero();
  for (std::size_t a = 0; a < free.size(); ++a) {
    for (std::size_t b = 0; b < free.size(); ++b) {
      cz(free[a], free[b]) = cf(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b));
    }
  }
  if (out != nullptr) *out = cz;
  return spread_from_covariance(cz, est);
}

CoefficientSpread spread_from_covariance(
    const Eigen::Matrix<double, kNumImuParameters, kNumImuParameters>& cz,
    const ImuParameterFlags& est) {
  const auto P = canonical_from_parameters();
  const Eigen::VectorXd var = (P * cz * P.transpose()).diagonal();
  CoefficientSpread s;
  for (int i = 0; i < kNumCoefficients; ++i) {
    const auto u = static_cast<std::size_t>(i);
    s.gyro_gauge[u] = std::sqrt(var[i]);
    s.gyro[u] = s.gyro_gauge[u];
  }
  for (std::size_t pair = 0; pair < 3; ++pair) {
    const int sum = 6 + static_cast<int>(pair), diff = 9 + static_cast<int>(pair);
    s.gyro_sums[pair] = est[static_cast<std::size_t>(sum)] ? std::sqrt(cz(sum, sum)) : kNaN;
    const bool both = est[static_cast<std::size_t>(sum)] && est[static_cast<std::size_t>(diff)];
    for (int e : kMisalignmentPairs[pair]) {
      if (!both) s.gyro[static_cast<std::size_t>(e)] = kNaN;
      if (!est[static_cast<std::size_t>(sum)]) s.gyro_gauge[static_cast<std::size_t>(e)] = kNaN;
    }
  }
  for (int i = 0; i < 6; ++i) {
    if (!est[static_cast<std::size_t>(i)])
      s.gyro[static_cast<std::size_t>(i)] = s.gyro_gauge[static_cast<std::size_t>(i)] = kNaN;
  }
  for (int i = 0; i < kNumAccelCoefficients; ++i) {
    s.accel[static_cast<std::size_t>(i)] =
        est[static_cast<std::size_t>(kAccelOffset + i)] ? std::sqrt(var[kAccelOffset + i]) : kNaN;
  }
  return s;
}

namespace {

// The whitened Jacobian of `s` at z (weights at z); names the analysis' source set.
Eigen::MatrixXd start_analysis(const ImuProblem& p, const SourceSet& s, const ImuParameters& z,
                               const ImuSolveOptions& o, SourceSetAnalysis& a) {
  o.validate();
  a.sources = s;
  a.residuals = p.residual_count(s);
  const Eigen::MatrixXd L = imu_weight_factor(p, s, z, o);
  Eigen::VectorXd r;
  Eigen::MatrixXd j;
  p.evaluate(s, z, r, &j);
  return L.triangularView<Eigen::Lower>().solve(j);
}

}  // namespace

namespace {

// Greedy selection in order among the allowed parameters, Gram-Schmidt (twice) against the
// kept columns of the prior-scaled whitened Jacobian js.
void select_determined(const Eigen::MatrixXd& js, const ImuParameterFlags& allowed, double thr,
                       SourceSetAnalysis& a) {
  Eigen::MatrixXd q(js.rows(), 0);
  for (int c : kSelectionOrder) {
    const auto cu = static_cast<std::size_t>(c);
    a.estimated[cu] = false;
    if (!allowed[cu]) continue;
    Eigen::VectorXd v = js.col(c);
    for (int pass = 0; pass < 2 && q.cols() > 0; ++pass) v -= q * (q.transpose() * v);
    a.information[cu] = v.norm();
    if (a.information[cu] >= thr) {
      a.estimated[cu] = true;
      q.conservativeResize(Eigen::NoChange, q.cols() + 1);
      q.col(q.cols() - 1) = v / v.norm();
    }
  }
}

// The variances of z under a selection (0 where held).
Eigen::VectorXd z_variances(const Eigen::MatrixXd& jw, const ImuParameterFlags& est,
                            std::string_view what) {
  Eigen::Matrix<double, kNumImuParameters, kNumImuParameters> cz;
  coefficient_spread(jw, est, what, &cz);
  return cz.diagonal();
}

}  // namespace

SourceSetAnalysis analyse_sources(const ImuProblem& p, const SourceSet& s, const ImuParameters& z,
                                  const ImuParameters& h, const ImuSolveOptions& o) {
  SourceSetAnalysis a;
  const Eigen::MatrixXd jw = start_analysis(p, s, z, o, a);
  const Eigen::MatrixXd js = jw * h.asDiagonal();
  ImuParameterFlags allowed{};
  for (int c = 0; c < kNumImuParameters; ++c) {
    allowed[static_cast<std::size_t>(c)] =
        (c < kAccelOffset || p.data().has_accel) && (!is_quadratic(c) || o.estimate_quadratic);
  }
  const double thr = o.determination_threshold;
  select_determined(js, allowed, thr, a);
  set_ranks(js, a);
  a.bound = coefficient_spread(jw, a.estimated, p.data().source);
  return a;
}

SourceSetAnalysis ladder_rung(const ImuProblem& p, const SourceSet& s, const ImuParameters& z,
                              const ImuParameters& h, const ImuParameterFlags& parameters,
                              const ImuSolveOptions& o) {
  SourceSetAnalysis a;
  const Eigen::MatrixXd jw = start_analysis(p, s, z, o, a);
  const Eigen::MatrixXd js = jw * h.asDiagonal();
  const double thr = o.determination_threshold;
  // The reference: the richest sources the data allow, every parameter of the set free.
  SourceSet richest = SourceSet::only_norm();
  if (p.data().has_accel) richest = SourceSet::norm_vertical();
  if (p.data().has_accel && !p.data().transitions.empty()) richest = SourceSet::all();
  SourceSetAnalysis ref;
  const Eigen::VectorXd full =
      z_variances(start_analysis(p, richest, z, o, ref), parameters, p.data().source);
  // What this rung determines of the set; a parameter whose variance comes out below the
  // reference's is only "determined" because another one is held (a_0 with K2 held under the
  // norm): not determined either, and held in turn, until none is left.
  ImuParameterFlags allowed = parameters;
  for (int round = 0; round <= kNumImuParameters; ++round) {
    select_determined(js, allowed, thr, a);
    const Eigen::VectorXd var = z_variances(jw, a.estimated, p.data().source);
    bool changed = false;
    for (std::size_t i = 0; i < kNumImuParameters; ++i) {
      const auto k = static_cast<Eigen::Index>(i);
      const bool artefact = a.estimated[i] && var[k] < full[k] * (1.0 - 1e-6);
      changed = changed || artefact;
      // What this round holds stays held: K2 must not come in for the a_0 it shadowed.
      allowed[i] = a.estimated[i] && !artefact;
    }
    if (!changed) break;
  }
  set_ranks(js, a);
  a.bound = coefficient_spread(jw, a.estimated, p.data().source);
  return a;
}

ImuSolution solve_imu(const ImuProblem& p, const SourceSet& s, const ImuParameters& start,
                      const ImuParameterFlags& estimated, const ImuSolveOptions& o,
                      const std::function<void(int)>& iteration) {
  o.validate();
  const std::vector<int> free = free_indices(estimated);
  if (free.empty()) throw_input_error(p.data().source, 0, "no parameter can be estimated");
  const Eigen::MatrixXd L = imu_weight_factor(p, s, start, o);
  std::vector<double> x;
  for (int i : free) x.push_back(start[i]);

  ceres::Problem::Options popt;
  popt.cost_function_ownership = ceres::TAKE_OWNERSHIP;
  ceres::Problem problem(popt);
  problem.AddResidualBlock(new WhitenedImuCost(p, s, L, free, start), nullptr, x.data());
  ceres::Solver::Options sopt =
      optim::detail::lm_solver_options({o.lm.max_iterations, o.lm.function_tolerance,
                                        o.lm.gradient_tolerance, o.lm.parameter_tolerance});
  IterationReporter reporter(iteration);
  if (iteration) sopt.callbacks.push_back(&reporter);
  ceres::Solver::Summary summary;
  ceres::Solve(sopt, &problem, &summary);

  ImuSolution sol;
  sol.z = start;
  for (std::size_t i = 0; i < free.size(); ++i) sol.z[free[i]] = x[i];
  split_imu_parameters(sol.z, sol.gyro, sol.accel);
  sol.initial_cost = summary.initial_cost;
  sol.final_cost = summary.final_cost;
  sol.iterations = summary.num_successful_steps;
  sol.evaluations = summary.num_residual_evaluations + summary.num_jacobian_evaluations;
  sol.converged = summary.termination_type == ceres::CONVERGENCE;
  sol.termination = summary.message;
  Eigen::MatrixXd j;
  p.evaluate(s, sol.z, sol.residuals, &j);
  const auto tri = L.triangularView<Eigen::Lower>();
  sol.whitened = tri.solve(sol.residuals);
  const auto dof = static_cast<double>(sol.residuals.size()) - static_cast<double>(free.size());
  sol.reduced_chi2 = dof > 0 ? sol.whitened.squaredNorm() / dof : 0.0;
  sol.std = coefficient_spread(tri.solve(j), estimated, p.data().source, &sol.covariance);
  return sol;
}

}  // namespace fogcal::calib
