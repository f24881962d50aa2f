/// @file
/// Navigation error metrics. Positioning error (paper eq. 15):
///   e = R sqrt(dlat^2 + (dlon cos lat)^2),   dlat, dlon in rad, R = WGS-84 a,
/// with the North error R dlat and the East error R dlon cos lat against a reference
/// (a reference trajectory interpolated in time, or a fixed point such as the start of a static
/// run). Final, maximum and RMS over the series.
#pragma once

#include <vector>

#include "fogcal/geo/geodetic.hpp"
#include "fogcal/io/trajectory_log.hpp"

namespace fogcal::nav {

/// Position errors over time.
struct PositionErrors {
  std::vector<double> t_s;
  std::vector<double> north_m;
  std::vector<double> east_m;
  std::vector<double> horizontal_m;  ///< eq. 15
  double final_m = 0.0;
  double max_m = 0.0;
  double rms_m = 0.0;
  double final_north_m = 0.0;
  double final_east_m = 0.0;
};

/// Builds a PositionErrors series point by point (the navigation adds each output point as it
/// is computed; position_errors below add a whole trajectory). Memory does not grow with the
/// log: the final, maximum and RMS errors use every point, while the kept series is thinned by
/// two whenever it reaches kMaxPoints (deterministic by count, so series of the same length
/// stay index-aligned) and always ends with the last point.
class PositionErrorSeries {
 public:
  static constexpr std::size_t kMaxPoints = 16384;
  /// Appends the error of `p` against `reference` at time t.
  void add(double t, const Geodetic& reference, const Geodetic& p);
  bool empty() const { return count_ == 0; }
  /// The series with its final, maximum and RMS values.
  PositionErrors finish();

 private:
  void keep(double t, double n, double e, double h);
  PositionErrors e_;
  double ss_ = 0.0;
  std::size_t count_ = 0;   // points added
  std::size_t stride_ = 1;  // every stride_-th point is kept
  double last_[4] = {0, 0, 0, 0};
  bool last_kept_ = true;
};

/// Paper eq. 15 in m between two positions.
double positioning_error_m(const Geodetic& reference, const Geodetic& p);

/// Errors of `nav` against a fixed point.
PositionErrors position_errors(const TrajectoryLog& nav, const Geodetic& origin);
/// Errors against a reference interpolated at each navigation time (points outside the
/// reference's time span are skipped; InputError when no time is common).
PositionErrors position_errors(const TrajectoryLog& nav, const TrajectoryLog& reference);

}  // namespace fogcal::nav
