/// @file
/// Rotation vectors and their quaternions (Savage 1998, ch. 3): the small-angle-safe maps the
/// mechanisation, the alignment and the transition integration of calibration share.
#pragma once

#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace fogcal {

/// Rotation vector -> unit quaternion (Taylor series for small angles: no cancellation).
inline Eigen::Quaterniond quaternion_from_rotation_vector(const Eigen::Vector3d& phi) {
  const double n2 = phi.squaredNorm();
  double c = 0.0;
  double s = 0.0;  // sin(|phi|/2) / |phi|
  if (n2 < 1e-6) {
    c = 1.0 - n2 / 8.0 + n2 * n2 / 384.0;
    s = 0.5 - n2 / 48.0 + n2 * n2 / 3840.0;
  } else {
    const double n = std::sqrt(n2);
    c = std::cos(0.5 * n);
    s = std::sin(0.5 * n) / n;
  }
  return Eigen::Quaterniond(c, s * phi.x(), s * phi.y(), s * phi.z());
}

/// Unit quaternion -> rotation vector (|phi| <= pi; the sign of q is chosen so w >= 0).
inline Eigen::Vector3d rotation_vector_from_quaternion(const Eigen::Quaterniond& q_in) {
  const Eigen::Quaterniond q = q_in.w() < 0.0 ? Eigen::Quaterniond(-q_in.coeffs()) : q_in;
  const double s = q.vec().norm();
  if (s < 1e-8) return 2.0 * q.vec() / q.w();  // small angle: phi = 2 v / w to O(|phi|^3)
  return 2.0 * std::atan2(s, q.w()) / s * q.vec();
}

/// The cross-product matrix [v x].
inline Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

}  // namespace fogcal
