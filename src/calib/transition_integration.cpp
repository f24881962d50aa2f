#include "fogcal/calib/transition_integration.hpp"

#include <cmath>

#include <Eigen/Geometry>

#include "fogcal/geo/rotation.hpp"
#include "fogcal/geo/units.hpp"
#include "fogcal/nav/mechanisation.hpp"

namespace fogcal::calib {

Eigen::Matrix3d so3_left_jacobian(const Eigen::Vector3d& phi) {
  const double t2 = phi.squaredNorm();
  double a = 0.0, b = 0.0;  // (1 - cos t)/t^2, (t - sin t)/t^3
  if (t2 < 1e-8) {
    a = 0.5 - t2 / 24.0 + t2 * t2 / 720.0;
    b = 1.0 / 6.0 - t2 / 120.0 + t2 * t2 / 5040.0;
  } else {
    const double t = std::sqrt(t2);
    a = (1.0 - std::cos(t)) / t2;
    b = (t - std::sin(t)) / (t2 * t);
  }
  const Eigen::Matrix3d s = skew(phi);
  return Eigen::Matrix3d::Identity() + a * s + b * s * s;
}

TransitionRotation integrate_transition(const Eigen::Matrix3Xd& gyro, double dt,
                                        const CompensationMap<double>& m, bool sensitivity,
                                        const Eigen::Vector3d& white_dph2s) {
  TransitionRotation r;
  r.with_sensitivity = sensitivity;
  const Eigen::Index n = gyro.cols() - 1;
  r.duration_s = static_cast<double>(n) * dt;
  const double to_rad = dt * units::kDph;  // deg/h over one interval -> rad
  auto increment = [&](Eigen::Index i) {
    Eigen::Vector3d w;
    m.apply(gyro.col(i).data(), w.data());
    return Eigen::Vector3d(w * to_rad);
  };
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  Eigen::Vector3d prev = increment(0);
  // Coefficient of d(dtheta_{i-1}) not yet complete (its A_{i-1} "current" part).
  Eigen::Matrix3d pending = Eigen::Matrix3d::Zero();
  const Eigen::Matrix3d white = white_dph2s.asDiagonal() * (units::kDph * units::kDph * dt);
  for (Eigen::Index i = 1; i <= n; ++i) {
    const Eigen::Vector3d cur = increment(i);
    if (sensitivity) {
      const Eigen::Matrix3d w =
          q.toRotationMatrix() * so3_left_jacobian(nav::coning_rotation_vector(prev, cur));
      const Eigen::Matrix3d a_cur = w * (Eigen::Matrix3d::Identity() + skew(prev / 12.0));
      const Eigen::Matrix3d a_prev = -w * skew(cur / 12.0);
      // d(dtheta_{i-1}) is now complete: pending (from step i-1) + a_prev.
      const Eigen::Matrix3d c_prev = pending + a_prev;
      const Eigen::Vector3d n_prev = gyro.col(i - 1) * to_rad;
      const Eigen::Vector3d n_cur = gyro.col(i) * to_rad;
      for (int b = 0; b < 3; ++b) {
        for (int c = 0; c < 3; ++c) {
          r.d_dM.col(3 * b + c) += a_cur.col(b) * n_cur[c] + a_prev.col(b) * n_prev[c];
        }
      }
      r.rate_sensitivity += (a_cur + a_prev) * to_rad;
      r.jitter_sensitivity += a_cur * cur.asDiagonal();
      r.jitter_sensitivity += a_prev * prev.asDiagonal();
      r.white_covariance += c_prev * white * c_prev.transpose();
      pending = a_cur;
    }
    nav::Mechanisation::update_body_attitude(q, prev, cur, true);
    prev = cur;
  }
  if (sensitivity) r.white_covariance += pending * white * pending.transpose();
  r.rotation = q.toRotationMatrix();
  return r;
}

}  // namespace fogcal::calib
