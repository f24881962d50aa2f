/// @file
/// An IMU log in memory, whatever file it came from: per-sample gyro and (optional)
/// accelerometer data in the body frame (Right-Forward-Up), as increments over each sample
/// interval in SI units. Readers of other conventions (NED/FRD, rate outputs) convert at the edge.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "fogcal/geo/attitude.hpp"
#include "fogcal/geo/geodetic.hpp"

namespace fogcal {

struct ImuLog {
  std::vector<double> t_s;      ///< time stamp at the end of each sample interval, s
  Eigen::Matrix3Xd dtheta_rad;  ///< angle increments, rad (column k = sample k)
  Eigen::Matrix3Xd dv_mps;      ///< velocity increments, m/s (0 x 0 when there is no accelerometer)
  double dt_s = 0.0;            ///< nominal sample interval, s
  std::string source;           ///< file name, for messages

  // Header information some formats carry (PSINS): initial state and site.
  std::optional<Attitude> att0;             ///< initial attitude
  std::optional<Eigen::Vector3d> vel0_enu;  ///< m/s
  std::optional<Geodetic> pos0;             ///< initial position
  std::optional<double> gravity_mps2;       ///< local g stated by the file

  std::size_t size() const { return t_s.size(); }
  bool has_accel() const { return dv_mps.cols() == dtheta_rad.cols() && dv_mps.cols() > 0; }
};

}  // namespace fogcal
