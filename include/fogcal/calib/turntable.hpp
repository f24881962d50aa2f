/// @file
/// Conventional multi-position turntable calibration (algorithms.md §8, the paper's baseline).
/// With known attitudes the body-frame input w_k is known (Earth rate, plus a known table rate
/// for rate-table rows), and the model N = K (E w + w0) is linear in A = K E and n0 = K w0:
///
///   N_k = A w_k + n0    =>  per axis i:  N_k,i = [w_k^T 1] [A_i.^T ; n0_i]
///
/// solved by linear least squares (one M x 4 design shared by the three axes, column-equilibrated
/// SVD). All 12 coefficients follow: K_i = A_ii, Egij = A_ij / A_ii, w0 = K^-1 n0. Earth rate
/// alone (15 deg/h) determines A only as well as 15 deg/h allows; rate-table rows (e.g.
/// +-100 deg/s about each axis) pin the scale factors. A design of rank < 4 is refused.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "fogcal/model/coefficients.hpp"
#include "fogcal/model/static_positions.hpp"

namespace fogcal::calib {

/// One rate-table row: the mean output while the body turns at a known rate.
struct RateTableRow {
  Eigen::Vector3d input_dph;  ///< total body-frame input rate (table rate + Earth rate), deg/h
  Eigen::Vector3d N;          ///< mean output, output units
};

struct TurntableOptions {
  std::optional<Geodetic> site;         ///< overrides StaticPositions::site
  std::vector<RateTableRow> rate_rows;  ///< optional rate-table rows
  double rank_tolerance = 1e-10;        ///< relative, on the equilibrated design
  void validate() const;                ///< OptionError naming the field
};

struct TurntableResult {
  Coefficients coefficients;
  Eigen::Matrix3d A;          ///< K E
  Eigen::Vector3d n0;         ///< K w0
  double residual_rms = 0.0;  ///< of N_k - A w_k - n0, output units
  /// Covariance of the 12 coefficients (canonical order) from the residual scatter of each
  /// axis, s_i^2 (H^T H)^-1 per axis and the delta method to K_i = A_ii, Egij = A_ij / A_ii,
  /// w0_i = n0_i / A_ii (axes independent); NaN when rows <= 4.
  Eigen::Matrix<double, kNumCoefficients, kNumCoefficients> covariance;
  std::array<double, kNumCoefficients> std_coefficients{};
  double condition_number = 0.0;  ///< of the equilibrated design
  int rows = 0;
  std::string summary() const;
};

/// Body-frame Earth-rate inputs w_k (deg/h) of the known attitudes.
std::vector<Eigen::Vector3d> turntable_inputs_dph(const StaticPositions& data, double lat_rad);

/// InputError when the attitudes or the latitude are missing or the design is rank-deficient.
TurntableResult calibrate_turntable(const StaticPositions& data,
                                    const TurntableOptions& options = {});

}  // namespace fogcal::calib
