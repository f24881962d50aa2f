#include "fogcal/calib/turntable.hpp"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "core/detail/eigen_instances.hpp"
#include "fogcal/core/error.hpp"
#include "fogcal/geo/earth.hpp"

namespace fogcal::calib {

void TurntableOptions::validate() const {
  if (site) require_in_range("site.lat_deg", site->lat_deg(), -90.0, 90.0);
  require_in_range("rank_tolerance", rank_tolerance, 1e-16, 1e-2);
  for (std::size_t i = 0; i < rate_rows.size(); ++i) {
    if (!rate_rows[i].input_dph.allFinite() || !rate_rows[i].N.allFinite()) {
      throw_option_error("rate_rows", fmt::format("row {} is not finite", i));
    }
  }
}

std::string TurntableResult::summary() const {
  return fmt::format("turntable: {} rows, residual rms {:.3g} output units, condition {:.3g}", rows,
                     residual_rms, condition_number);
}

std::vector<Eigen::Vector3d> turntable_inputs_dph(const StaticPositions& data, double lat_rad) {
  if (!data.attitudes || static_cast<int>(data.attitudes->size()) != data.size()) {
    throw_input_error("static data", 0,
                      "turntable calibration needs the attitude of every position "
                      "(roll_deg,pitch_deg,yaw_deg columns)");
  }
  std::vector<Eigen::Vector3d> w;
  w.reserve(data.attitudes->size());
  for (const Attitude& a : *data.attitudes) w.push_back(earth_rate_body_dph(a, lat_rad));
  return w;
}

TurntableResult calibrate_turntable(const StaticPositions& data, const TurntableOptions& options) {
  options.validate();
  const std::optional<Geodetic> site = options.site ? options.site : data.site;
  if (!site) {
    throw_input_error("static data", 0, "turntable calibration needs the latitude (--lat DEG)");
  }
  const std::vector<Eigen::Vector3d> w = turntable_inputs_dph(data, site->lat_rad);
  const int m = data.size();
  const int rows = m + static_cast<int>(options.rate_rows.size());
  Eigen::MatrixXd H(rows, 4);
  Eigen::MatrixXd Y(rows, 3);
  for (int k = 0; k < m; ++k) {
    H.row(k) << w[static_cast<std::size_t>(k)].transpose(), 1.0;
    Y.row(k) = data.N.row(k);
  }
  for (std::size_t r = 0; r < options.rate_rows.size(); ++r) {
    const int k = m + static_cast<int>(r);
    H.row(k) << options.rate_rows[r].input_dph.transpose(), 1.0;
    Y.row(k) = options.rate_rows[r].N.transpose();
  }
  // Equilibrated SVD solve: X = [A^T; n0^T] (4 x 3).
  const Eigen::VectorXd scale = H.colwise().norm().transpose();
  if (!(scale.minCoeff() > 0.0)) {
    throw_input_error("static data", 0, "turntable design has an all-zero column");
  }
  const Eigen::MatrixXd Hs = H * scale.cwiseInverse().asDiagonal();
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(Hs, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd sv = svd.singularValues();
  if (rows < 4 || sv[3] <= options.rank_tolerance * sv[0]) {
    throw_input_error("static data", 0,
                      fmt::format("degenerate attitude set: the turntable design (inputs and "
                                  "bias) has rank < 4 over {} rows; the attitudes must span all "
                                  "three axes",
                                  rows));
  }
  const Eigen::MatrixXd X = scale.cwiseInverse().asDiagonal() * svd.solve(Y);
  TurntableResult res;
  res.rows = rows;
  res.condition_number = sv[0] / sv[3];
  res.A = X.topRows(3).transpose();
  res.n0 = X.row(3).transpose();
  res.residual_rms = std::sqrt((Y - H * X).squaredNorm() / (3.0 * rows));
  Coefficients& c = res.coefficients;
  for (int i = 0; i < 3; ++i) {
    c[Kgx + i] = res.A(i, i);
    c[wxo + i] = res.n0[i] / res.A(i, i);
  }
  c[Egxy] = res.A(0, 1) / res.A(0, 0);
  c[Egxz] = res.A(0, 2) / res.A(0, 0);
  c[Egyx] = res.A(1, 0) / res.A(1, 1);
  c[Egyz] = res.A(1, 2) / res.A(1, 1);
  c[Egzx] = res.A(2, 0) / res.A(2, 2);
  c[Egzy] = res.A(2, 1) / res.A(2, 2);
  c.validate("turntable solution");

  // Covariance per axis: x_i = (A_i0, A_i1, A_i2, n0_i) with s_i^2 (H^T H)^-1, mapped by the
  // Jacobian of (K_i, Eg_i., w0_i) with respect to x_i.
  res.covariance.setConstant(std::numeric_limits<double>::quiet_NaN());
  res.std_coefficients.fill(std::numeric_limits<double>::quiet_NaN());
  if (rows > 4) {
    res.covariance.setZero();
    const Eigen::MatrixXd HtH_inv = (H.transpose() * H).inverse();
    const int e_of[3][2] = {{Egxy, Egxz}, {Egyx, Egyz}, {Egzx, Egzy}};
    const int other[3][2] = {{1, 2}, {0, 2}, {0, 1}};
    for (int i = 0; i < 3; ++i) {
      const double s2 = (Y.col(i) - H * X.col(i)).squaredNorm() / (rows - 4);
      const Eigen::Matrix4d cx = s2 * HtH_inv;
      // Rows: K_i, Eg_i(first), Eg_i(second), w0_i; columns: A_i0, A_i1, A_i2, n0_i.
      const double a = res.A(i, i);
      Eigen::Matrix4d Jm = Eigen::Matrix4d::Zero();
      Jm(0, i) = 1.0;
      for (int e = 0; e < 2; ++e) {
        const int j = other[i][e];
        Jm(1 + e, j) = 1.0 / a;
        Jm(1 + e, i) = -res.A(i, j) / (a * a);
      }
      Jm(3, 3) = 1.0 / a;
      Jm(3, i) = -res.n0[i] / (a * a);
      const Eigen::Matrix4d cy = Jm * cx * Jm.transpose();
      const int idx[4] = {Kgx + i, e_of[i][0], e_of[i][1], wxo + i};
      for (int r = 0; r < 4; ++r) {
        for (int q = 0; q < 4; ++q) res.covariance(idx[r], idx[q]) = cy(r, q);
      }
    }
    for (int i = 0; i < kNumCoefficients; ++i) {
      res.std_coefficients[static_cast<std::size_t>(i)] = std::sqrt(res.covariance(i, i));
    }
  }
  return res;
}

}  // namespace fogcal::calib
