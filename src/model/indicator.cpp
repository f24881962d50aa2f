#include "fogcal/model/indicator.hpp"

#include <cmath>

#include "fogcal/core/error.hpp"

namespace fogcal {

namespace {

// Sums of d_k - shift and (d_k - shift)^2 over all positions. The shift (first d_k) keeps the
// one-pass variance free of cancellation when the d_k share a large common offset.
struct DeviationSums {
  double s1 = 0.0;
  double s2 = 0.0;
  double shift = 0.0;
};

DeviationSums deviation_sums(const double* p, const OutputMatrix& N, bool shifted) {
  const CompensationMap<double> m = make_compensation_map(p);
  const Eigen::Index n = N.rows();
  const double* x = N.col(0).data();
  const double* y = N.col(1).data();
  const double* z = N.col(2).data();
  const double wie2 = wgs84::kEarthRateDph * wgs84::kEarthRateDph;
  DeviationSums s;
  if (shifted && n > 0) {
    const double N0[3] = {x[0], y[0], z[0]};
    s.shift = norm_square_deviation(m, N0);
  }
  const double shift = s.shift + wie2;
  double s1 = 0.0, s2 = 0.0;
  for (Eigen::Index k = 0; k < n; ++k) {
    const double wx = m.M[0] * x[k] + m.M[1] * y[k] + m.M[2] * z[k] - m.b[0];
    const double wy = m.M[3] * x[k] + m.M[4] * y[k] + m.M[5] * z[k] - m.b[1];
    const double wz = m.M[6] * x[k] + m.M[7] * y[k] + m.M[8] * z[k] - m.b[2];
    const double d = wx * wx + wy * wy + wz * wz - shift;
    s1 += d;
    s2 += d * d;
  }
  s.s1 = s1;
  s.s2 = s2;
  return s;
}

}  // namespace

double indicator_sigma(const double* p, const OutputMatrix& N) {
  const double n = static_cast<double>(N.rows());
  const DeviationSums s = deviation_sums(p, N, true);
  const double mean = s.s1 / n;
  const double var = s.s2 / n - mean * mean;
  return std::sqrt(var > 0.0 ? var : 0.0);
}

double indicator_rms(const double* p, const OutputMatrix& N) {
  const DeviationSums s = deviation_sums(p, N, false);
  return std::sqrt(s.s2 / static_cast<double>(N.rows()));
}

double evaluate_indicator(IndicatorKind kind, const double* p, const OutputMatrix& N) {
  return kind == IndicatorKind::sigma ? indicator_sigma(p, N) : indicator_rms(p, N);
}

Eigen::VectorXd norm_residuals(const double* p, const OutputMatrix& N) {
  const CompensationMap<double> m = make_compensation_map(p);
  Eigen::VectorXd r(N.rows());
  for (Eigen::Index k = 0; k < N.rows(); ++k) {
    const double n[3] = {N(k, 0), N(k, 1), N(k, 2)};
    r[k] = norm_residual(m, n);
  }
  return r;
}

Eigen::VectorXd norm_square_deviations(const double* p, const OutputMatrix& N) {
  const CompensationMap<double> m = make_compensation_map(p);
  Eigen::VectorXd d(N.rows());
  for (Eigen::Index k = 0; k < N.rows(); ++k) {
    const double n[3] = {N(k, 0), N(k, 1), N(k, 2)};
    d[k] = norm_square_deviation(m, n);
  }
  return d;
}

}  // namespace fogcal
