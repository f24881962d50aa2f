/// @file
/// Attitude of the body: Euler angles in the PSINS convention and the rotations they define.
///
///   C_b^n = Rz(yaw) Rx(pitch) Ry(roll)
///
/// navigation frame ENU (East-North-Up), body frame Right-Forward-Up, yaw positive
/// counter-clockwise seen from above (west of north). The angles are kept in degrees, as files
/// and users give them; every rotation is computed from them here and nowhere else.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace fogcal {

struct Attitude {
  double roll_deg = 0.0;
  double pitch_deg = 0.0;
  double yaw_deg = 0.0;
  bool operator==(const Attitude&) const = default;
};

/// Body-to-navigation DCM C_b^n.
Eigen::Matrix3d dcm_from_attitude(const Attitude& a);
/// Euler attitude of a DCM (pitch = +-90 deg resolves to roll = 0).
Attitude attitude_from_dcm(const Eigen::Matrix3d& c_bn);
/// The unit quaternion of C_b^n.
Eigen::Quaterniond quaternion_from_attitude(const Attitude& a);
/// Euler attitude of a unit quaternion q_bn.
Attitude attitude_from_quaternion(const Eigen::Quaterniond& q_bn);

}  // namespace fogcal
