#include "fogcal/noise/dwell_sampler.hpp"

#include <cmath>

#include <fmt/format.h>
#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "fogcal/core/error.hpp"

namespace fogcal::noise {

DwellMeanSampler::DwellMeanSampler(const Eigen::MatrixXd& C) {
  if (C.rows() != C.cols()) {
    throw_option_error("covariance", fmt::format("{}x{} is not square", C.rows(), C.cols()));
  }
  if (!C.allFinite()) throw_option_error("covariance", "has non-finite entries");
  const double scale = C.cwiseAbs().maxCoeff();
  if (C.size() > 0 && (C - C.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale) {
    throw_option_error("covariance", "is not symmetric");
  }
  Eigen::LLT<Eigen::MatrixXd> llt(C);
  if (llt.info() == Eigen::Success) {
    factor_ = llt.matrixL();
    return;
  }
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(C);
  Eigen::VectorXd lambda = eig.eigenvalues();
  for (Eigen::Index i = 0; i < lambda.size(); ++i) {
    if (lambda(i) < -1e-12 * scale) {
      throw_option_error("covariance",
                         fmt::format("is not positive semi-definite (eigenvalue {})", lambda(i)));
    }
    lambda(i) = std::sqrt(std::max(0.0, lambda(i)));
  }
  factor_ = eig.eigenvectors() * lambda.asDiagonal();
}

Eigen::VectorXd DwellMeanSampler::draw(NormalSampler& normal) const {
  Eigen::VectorXd z(factor_.cols());
  for (Eigen::Index i = 0; i < z.size(); ++i) z(i) = normal();
  return factor_ * z;
}

Eigen::MatrixXd DwellMeanSampler::draw(std::size_t count, std::uint64_t seed) const {
  NormalSampler normal(seed);
  Eigen::MatrixXd Z(factor_.cols(), static_cast<Eigen::Index>(count));
  for (Eigen::Index j = 0; j < Z.cols(); ++j) {
    for (Eigen::Index i = 0; i < Z.rows(); ++i) Z(i, j) = normal();
  }
  return factor_ * Z;
}

Eigen::MatrixXd draw_dwell_means(const NoiseTerms& terms, const std::vector<Interval>& intervals,
                                 std::size_t count, std::uint64_t seed, const FlickerBand& band) {
  return DwellMeanSampler(dwell_mean_covariance(terms, intervals, band)).draw(count, seed);
}

}  // namespace fogcal::noise
