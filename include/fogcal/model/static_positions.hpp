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

/// Invariant (check_consistent): N, dwell_s, start_s, labels (and attitudes when present) have
/// one entry per position; dwells are positive and do not overlap in time.
struct StaticPositions {
  OutputMatrix N;               ///< mean outputs, output units, row k = position k
  std::vector<double> dwell_s;  ///< averaging time per position
  /// Start of each averaged dwell, s from the start of the log. Bias instability correlates
  /// dwells close in time, so the noise model needs when each dwell was. Data without times
  /// (a positions CSV without `start_s`) get back-to-back dwells in file order
  /// (assume_back_to_back).
  std::vector<double> start_s;
  std::vector<std::string> labels;                 ///< position labels (CSV `position` column)
  std::optional<std::vector<Attitude>> attitudes;  ///< known attitudes (turntable data)
  std::optional<Geodetic> site;  ///< where the data were taken, when known (latitude at least)
  /// What turning samples into positions split or dropped (gaps, missing rows), one sentence
  /// each; the commands report them as warnings.
  std::vector<std::string> warnings;

  int size() const { return static_cast<int>(N.rows()); }
  /// InputError naming `source` when the parallel arrays disagree in size, a dwell is not
  /// positive, or two dwells overlap.
  void check_consistent(std::string_view source) const;
  /// Fills start_s with back-to-back dwells in order (start_0 = 0).
  void assume_back_to_back();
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
