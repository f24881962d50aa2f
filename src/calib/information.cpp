#include "fogcal/calib/information.hpp"

#include "core/detail/eigen_instances.hpp"
#include "fogcal/core/error.hpp"

namespace fogcal::calib {

Eigen::MatrixXd inverse_information(const Eigen::MatrixXd& j, std::string_view what,
                                    std::string_view singular) {
  const Eigen::VectorXd scale = j.colwise().norm().transpose();
  if (j.cols() == 0 || !(scale.minCoeff() > 0.0)) {
    throw_input_error(what, 0, "a combination has no influence on the residuals");
  }
  const Eigen::MatrixXd js = j * scale.cwiseInverse().asDiagonal();
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(js, Eigen::ComputeThinV);
  const Eigen::VectorXd sv = svd.singularValues();
  if (sv.size() < j.cols() || sv[j.cols() - 1] < 1e-9 * sv[0]) throw_input_error(what, 0, singular);
  const Eigen::MatrixXd& V = svd.matrixV();
  const Eigen::MatrixXd cov_s =
      V * sv.array().square().inverse().matrix().asDiagonal() * V.transpose();
  return scale.cwiseInverse().asDiagonal() * cov_s * scale.cwiseInverse().asDiagonal();
}

}  // namespace fogcal::calib
