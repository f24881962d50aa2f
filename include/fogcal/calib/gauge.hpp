/// @file
/// The gauge of Earth-rate recalibration (algorithms.md §2, docs/calibration.md).
///
/// Compensation is w_hat = A^-1 (N - n0) with A = K E and n0 = K w0, so
///
///   |w_hat|^2 = (N - n0)^T (A A^T)^-1 (N - n0)
///
/// depends on A only through A A^T: a rotation A -> A Q of the triad is invisible to any
/// norm-based indicator. To first order Q = I + Omega (Omega antisymmetric) changes
/// Egij by +omega and Egji by -omega and leaves K and w0 alone, so of the 12 coefficients only
/// 9 combinations are observable:
///
///   q = (Kgx, Kgy, Kgz, wxo, wyo, wzo, Egxy+Egyx, Egxz+Egzx, Egyz+Egzy)
///
/// and the 3 antisymmetric differences a = (Egxy-Egyx, Egxz-Egzx, Egyz-Egzy) are not.
/// Gauge-fixed estimators (least squares, the joint swarm) move q and hold a at its preset:
///
///   Egij = (s_ij + a_ij) / 2,   Egji = (s_ij - a_ij) / 2.
#pragma once

#include <array>
#include <string_view>

#include <Eigen/Core>

#include "fogcal/model/coefficients.hpp"

namespace fogcal::calib {

inline constexpr int kNumObservable = 9;
inline constexpr int kNumGauge = kNumCoefficients - kNumObservable;  ///< 3

/// Names of the 9 observable combinations, in the order of q.
inline constexpr std::array<std::string_view, kNumObservable> kObservableNames = {
    "Kgx", "Kgy", "Kgz", "wxo", "wyo", "wzo", "Egxy+Egyx", "Egxz+Egzx", "Egyz+Egzy"};

/// Names of the 3 unobservable (gauge) combinations.
inline constexpr std::array<std::string_view, kNumGauge> kGaugeNames = {"Egxy-Egyx", "Egxz-Egzx",
                                                                        "Egyz-Egzy"};

/// The misalignment pairs (ij, ji) whose sum is observable and whose difference is not.
inline constexpr std::array<std::array<int, 2>, 3> kMisalignmentPairs = {
    {{Egxy, Egyx}, {Egxz, Egzx}, {Egyz, Egzy}}};

using ObservableVector = Eigen::Matrix<double, kNumObservable, 1>;
using GaugeVector = std::array<double, kNumGauge>;

/// q of a coefficient set.
ObservableVector observable_part(const Coefficients& c);
/// a of a coefficient set.
GaugeVector gauge_part(const Coefficients& c);

/// 12 coefficients from q and the held antisymmetric parts a (templated for Ceres Jets).
template <typename T>
void coefficients_from_observable(const T* q, const GaugeVector& a, T* p) {
  for (int i = 0; i < 6; ++i) p[i] = q[i];
  for (int pair = 0; pair < 3; ++pair) {
    const T s = q[6 + pair];
    const T half(0.5);
    p[kMisalignmentPairs[static_cast<std::size_t>(pair)][0]] =
        half * (s + T(a[static_cast<std::size_t>(pair)]));
    p[kMisalignmentPairs[static_cast<std::size_t>(pair)][1]] =
        half * (s - T(a[static_cast<std::size_t>(pair)]));
  }
}

/// Coefficients from q and a.
Coefficients coefficients_from_observable(const ObservableVector& q, const GaugeVector& a);

/// The constant 12 x 9 matrix dp/dq of the map above.
Eigen::Matrix<double, kNumCoefficients, kNumObservable> observable_jacobian();

/// The covariance of q and the per-coefficient standard deviations in the gauge (the
/// misalignments Egij = (s_ij + a_ij)/2 with a held: std(s_ij)/2).
struct GaugeCovariance {
  Eigen::Matrix<double, kNumObservable, kNumObservable> covariance;  ///< of q, q's units
  ObservableVector std_observable;
  std::array<double, kNumCoefficients> std_coefficients{};
};

/// (J^T J)^-1 of a whitened Jacobian J = L^-1 dr/dq (M x 9) through an SVD of its
/// column-equilibrated form (q mixes units of ~645 and ~1e-4). InputError naming `what` when a
/// combination has no influence or the information is singular (relative singular value
/// below 1e-9).
GaugeCovariance gauge_covariance(const Eigen::MatrixXd& whitened_jacobian, std::string_view what);

/// The 12 x 3 matrix whose columns are the unit antisymmetric directions (e_ij - e_ji)/sqrt(2).
Eigen::Matrix<double, kNumCoefficients, kNumGauge> antisymmetric_directions();

}  // namespace fogcal::calib
