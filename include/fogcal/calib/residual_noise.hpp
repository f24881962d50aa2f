/// @file
/// The noise of the norm residuals r_k = |w_hat_k| - w_ie (model/indicator.hpp) of a static
/// data set, from the gyro noise model (sim/gyro_noise.hpp), the same model the simulator draws
/// from. This is what the Cramér-Rao bound (calib/cramer_rao.hpp) and the generalised least
/// squares (calib/least_squares.hpp) weigh the residuals with.
///
/// A rate error dw_k at position k (deg/h, body) moves r_k by u_k^T dw_k with u_k = w_k / |w_k|
/// (w_k the compensated rate at `at`). Per axis a the dwell means of the noise have the joint
/// covariance C_a (noise/dwell_covariance.hpp: white noise N^2/T, flicker bias instability as a
/// log-spaced Gauss-Markov sum correlating neighbouring dwells, rate random walk), and the
/// per-position scale-factor jitter j adds j^2 w_i^2 on axis i, independently per position:
///
///   Cov(r_k, r_l) = sum_a u_k,a u_l,a C_a(k,l) + delta_kl j^2 sum_i w_k,i^4 / |w_k|^2.
///
/// The dwell times come from StaticPositions::start_s / dwell_s. Data whose dwells overlap in
/// time (a bootstrap sample repeating a position) get the diagonal only: the correlation
/// between dwells is then undefined and is dropped (`correlated` false in the result).
#pragma once

#include <Eigen/Core>

#include "fogcal/model/coefficients.hpp"
#include "fogcal/model/static_positions.hpp"
#include "fogcal/sim/gyro_noise.hpp"

namespace fogcal::calib {

struct ResidualNoise {
  Eigen::MatrixXd covariance;  ///< M x M, (deg/h)^2
  Eigen::MatrixXd cholesky;    ///< lower factor L, covariance = L L^T
  bool correlated = true;      ///< false: dwells overlap, the diagonal only
  /// sqrt(diag(covariance)), deg/h.
  Eigen::VectorXd sigma() const { return covariance.diagonal().cwiseSqrt(); }
  /// L^-1 x (whitening).
  Eigen::MatrixXd whiten(const Eigen::MatrixXd& x) const;
};

/// The residual covariance at `at` (presets or an estimate). InputError when it is singular
/// (every noise term zero) or the data are inconsistent.
ResidualNoise residual_noise(const StaticPositions& data, const Coefficients& at,
                             const GyroNoiseOptions& noise);

/// The same covariance with each axis' dwell-mean noise taken about its average over the dwells
/// (weighted by their lengths): C -> P C P^T, P = I - 1 w^T, the part of the noise a bias
/// estimate cannot absorb (calib/gyro_bias_figures.hpp). Singular in general: no factor.
Eigen::MatrixXd residual_covariance_about_average(const StaticPositions& data,
                                                  const Coefficients& at,
                                                  const GyroNoiseOptions& noise);

}  // namespace fogcal::calib
