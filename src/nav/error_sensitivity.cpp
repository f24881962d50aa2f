#include "fogcal/nav/error_sensitivity.hpp"

#include <cmath>

#include <Eigen/Eigenvalues>

#include "fogcal/core/error.hpp"

namespace fogcal::nav {

namespace {

constexpr double kScaleStepRel = 1e-5;      // 10 ppm
constexpr double kBiasStepDph = 1e-3;       // deg/h
constexpr double kMisalignmentStep = 1e-5;  // rad
constexpr int kRadiusNodes = 200;
constexpr int kAngleNodes = 64;

Eigen::Vector2d final_ne(const NavigateResult& r) {
  return {r.errors.final_north_m, r.errors.final_east_m};
}

}  // namespace

std::array<double, kNumCoefficients> sensitivity_steps(const Coefficients& at) {
  std::array<double, kNumCoefficients> h{};
  for (int i = 0; i < kNumCoefficients; ++i) {
    const auto u = static_cast<std::size_t>(i);
    if (i <= Kgz) {
      h[u] = kScaleStepRel * std::abs(at[i]);
    } else if (i <= wzo) {
      h[u] = kBiasStepDph;
    } else {
      h[u] = kMisalignmentStep;
    }
  }
  return h;
}

std::vector<ImuCoefficients> perturbed_sets(const ImuCoefficients& at,
                                            const std::array<double, kNumCoefficients>& steps) {
  std::vector<ImuCoefficients> out(kNumCoefficients, at);
  for (int i = 0; i < kNumCoefficients; ++i) {
    out[static_cast<std::size_t>(i)].gyro[i] += steps[static_cast<std::size_t>(i)];
  }
  return out;
}

ErrorSensitivity error_sensitivity(const Coefficients& at, const NavigateResult& base,
                                   const std::vector<NavigateResult>& perturbed,
                                   const std::array<double, kNumCoefficients>& steps) {
  if (perturbed.size() != static_cast<std::size_t>(kNumCoefficients)) {
    throw_option_error("perturbed", "needs one run per coefficient (12)");
  }
  ErrorSensitivity s;
  s.at = at;
  s.steps = steps;
  s.final_ne_m = final_ne(base);
  for (int i = 0; i < kNumCoefficients; ++i) {
    const auto u = static_cast<std::size_t>(i);
    s.h.col(i) = (final_ne(perturbed[u]) - s.final_ne_m) / steps[u];
  }
  return s;
}

PredictedError predict_final_error(const ErrorSensitivity& s, const Coefficients& c,
                                   const CoefficientCovariance* cov) {
  PredictedError p;
  Eigen::Matrix<double, kNumCoefficients, 1> d;
  for (int i = 0; i < kNumCoefficients; ++i) d[i] = c[i] - s.at[i];
  p.ne_m = s.final_ne_m + s.h * d;
  if (cov != nullptr) p.cov_ne_m2 = s.h * (*cov) * s.h.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(p.cov_ne_m2);
  const Eigen::Vector2d lambda = eig.eigenvalues().cwiseMax(0.0);
  const Eigen::Matrix2d root = eig.eigenvectors() * lambda.cwiseSqrt().asDiagonal();
  double sum = 0.0;
  if (lambda.maxCoeff() > 0.0) {
    // e = μ + root z, z ~ N(0, I): radius from the Rayleigh quantiles, angles uniform.
    for (int i = 0; i < kRadiusNodes; ++i) {
      const double r = std::sqrt(-2.0 * std::log(1.0 - (i + 0.5) / kRadiusNodes));
      for (int j = 0; j < kAngleNodes; ++j) {
        const double a = 2.0 * M_PI * (j + 0.5) / kAngleNodes;
        sum += (p.ne_m + root * Eigen::Vector2d(r * std::cos(a), r * std::sin(a))).norm();
      }
    }
    p.mean_m = sum / (kRadiusNodes * kAngleNodes);
  } else {
    p.mean_m = p.ne_m.norm();
  }
  const double second = p.ne_m.squaredNorm() + p.cov_ne_m2.trace();
  p.std_m = std::sqrt(std::max(0.0, second - p.mean_m * p.mean_m));
  return p;
}

}  // namespace fogcal::nav
