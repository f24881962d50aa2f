/// @file
/// Non-negative least squares, min ||A x - b||_2 subject to x >= 0, by the active-set algorithm
/// of Lawson & Hanson (1974, "Solving Least Squares Problems", ch. 23). Used for the flicker
/// weights (flicker.hpp) and the Allan-curve fit (allan_fit.hpp). Columns are scaled to unit
/// norm internally, so badly scaled designs (tau^-2 next to tau^2) stay well conditioned.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace fogcal::noise::detail {

/// The NNLS solution. `allowed` (optional, one flag per column) pins columns to zero. A zero
/// column stays at zero.
Eigen::VectorXd nnls(const Eigen::MatrixXd& A, const Eigen::VectorXd& b,
                     const std::vector<bool>& allowed = {});

}  // namespace fogcal::noise::detail
