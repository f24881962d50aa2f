/// @file
/// The joint gyro + accelerometer calibration problem of a hand-rotated log
/// (spec/full-imu.md, docs/calibration.md §11): residuals of each source of information, their
/// Jacobian and their noise covariance.
///
/// Frame: body b = the accelerometer frame (x along the accelerometer x axis, y in its x-y
/// plane): E_a is unit lower-triangular (model/accel_model.hpp), so the rotation gauge the
/// norms cannot see is fixed by the accelerometers, and the gyro's six misalignments are
/// relative to b.
///
/// Parameters z (24): the gyro's K (3), w0 (3), misalignment sums s_ij = Egij + Egji (3) and
/// differences a_ij = Egij - Egji (3) — the split of calib/gauge.hpp, so that the norm-only
/// gauge is "hold a at the preset" — then the accelerometer's 12 in canonical order.
///
/// Per dwell k, with w_k = compensated mean gyro rate (deg/h), f_k = compensated mean specific
/// force (m/s^2), u_k = f_k / |f_k| (up, body):
///   accelerometer norm   |f_k| - gamma(L, h)                (always, when there are
///   accelerometers) norm                 |w_k| - w_ie                        (the paper's
///   Earth-rate norm) vertical             w_k . u_k - w_ie sin L
/// Per transition k -> k+1 (rotation): Q from calib/transition_integration.hpp, the Earth's
/// rotation removed, C = exp(-[w_k x] T) Q, the previous vertical carried over,
/// v = C^T u_k, and the tilt between it and the measured one,
///   B_k^T (u_{k+1} x v)                                    (2 equations, rad)
/// with B_k two fixed unit vectors orthogonal to u_{k+1} at the reference point.
///
/// Jacobian: forward-mode automatic differentiation (Ceres Jets over z) of the dwell terms,
/// the exact first-order sensitivities of the integrated rotation for the transitions.
///
/// Noise (the residuals' covariance, for generalised least squares and the bound): elementary
/// noises mapped linearly into the residuals at a point z,
///   gyro dwell means   dw_k per axis, (deg/h)^2, noise/dwell_covariance.hpp: white N^2/T,
///                      flicker bias instability correlating the dwells, rate random walk;
///   accel dwell means  df_k per axis, (m/s^2)^2, the same machinery with u = m/s^2;
///   scale jitter       j_k per axis, (1e-6 sf_jitter_ppm)^2, per dwell, holding through the
///                      turn that leaves it (it scales w_k and the turn's increments);
///   transition white   Cov(dpsi_k) = sum_i A_i diag(N^2) A_i^T dt (ARW over the transition);
///   plus, in the transition, the dwell's bias through the Earth-rate removal and the
///   integrated rate error, both from dw_k.
/// Cov(r) = G Sigma G^T, G the derivatives of the residuals with respect to those noises.
#pragma once

#include <array>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "fogcal/core/enum_names.hpp"
#include "fogcal/geo/geodetic.hpp"
#include "fogcal/io/imu_dwells.hpp"
#include "fogcal/model/accel_model.hpp"
#include "fogcal/model/coefficients.hpp"
#include "fogcal/sim/accel_noise.hpp"
#include "fogcal/sim/gyro_noise.hpp"

namespace fogcal::calib {

/// The gyro's sources of information (the accelerometer norm is always used).
enum class Source { norm, vertical, rotation };
inline constexpr EnumTable<Source, 3> kSourceNames{
    {{Source::norm, "norm"}, {Source::vertical, "vertical"}, {Source::rotation, "rotation"}}};

struct SourceSet {
  bool norm = true;
  bool vertical = true;
  bool rotation = true;

  bool empty() const { return !norm && !vertical && !rotation; }
  bool needs_accel() const { return vertical || rotation; }
  /// "norm+vertical+rotation", "norm", ...
  std::string name() const;
  /// From source names (OptionError naming `field` for an unknown or no name).
  static SourceSet parse(const std::vector<std::string>& names, std::string_view field);
  static SourceSet only_norm() { return {true, false, false}; }
  static SourceSet norm_vertical() { return {true, true, false}; }
  static SourceSet all() { return {}; }
  bool operator==(const SourceSet&) const = default;
};

inline constexpr int kNumImuParameters = kNumCoefficients + kNumAccelCoefficients;  // 24
using ImuParameters = Eigen::Matrix<double, kNumImuParameters, 1>;
using ImuParameterFlags = std::array<bool, kNumImuParameters>;

/// Index of the first accelerometer parameter in z.
inline constexpr int kAccelOffset = kNumCoefficients;
/// Names of z: Kgx..wzo, Egxy+Egyx, Egxz+Egzx, Egyz+Egzy, Egxy-Egyx, Egxz-Egzx, Egyz-Egzy,
/// Kax..K2az.
std::string_view imu_parameter_name(int i);

/// z of a coefficient pair, and back.
ImuParameters imu_parameters(const Coefficients& gyro, const AccelCoefficients& accel);
void split_imu_parameters(const ImuParameters& z, Coefficients& gyro, AccelCoefficients& accel);
/// The constant 24 x 24 matrix dp/dz (p: the 12 gyro then the 12 accelerometer coefficients in
/// canonical order).
Eigen::Matrix<double, kNumImuParameters, kNumImuParameters> canonical_from_parameters();

/// Which residual of a source set a row is (for diagnostics).
struct ResidualInfo {
  std::string kind;   ///< "accel-norm", "norm", "vertical", "rotation"
  int index = 0;      ///< dwell (or transition) index
  int component = 0;  ///< rotation: 0 or 1
};

class ImuProblem {
 public:
  /// `reference` fixes the bases B_k of the rotation residuals. Keeps a copy of the data.
  /// InputError (naming the data's source) when the data are inconsistent.
  /// `gravity_mps2`: the local gravity magnitude; NaN: normal gravity at `site`.
  ImuProblem(const ImuDwellData& data, const Geodetic& site, const ImuParameters& reference,
             double gravity_mps2 = std::numeric_limits<double>::quiet_NaN());

  const ImuDwellData& data() const { return data_; }
  double gravity_mps2() const { return gravity_; }
  const Geodetic& site() const { return site_; }

  /// Number of residuals of a source set, and what each row is.
  int residual_count(const SourceSet& s) const;
  std::vector<ResidualInfo> residual_info(const SourceSet& s) const;

  /// Residuals of `s` at z; the Jacobian dr/dz (rows x 24) when `jacobian` is given.
  void evaluate(const SourceSet& s, const ImuParameters& z, Eigen::VectorXd& residuals,
                Eigen::MatrixXd* jacobian = nullptr) const;

  /// The rotation of transition k measured at z with the Earth's rotation removed,
  /// C_{k+1}^{k} = exp(-[w_k x] T) Q (maps vectors of dwell k + 1's body frame into dwell k's).
  Eigen::Matrix3d measured_turn(int k, const ImuParameters& z) const;

  /// Cov(r) at z under the noise models (see the file comment); rows x rows, in the residuals'
  /// units. With `gyro_about_average` the gyro's dwell-mean noise is taken relative to its own
  /// average over the dwells (weighted by their lengths): m_k - sum_j w_j m_j, the part of the
  /// noise a bias estimate cannot absorb (calib/gyro_bias_figures.hpp).
  Eigen::MatrixXd residual_covariance(const SourceSet& s, const ImuParameters& z,
                                      const GyroNoiseOptions& gyro, const AccelNoiseOptions& accel,
                                      bool gyro_about_average = false) const;

 private:
  ImuDwellData data_;
  Geodetic site_;
  double gravity_ = 0.0;
  std::vector<Eigen::Matrix<double, 3, 2>> bases_;  ///< B_k per transition
};

}  // namespace fogcal::calib
