// Attitude conventions (PSINS Euler angles, geo/attitude.hpp): the DCM against hand-worked
// rotations, the Euler and quaternion round trips.
#include "fogcal/geo/attitude.hpp"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "fogcal/geo/rotation.hpp"
#include "fogcal/sim/attitudes.hpp"

namespace fogcal {
namespace {

TEST(Attitude, DcmMatchesPsinsConvention) {
  // Pitch up 30 deg: the forward axis (body y) rises.
  const Eigen::Matrix3d c = dcm_from_attitude({0.0, 30.0, 0.0});
  EXPECT_NEAR((c * Eigen::Vector3d::UnitY()).z(), 0.5, 1e-12);
  // Yaw 90 deg (counter-clockwise): forward points west.
  const Eigen::Matrix3d y = dcm_from_attitude({0.0, 0.0, 90.0});
  EXPECT_NEAR((y * Eigen::Vector3d::UnitY()).x(), -1.0, 1e-12);
  // Roll right-wing-down positive: the right axis (body x) sinks for positive roll.
  const Eigen::Matrix3d r = dcm_from_attitude({20.0, 0.0, 0.0});
  EXPECT_LT((r * Eigen::Vector3d::UnitX()).z(), 0.0);
}

TEST(Attitude, EulerRoundTrip) {
  for (const auto& a : random_attitudes(200, 3)) {
    const Eigen::Matrix3d c = dcm_from_attitude(a);
    EXPECT_LT((dcm_from_attitude(attitude_from_dcm(c)) - c).norm(), 1e-10);
  }
  for (const auto& a : cube_attitudes_24()) {
    const Eigen::Matrix3d c = dcm_from_attitude(a);
    EXPECT_LT((dcm_from_attitude(attitude_from_dcm(c)) - c).norm(), 1e-10);
  }
}

TEST(Attitude, QuaternionAgreesWithTheDcm) {
  for (const auto& a : random_attitudes(50, 11)) {
    const Eigen::Quaterniond q = quaternion_from_attitude(a);
    EXPECT_NEAR(q.norm(), 1.0, 1e-12);
    EXPECT_LT((q.toRotationMatrix() - dcm_from_attitude(a)).norm(), 1e-12);
    const Attitude b = attitude_from_quaternion(q);
    EXPECT_LT((dcm_from_attitude(b) - dcm_from_attitude(a)).norm(), 1e-10);
  }
}

TEST(Rotation, RotationVectorRoundTripAndSmallAngles) {
  const Eigen::Vector3d phi(0.3, -0.2, 0.1);
  const Eigen::Quaterniond q = quaternion_from_rotation_vector(phi);
  // Against Eigen's own angle-axis (an independent construction).
  const Eigen::Quaterniond e(Eigen::AngleAxisd(phi.norm(), phi.normalized()));
  EXPECT_LT((q.coeffs() - e.coeffs()).norm(), 1e-14);
  EXPECT_LT((rotation_vector_from_quaternion(q) - phi).norm(), 1e-14);
  // A tiny rotation (the series branch) and the zero rotation.
  const Eigen::Vector3d tiny(1e-12, -2e-12, 3e-12);
  EXPECT_LT((rotation_vector_from_quaternion(quaternion_from_rotation_vector(tiny)) - tiny).norm(),
            1e-24);
  EXPECT_NEAR(quaternion_from_rotation_vector(Eigen::Vector3d::Zero()).w(), 1.0, 0.0);
  // skew(a) b = a x b.
  const Eigen::Vector3d a(1, 2, 3), b(-4, 5, 0.5);
  EXPECT_LT((skew(a) * b - a.cross(b)).norm(), 1e-14);
}

}  // namespace
}  // namespace fogcal
