/// @file
/// The rotation of a transition between two dwells, measured by the compensated gyros
/// (spec/full-imu.md "Information per transition"), and its first-order sensitivities.
///
/// Compensation per sample i (model/fog_model.hpp): dtheta_i = (M N_i - b) dt (rad), with
/// w_hat = M N - b the exact inverse of N = K (E w + w0). Integration with the mechanisation's
/// own body attitude update (nav::Mechanisation::update_body_attitude, the two-sample coning
/// correction phi_i = dtheta_i + dtheta_{i-1} x dtheta_i / 12):
///
///   q_i = q_{i-1} (x) q(phi_i),   Q = C(q_n) = C_{b(end)}^{b(start)}   (inertial rotation)
///
/// Sensitivities, left perturbations in the start frame, Q -> (I + [dpsi x]) Q: a change
/// d(phi_i) adds C_{i-1} J_l(phi_i) d(phi_i) (J_l the left Jacobian of SO(3)), and
///   d(phi_i) = (I + [dtheta_{i-1} x]/12) d(dtheta_i) - [dtheta_i x]/12 d(dtheta_{i-1}),
/// so dpsi = sum_i A_i d(dtheta_i) with A_i collecting both terms. From the A_i:
///   - coefficients: d(dtheta_i) = (dM N_i - db) dt, so dpsi/dM_{bc} = sum_i A_i(:,b) N_i[c] dt
///     (3 x 9, `d_dM`) and dpsi/db = -sum_i A_i dt (`rate_sensitivity`, also the response to a
///     constant rate error);
///   - per-axis scale jitter j (dtheta_i -> (1 + j) o dtheta_i): sum_i A_i diag(dtheta_i);
///   - white rate noise of density N_a^2 per axis: Cov(dpsi) = sum_i A_i diag(N^2) A_i^T dt.
///
/// The Earth's rotation during the transition is removed by the caller:
/// C_{end}^{start} (Earth-fixed) = exp(-[w x] T) Q with w the Earth rate in the start frame.
#pragma once

#include <Eigen/Core>

#include "fogcal/model/fog_model.hpp"

namespace fogcal::calib {

struct TransitionRotation {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  ///< Q, start <- end, inertial
  double duration_s = 0.0;
  bool with_sensitivity = false;
  /// dpsi / dM (3 x 9, M row-major as in CompensationMap), rad per (deg/h per output unit).
  Eigen::Matrix<double, 3, 9> d_dM = Eigen::Matrix<double, 3, 9>::Zero();
  /// dpsi / d(rate error) (3 x 3), rad per deg/h: the response to a constant rate error
  /// (dpsi/db = -rate_sensitivity).
  Eigen::Matrix3d rate_sensitivity = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d jitter_sensitivity = Eigen::Matrix3d::Zero();  ///< dpsi / dj, rad
  Eigen::Matrix3d white_covariance = Eigen::Matrix3d::Zero();    ///< Cov(dpsi), rad^2

  /// dpsi / dx (3 x n) for parameters x whose compensation-map derivatives are `dM_dx` (9 x n)
  /// and `db_dx` (3 x n).
  Eigen::Matrix3Xd parameter_sensitivity(const Eigen::Matrix<double, 9, Eigen::Dynamic>& dM_dx,
                                         const Eigen::Matrix3Xd& db_dx) const {
    return d_dM * dM_dx - rate_sensitivity * db_dx;
  }
};

/// Integrates `gyro` (3 x (n + 1) rates in the FOG model's input units; column 0 is the coning
/// history, columns 1..n are integrated) sampled every dt_s with the compensation map `m`
/// (deg/h). `white_dph2s` is the per-axis white rate noise density N^2 ((deg/h)^2 s) for the
/// covariance; the sensitivities are computed only when `sensitivity` is true.
TransitionRotation integrate_transition(
    const Eigen::Matrix3Xd& gyro, double dt_s, const CompensationMap<double>& m, bool sensitivity,
    const Eigen::Vector3d& white_dph2s = Eigen::Vector3d::Zero());

/// The left Jacobian of SO(3), J_l(phi) = I + (1 - cos t)/t^2 [phi x] + (t - sin t)/t^3
/// [phi x]^2 (t = |phi|; series below 1e-4 rad): Exp(phi + d) = Exp(J_l(phi) d) Exp(phi).
Eigen::Matrix3d so3_left_jacobian(const Eigen::Vector3d& phi);

}  // namespace fogcal::calib
