#include "fogcal/geo/attitude.hpp"

#include <algorithm>
#include <cmath>

#include "fogcal/geo/units.hpp"

namespace fogcal {

using units::kDeg;

Eigen::Matrix3d dcm_from_attitude(const Attitude& a) {
  const double r = a.roll_deg * kDeg, p = a.pitch_deg * kDeg, y = a.yaw_deg * kDeg;
  const Eigen::Matrix3d rz = Eigen::AngleAxisd(y, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3d rx = Eigen::AngleAxisd(p, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Matrix3d ry = Eigen::AngleAxisd(r, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return rz * rx * ry;
}

Attitude attitude_from_dcm(const Eigen::Matrix3d& c) {
  Attitude a;
  const double s = std::clamp(c(2, 1), -1.0, 1.0);
  a.pitch_deg = std::asin(s) / kDeg;
  if (std::abs(s) < 1.0 - 1e-12) {
    a.roll_deg = std::atan2(-c(2, 0), c(2, 2)) / kDeg;
    a.yaw_deg = std::atan2(-c(0, 1), c(1, 1)) / kDeg;
  } else {  // gimbal lock: roll and yaw combine; put it all in yaw
    a.roll_deg = 0.0;
    a.yaw_deg = std::atan2(c(1, 0), c(0, 0)) / kDeg;
  }
  return a;
}

Eigen::Quaterniond quaternion_from_attitude(const Attitude& a) {
  return Eigen::Quaterniond(dcm_from_attitude(a));
}

Attitude attitude_from_quaternion(const Eigen::Quaterniond& q_bn) {
  return attitude_from_dcm(q_bn.toRotationMatrix());
}

}  // namespace fogcal
