/// @file
/// The linear error model of a navigation run in the gyro coefficients: to first order the
/// final North/East error of a run navigated with coefficients c is
///
///   e(c) = e(c0) + H (c - c0),   H = d(final North, East error) / dc   (2 x 12, m per unit)
///
/// with H measured on the run itself by forward differences: the log is navigated with c0 and
/// with c0 + h_i u_i for each coefficient i (one reading of the log: `navigate_stream` takes all
/// 13 sets at once). This is the linear ψ-angle model of navigation.md (on a self-aligned static
/// run, ≈ R cos L ε t for a polar-axis rate error ε, ≈ 1018 nmi per deg/h per 24 h at 45°), but
/// measured for any trajectory and alignment, including the alignment's own response to the
/// coefficients (a self-aligned run absorbs the east rate error into heading).
///
/// Propagation: a coefficient set c with covariance Σ (its estimation uncertainty) gives
/// e ~ N(μ, P), μ = e(c0) + H (c - c0), P = H Σ Hᵀ; the final horizontal error |e| then has
/// E|e|² = |μ|² + tr P exactly, and E|e| is integrated numerically (midpoint rule over the
/// Rayleigh quantiles of the radius and uniform angles, 200 x 64 nodes; exact to < 0.1 %).
///
/// Sensor noise is not in the model: it predicts what the coefficients alone do.
/// Misalignment steps also move the unobservable antisymmetric parts (a rotation of the triad);
/// a covariance from an Earth-rate recalibration does not (its gauge is held).
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

#include "fogcal/model/coefficients.hpp"
#include "fogcal/model/imu_coefficients.hpp"
#include "fogcal/nav/navigate.hpp"

namespace fogcal::nav {

/// A coefficient covariance, canonical order, the coefficients' units squared.
using CoefficientCovariance = Eigen::Matrix<double, kNumCoefficients, kNumCoefficients>;

/// Forward-difference steps [choice]: scale factors 10 ppm of their value, biases 0.001 deg/h,
/// misalignments 1e-5 rad (2 arcsec). Large against the rounding of the navigation (mm), small
/// enough for the error to stay linear (each moves a 24 h static run by < 2 nmi).
std::array<double, kNumCoefficients> sensitivity_steps(const Coefficients& at);

/// The 12 sets `at` + steps[i] u_i, canonical order (accelerometer coefficients unchanged).
std::vector<ImuCoefficients> perturbed_sets(const ImuCoefficients& at,
                                            const std::array<double, kNumCoefficients>& steps);

struct ErrorSensitivity {
  Coefficients at;                                       ///< c0
  Eigen::Vector2d final_ne_m = Eigen::Vector2d::Zero();  ///< e(c0): final (North, East), m
  Eigen::Matrix<double, 2, kNumCoefficients> h =
      Eigen::Matrix<double, 2, kNumCoefficients>::Zero();  ///< m per coefficient unit
  std::array<double, kNumCoefficients> steps{};
};

/// H from the run at c0 and the 12 perturbed runs (in the order of perturbed_sets).
ErrorSensitivity error_sensitivity(const Coefficients& at, const NavigateResult& base,
                                   const std::vector<NavigateResult>& perturbed,
                                   const std::array<double, kNumCoefficients>& steps);

/// The model's final horizontal error of set `c` with covariance `cov` (nullptr: exact).
struct PredictedError {
  double mean_m = 0.0;                                  ///< E|e|
  double std_m = 0.0;                                   ///< sqrt(E|e|² - (E|e|)²)
  Eigen::Vector2d ne_m = Eigen::Vector2d::Zero();       ///< μ (North, East)
  Eigen::Matrix2d cov_ne_m2 = Eigen::Matrix2d::Zero();  ///< P
};
PredictedError predict_final_error(const ErrorSensitivity& s, const Coefficients& c,
                                   const CoefficientCovariance* cov = nullptr);

}  // namespace fogcal::nav
