/// @file
/// The inverse of the Fisher information J^T J of a whitened Jacobian J (residuals divided by
/// the Cholesky factor of their covariance): the covariance of a least-squares estimate and the
/// Cramér-Rao bound. The columns mix units (scale factors ~645, misalignments ~1e-4), so J is
/// column-equilibrated (each column divided by its norm) before its SVD, and the relative
/// singular-value test is made there.
#pragma once

#include <string_view>

#include <Eigen/Core>

namespace fogcal::calib {

/// (J^T J)^-1 (cols x cols). InputError naming `what` when a column is zero ("a combination has
/// no influence on the residuals") or the smallest equilibrated singular value is below 1e-9 of
/// the largest (`singular` says why, in the message).
Eigen::MatrixXd inverse_information(const Eigen::MatrixXd& whitened_jacobian, std::string_view what,
                                    std::string_view singular);

}  // namespace fogcal::calib
