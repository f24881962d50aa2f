#include "fogcal/calib/residual_noise.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>

#include "fogcal/core/error.hpp"
#include "fogcal/model/fog_model.hpp"
#include "fogcal/noise/dwell_covariance.hpp"

namespace fogcal::calib {

namespace {

bool overlapping(const StaticPositions& d) {
  std::vector<std::size_t> order(d.dwell_s.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return d.start_s[a] < d.start_s[b]; });
  for (std::size_t i = 1; i < order.size(); ++i) {
    if (d.start_s[order[i]] < d.start_s[order[i - 1]] + d.dwell_s[order[i - 1]] - 1e-9) return true;
  }
  return false;
}

}  // namespace

Eigen::MatrixXd ResidualNoise::whiten(const Eigen::MatrixXd& x) const {
  return cholesky.triangularView<Eigen::Lower>().solve(x);
}

namespace {

// Cov(r) (the file comment of the header); with `about_average` each axis' dwell-mean
// covariance C is replaced by P C P^T, P = I - 1 w^T (w the dwell lengths, normalised).
Eigen::MatrixXd norm_residual_covariance(const StaticPositions& data, const Coefficients& at,
                                         const GyroNoiseOptions& noise, bool about_average,
                                         bool& correlated) {
  noise.validate();
  StaticPositions d = data;
  if (d.start_s.size() != d.dwell_s.size()) d.assume_back_to_back();
  const int m = d.size();
  if (static_cast<int>(d.dwell_s.size()) != m) {
    throw_input_error("static positions", 0, "dwell_s has a different size from the outputs");
  }
  for (int k = 0; k < m; ++k) {
    if (!(d.dwell_s[static_cast<std::size_t>(k)] > 0.0)) {
      throw_input_error("static positions", k + 1, "dwell must be positive");
    }
  }
  correlated = !overlapping(d);
  // Unit rate directions and the jitter term per position.
  Eigen::MatrixXd u(m, 3);
  Eigen::VectorXd jitter(m);
  const double j = 1e-6 * noise.sf_jitter_ppm;
  for (int k = 0; k < m; ++k) {
    const Eigen::Vector3d w = compensate(at, d.N.row(k).transpose());
    const double w2 = w.squaredNorm();
    if (w2 > 0.0) {
      u.row(k) = (w / std::sqrt(w2)).transpose();
    } else {
      u.row(k).setZero();
    }
    jitter[k] = j > 0.0 && w2 > 0.0 ? j * j * w.array().pow(4).sum() / w2 : 0.0;
  }
  Eigen::MatrixXd cov = Eigen::MatrixXd::Zero(m, m);
  std::vector<noise::Interval> intervals;
  Eigen::RowVectorXd weights(m);
  for (int k = 0; k < m; ++k) {
    const auto ks = static_cast<std::size_t>(k);
    // Overlapping dwells: place them far apart, so that only the diagonal survives below.
    const double start = correlated ? d.start_s[ks] : 1e12 * static_cast<double>(k);
    intervals.push_back({start, d.dwell_s[ks]});
    weights[k] = d.dwell_s[ks];
  }
  Eigen::MatrixXd P = Eigen::MatrixXd::Identity(m, m);
  if (about_average) P -= Eigen::VectorXd::Ones(m) * (weights / weights.sum());
  Eigen::MatrixXd ca;
  for (int a = 0; a < 3; ++a) {
    const auto as = static_cast<std::size_t>(a);
    if (noise.axes[as].is_zero()) continue;
    if (a == 0 || !noise.uniform())
      ca = noise::dwell_mean_covariance(noise.axes[as], intervals, noise.flicker);
    if (!correlated) ca = Eigen::MatrixXd(ca.diagonal().asDiagonal());
    const Eigen::MatrixXd c = about_average ? Eigen::MatrixXd(P * ca * P.transpose()) : ca;
    cov += u.col(a).asDiagonal() * c * u.col(a).asDiagonal();
  }
  cov.diagonal() += jitter;
  return cov;
}

}  // namespace

ResidualNoise residual_noise(const StaticPositions& data, const Coefficients& at,
                             const GyroNoiseOptions& noise) {
  ResidualNoise rn;
  rn.covariance = norm_residual_covariance(data, at, noise, false, rn.correlated);
  if (!(rn.covariance.diagonal().minCoeff() > 0.0)) {
    throw_input_error("noise model", 0,
                      "a position has zero residual variance (all noise terms zero?): the "
                      "weights and the bound are undefined");
  }
  const Eigen::LLT<Eigen::MatrixXd> llt(rn.covariance);
  if (llt.info() != Eigen::Success) {
    throw_input_error("noise model", 0, "the residual covariance is not positive definite");
  }
  rn.cholesky = llt.matrixL();
  return rn;
}

Eigen::MatrixXd residual_covariance_about_average(const StaticPositions& data,
                                                  const Coefficients& at,
                                                  const GyroNoiseOptions& noise) {
  bool correlated = true;
  return norm_residual_covariance(data, at, noise, true, correlated);
}

}  // namespace fogcal::calib
