#include "noise/detail/nnls.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include <Eigen/QR>

namespace fogcal::noise::detail {

namespace {

// Least squares on the passive columns only (the others are zero).
Eigen::VectorXd solve_passive(const Eigen::MatrixXd& A, const Eigen::VectorXd& b,
                              const std::vector<bool>& passive) {
  const Eigen::Index n = A.cols();
  std::vector<Eigen::Index> cols;
  for (Eigen::Index j = 0; j < n; ++j) {
    if (passive[static_cast<std::size_t>(j)]) cols.push_back(j);
  }
  Eigen::MatrixXd Ap(A.rows(), static_cast<Eigen::Index>(cols.size()));
  for (std::size_t k = 0; k < cols.size(); ++k)
    Ap.col(static_cast<Eigen::Index>(k)) = A.col(cols[k]);
  const Eigen::VectorXd zp = Ap.colPivHouseholderQr().solve(b);
  Eigen::VectorXd z = Eigen::VectorXd::Zero(n);
  for (std::size_t k = 0; k < cols.size(); ++k) z(cols[k]) = zp(static_cast<Eigen::Index>(k));
  return z;
}

}  // namespace

Eigen::VectorXd nnls(const Eigen::MatrixXd& A_in, const Eigen::VectorXd& b,
                     const std::vector<bool>& allowed) {
  assert(A_in.rows() == b.size());
  assert(allowed.empty() || allowed.size() == static_cast<std::size_t>(A_in.cols()));
  const Eigen::Index n = A_in.cols();
  Eigen::VectorXd scale(n);
  Eigen::MatrixXd A = A_in;
  std::vector<bool> usable(static_cast<std::size_t>(n), true);
  for (Eigen::Index j = 0; j < n; ++j) {
    scale(j) = A.col(j).norm();
    if (!(scale(j) > 0.0) || !std::isfinite(scale(j)) ||
        (!allowed.empty() && !allowed[static_cast<std::size_t>(j)])) {
      usable[static_cast<std::size_t>(j)] = false;
      scale(j) = 1.0;
      A.col(j).setZero();
    } else {
      A.col(j) /= scale(j);
    }
  }
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  std::vector<bool> passive(static_cast<std::size_t>(n), false);
  const double tol = 1e-12 * std::max(1.0, (A.transpose() * b).cwiseAbs().maxCoeff());
  const int max_outer = 3 * static_cast<int>(n) + 10;
  for (int outer = 0; outer < max_outer; ++outer) {
    const Eigen::VectorXd w = A.transpose() * (b - A * x);  // negative gradient
    Eigen::Index t = -1;
    double best = tol;
    for (Eigen::Index j = 0; j < n; ++j) {
      const auto ju = static_cast<std::size_t>(j);
      if (usable[ju] && !passive[ju] && w(j) > best) {
        best = w(j);
        t = j;
      }
    }
    if (t < 0) break;  // Kuhn-Tucker conditions hold
    passive[static_cast<std::size_t>(t)] = true;
    for (int inner = 0; inner < 3 * static_cast<int>(n) + 10; ++inner) {
      const Eigen::VectorXd z = solve_passive(A, b, passive);
      bool feasible = true;
      double alpha = 1.0;
      for (Eigen::Index j = 0; j < n; ++j) {
        if (passive[static_cast<std::size_t>(j)] && z(j) <= 0.0) {
          feasible = false;
          const double denom = x(j) - z(j);
          if (denom > 0.0) alpha = std::min(alpha, x(j) / denom);
        }
      }
      if (feasible) {
        x = z;
        break;
      }
      // Step back to the feasible boundary and release the columns that reached zero.
      x += alpha * (z - x);
      for (Eigen::Index j = 0; j < n; ++j) {
        const auto ju = static_cast<std::size_t>(j);
        if (passive[ju] && x(j) <= 1e-14 * std::max(1.0, x.cwiseAbs().maxCoeff())) {
          passive[ju] = false;
          x(j) = 0.0;
        }
      }
    }
  }
  for (Eigen::Index j = 0; j < n; ++j) x(j) = std::max(0.0, x(j)) / scale(j);
  return x;
}

}  // namespace fogcal::noise::detail
