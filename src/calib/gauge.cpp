#include "fogcal/calib/gauge.hpp"

#include <cmath>

#include "fogcal/calib/information.hpp"
#include "fogcal/core/error.hpp"

namespace fogcal::calib {

ObservableVector observable_part(const Coefficients& c) {
  ObservableVector q;
  for (int i = 0; i < 6; ++i) q[i] = c[i];
  for (int pair = 0; pair < 3; ++pair) {
    const auto& ij = kMisalignmentPairs[static_cast<std::size_t>(pair)];
    q[6 + pair] = c[ij[0]] + c[ij[1]];
  }
  return q;
}

GaugeVector gauge_part(const Coefficients& c) {
  GaugeVector a{};
  for (std::size_t pair = 0; pair < 3; ++pair) {
    a[pair] = c[kMisalignmentPairs[pair][0]] - c[kMisalignmentPairs[pair][1]];
  }
  return a;
}

Coefficients coefficients_from_observable(const ObservableVector& q, const GaugeVector& a) {
  Coefficients c;
  coefficients_from_observable(q.data(), a, c.data());
  return c;
}

Eigen::Matrix<double, kNumCoefficients, kNumObservable> observable_jacobian() {
  Eigen::Matrix<double, kNumCoefficients, kNumObservable> j =
      Eigen::Matrix<double, kNumCoefficients, kNumObservable>::Zero();
  for (int i = 0; i < 6; ++i) j(i, i) = 1.0;
  for (int pair = 0; pair < 3; ++pair) {
    const auto& ij = kMisalignmentPairs[static_cast<std::size_t>(pair)];
    j(ij[0], 6 + pair) = 0.5;
    j(ij[1], 6 + pair) = 0.5;
  }
  return j;
}

Eigen::Matrix<double, kNumCoefficients, kNumGauge> antisymmetric_directions() {
  Eigen::Matrix<double, kNumCoefficients, kNumGauge> d =
      Eigen::Matrix<double, kNumCoefficients, kNumGauge>::Zero();
  const double h = 1.0 / std::sqrt(2.0);
  for (int pair = 0; pair < 3; ++pair) {
    const auto& ij = kMisalignmentPairs[static_cast<std::size_t>(pair)];
    d(ij[0], pair) = h;
    d(ij[1], pair) = -h;
  }
  return d;
}

GaugeCovariance gauge_covariance(const Eigen::MatrixXd& j, std::string_view what) {
  if (j.cols() != kNumObservable) {
    throw_input_error(what, 0, "a combination has no influence on the residuals");
  }
  GaugeCovariance g;
  g.covariance = inverse_information(j, what,
                                     "the Fisher information of the 9 observable combinations is "
                                     "singular (degenerate attitude set)");
  g.std_observable = g.covariance.diagonal().cwiseSqrt();
  for (int i = 0; i < 6; ++i) g.std_coefficients[static_cast<std::size_t>(i)] = g.std_observable[i];
  for (int pair = 0; pair < 3; ++pair) {
    const auto& ij = kMisalignmentPairs[static_cast<std::size_t>(pair)];
    g.std_coefficients[static_cast<std::size_t>(ij[0])] = 0.5 * g.std_observable[6 + pair];
    g.std_coefficients[static_cast<std::size_t>(ij[1])] = 0.5 * g.std_observable[6 + pair];
  }
  return g;
}

}  // namespace fogcal::calib
