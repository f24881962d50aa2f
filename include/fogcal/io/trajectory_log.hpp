/// @file
/// A trajectory in time: positions, and optionally ENU velocities and attitudes, at strictly
/// increasing times. The one type for a GNSS/DGPS reference, a simulation's truth and a
/// navigation solution, so that any of them can be compared with, plotted against or written
/// as any other (io/reference_csv.hpp is its file format).
///
/// Invariant (checked by `append`): times strictly increase. `has_velocity` / `has_attitude`
/// say whether every point carries those fields.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "fogcal/geo/attitude.hpp"
#include "fogcal/geo/geodetic.hpp"

namespace fogcal {

struct TrajectoryPoint {
  double t_s = 0.0;
  Geodetic pos;
  Eigen::Vector3d vel_enu_mps = Eigen::Vector3d::Zero();  ///< when the log has_velocity
  Attitude attitude;                                      ///< when the log has_attitude
};

class TrajectoryLog {
 public:
  TrajectoryLog() = default;
  TrajectoryLog(std::string source, bool has_velocity, bool has_attitude)
      : source_(std::move(source)), has_velocity_(has_velocity), has_attitude_(has_attitude) {}

  /// Appends a point; InputError (naming the source) unless its time is after the last one.
  void append(const TrajectoryPoint& p);
  void reserve(std::size_t n) { points_.reserve(n); }

  const std::vector<TrajectoryPoint>& points() const { return points_; }
  const TrajectoryPoint& operator[](std::size_t i) const { return points_[i]; }
  const TrajectoryPoint& front() const { return points_.front(); }
  const TrajectoryPoint& back() const { return points_.back(); }
  std::size_t size() const { return points_.size(); }
  bool empty() const { return points_.empty(); }
  const std::string& source() const { return source_; }
  void set_source(std::string s) { source_ = std::move(s); }
  bool has_velocity() const { return has_velocity_; }
  bool has_attitude() const { return has_attitude_; }

  /// Linear interpolation of the position at t (clamped to the ends).
  Geodetic position_at(double t) const;
  /// Linear interpolation of the velocity at t (clamped; requires has_velocity).
  Eigen::Vector3d velocity_at(double t) const;
  /// Attitude at t, interpolated between neighbours with angle wrapping (requires has_attitude).
  Attitude attitude_at(double t) const;

 private:
  std::vector<TrajectoryPoint> points_;
  std::string source_;
  bool has_velocity_ = false;
  bool has_attitude_ = false;
};

}  // namespace fogcal
