/// @file
/// A multi-position static data set: one averaged triad output per static position, its dwell
/// time and, when the attitude is known (turntable), the body-to-ENU attitude.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "fogcal/geo/attitude.hpp"
#include "fogcal/geo/geodetic.hpp"

namespace fogcal {

/// Per-position mean outputs stored structure-of-arrays (M x 3, column-major: one contiguous
/// array per axis) so that indicator loops vectorise.
using OutputMatrix = Eigen::Matrix<double, Eigen::Dynamic, 3>;

struct StaticPositions {
  OutputMatrix N;                   ///< mean outputs, output units, row k = position k
  std::vector<double> dwell_s;      ///< averaging time per position
  std::vector<std::string> labels;  ///< position labels (CSV `position` column)
  std::optional<std::vector<Attitude>> attitudes;  ///< known attitudes (turntable data)
  std::optional<Geodetic> site;  ///< where the data were taken, when known (latitude at least)

  int size() const { return static_cast<int>(N.rows()); }
  /// Throws InputError naming `source` unless the positions can determine the 9 observable
  /// coefficient combinations: the compensated outputs must lie on one ellipsoid
  /// |M N - b| = w_ie, a quadric with 10 monomial coefficients (9 up to scale), so the
  /// M x 10 matrix of monomials [x^2 y^2 z^2 xy xz yz x y z 1] must have rank 9. Fewer than 9
  /// positions, or duplicated attitudes leaving fewer than 9 distinct ones, fail this test.
  void check_determinable(std::string_view source) const;
  /// Numerical rank of that monomial matrix (outputs scaled to unit size first; singular values
  /// below 1e-3 of the largest count as zero, well above the noise of averaged outputs).
  int quadric_rank() const;
  /// Keeps the rows listed in `rows` (bootstrap, subsets), in that order.
  StaticPositions select(const std::vector<int>& rows) const;
};

}  // namespace fogcal
