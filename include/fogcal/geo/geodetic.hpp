/// @file
/// A geodetic position on the WGS-84 ellipsoid: latitude and longitude in radians, height above
/// the ellipsoid in metres. The one position type of the library; degrees exist only in files
/// and on the command line, converted once by the readers (`from_degrees`).
#pragma once

#include "fogcal/geo/units.hpp"

namespace fogcal {

struct Geodetic {
  double lat_rad = 0.0;
  double lon_rad = 0.0;
  double h_m = 0.0;

  static constexpr Geodetic from_degrees(double lat_deg, double lon_deg, double h_m = 0.0) {
    return {lat_deg * units::kDeg, lon_deg * units::kDeg, h_m};
  }
  constexpr double lat_deg() const { return lat_rad / units::kDeg; }
  constexpr double lon_deg() const { return lon_rad / units::kDeg; }
  bool operator==(const Geodetic&) const = default;
};

}  // namespace fogcal
