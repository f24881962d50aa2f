/// @file
/// A log's body axes mapped onto fogcal's (`--axes-map`, docs/formats.md "Other body frames"):
/// fogcal's frame is Right-Forward-Up (io/imu_log.hpp); a vendor's may be Forward-Right-Down,
/// NED-aligned or merely wired differently. The map "y,x,-z" reads: fogcal's x is the file's y,
/// fogcal's y is the file's x, fogcal's z is minus the file's z, i.e. v_fogcal = M v_file with
/// M a signed permutation matrix. One map applies to the gyro and the accelerometer triads
/// alike (a triad is one rigid frame).
///
/// Handedness: M must be a rotation, det M = +1. A map with det -1 mirrors the frame; it turns a
/// right-handed triad into a left-handed one, and the rotation source (which integrates turns)
/// and the Earth-rate directions would then be wrong in sign: refused, saying so (a file whose
/// axes truly form a left-handed set is not a body frame fogcal can model).
#pragma once

#include <array>
#include <string>
#include <string_view>

#include <Eigen/Core>

namespace fogcal {

struct AxesMap {
  std::array<int, 3> from{0, 1, 2};     ///< fogcal axis i is the file's axis from[i]
  std::array<double, 3> sign{1, 1, 1};  ///< with this sign

  bool identity() const {
    return from == std::array<int, 3>{0, 1, 2} && sign[0] > 0 && sign[1] > 0 && sign[2] > 0;
  }
  /// det M: +1 for a rotation, -1 for a mirror.
  double determinant() const;
  /// The map as text ("y,x,-z").
  std::string text() const;
  /// v_fogcal = M v_file.
  Eigen::Vector3d apply(const Eigen::Vector3d& v) const {
    return {sign[0] * v[from[0]], sign[1] * v[from[1]], sign[2] * v[from[2]]};
  }
  /// Applies M to every row of an n x 3 matrix (samples as rows), in place.
  template <typename Derived>
  void apply_rows(Eigen::MatrixBase<Derived>& m) const {
    if (identity()) return;
    const Eigen::MatrixXd copy = m;
    for (int i = 0; i < 3; ++i)
      m.col(i) = sign[static_cast<std::size_t>(i)] * copy.col(from[static_cast<std::size_t>(i)]);
  }
};

/// Parses "x,y,z"-style maps: three comma-separated entries, each x, y or z with an optional
/// sign, every axis once. OptionError naming `field` for anything else and for a mirror (det -1).
AxesMap parse_axes_map(std::string_view text, std::string_view field);

}  // namespace fogcal
