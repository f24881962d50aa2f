/// @file
/// Optimisation indicators (paper eqs. 12-14, algorithms.md §2). For position k with
/// compensated rate w_hat_k (deg/h):
///
///   d_k   = |w_hat_k|^2 - w_ie^2                     (eq. 13, (deg/h)^2)
///   sigma = sqrt( (1/M) sum_k (d_k - mean d)^2 )     (eq. 14, the paper's indicator)
///   rms   = sqrt( (1/M) sum_k d_k^2 )                (well-posed alternative)
///   r_k   = |w_hat_k| - w_ie                         (least-squares residual, deg/h)
///
/// Known defect of sigma: it ignores a common offset of the d_k, so scaling all K by l and w0
/// by 1/l divides it by l^2; its minimum runs off to K -> infinity and only the search box
/// holds it. rms has no such direction. The per-position terms are templates (double for the
/// swarms, Ceres Jets for Levenberg-Marquardt).
#pragma once

#include <cmath>
#include <string_view>

#include "fogcal/core/enum_names.hpp"
#include "fogcal/geo/earth.hpp"
#include "fogcal/geo/units.hpp"
#include "fogcal/model/fog_model.hpp"
#include "fogcal/model/static_positions.hpp"

namespace fogcal {

enum class IndicatorKind { sigma, rms };
inline constexpr EnumTable<IndicatorKind, 2> kIndicatorNames{
    {{IndicatorKind::sigma, "sigma"}, {IndicatorKind::rms, "rms"}}};
inline std::string_view to_string(IndicatorKind k) {
  return enum_name(kIndicatorNames, k);
}

/// d_k for one position (eq. 13).
template <typename T, typename S>
T norm_square_deviation(const CompensationMap<T>& m, const S* N) {
  T w[3];
  m.apply(N, w);
  return w[0] * w[0] + w[1] * w[1] + w[2] * w[2] - T(wgs84::kEarthRateDph * wgs84::kEarthRateDph);
}

/// r_k for one position.
template <typename T, typename S>
T norm_residual(const CompensationMap<T>& m, const S* N) {
  using std::sqrt;
  T w[3];
  m.apply(N, w);
  return sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]) - T(wgs84::kEarthRateDph);
}

/// sigma (eq. 14) of 12 coefficients on a data set. Fast path: one compensation map per call,
/// a vectorisable loop over the structure-of-arrays outputs.
double indicator_sigma(const double* p, const OutputMatrix& N);
/// rms of the d_k.
double indicator_rms(const double* p, const OutputMatrix& N);
/// Dispatch on the kind.
double evaluate_indicator(IndicatorKind kind, const double* p, const OutputMatrix& N);
/// All residuals r_k (deg/h).
Eigen::VectorXd norm_residuals(const double* p, const OutputMatrix& N);
/// All d_k ((deg/h)^2).
Eigen::VectorXd norm_square_deviations(const double* p, const OutputMatrix& N);

}  // namespace fogcal
