#include "fogcal/calib/observability.hpp"

#include <cmath>
#include <limits>

#include <ceres/jet.h>
#include <fmt/format.h>
#include <Eigen/QR>

#include "core/detail/eigen_instances.hpp"
#include "fogcal/core/error.hpp"
#include "fogcal/model/indicator.hpp"

namespace fogcal::calib {

namespace {

template <int D, typename Fill>
Eigen::MatrixXd jet_jacobian(const OutputMatrix& N, Fill fill) {
  using J = ceres::Jet<double, D>;
  J p[kNumCoefficients];
  fill(p);
  const CompensationMap<J> m = make_compensation_map(p);
  Eigen::MatrixXd jac(N.rows(), D);
  for (Eigen::Index k = 0; k < N.rows(); ++k) {
    const double n[3] = {N(k, 0), N(k, 1), N(k, 2)};
    const J r = norm_residual(m, n);
    jac.row(k) = r.v.transpose();
  }
  return jac;
}

}  // namespace

Eigen::MatrixXd residual_jacobian(const OutputMatrix& N, const Coefficients& at) {
  return jet_jacobian<kNumCoefficients>(N, [&](ceres::Jet<double, kNumCoefficients>* p) {
    for (int i = 0; i < kNumCoefficients; ++i)
      p[i] = ceres::Jet<double, kNumCoefficients>(at[i], i);
  });
}

Eigen::MatrixXd residual_jacobian_observable(const OutputMatrix& N, const Coefficients& at) {
  const ObservableVector q0 = observable_part(at);
  const GaugeVector a = gauge_part(at);
  return jet_jacobian<kNumObservable>(N, [&](ceres::Jet<double, kNumObservable>* p) {
    ceres::Jet<double, kNumObservable> q[kNumObservable];
    for (int i = 0; i < kNumObservable; ++i) q[i] = ceres::Jet<double, kNumObservable>(q0[i], i);
    coefficients_from_observable(q, a, p);
  });
}

Eigen::Matrix<double, kNumCoefficients, kNumGauge> rotation_null_directions(const Coefficients& c) {
  Eigen::Matrix<double, kNumCoefficients, kNumGauge> d;
  const Eigen::Matrix3d E = c.E();
  // Generators: rotations about z (xy), y (xz), x (yz), matching kMisalignmentPairs' sign
  // (Omega_ij = +1, Omega_ji = -1).
  const int pairs[3][2] = {{0, 1}, {0, 2}, {1, 2}};
  const int idx[3][3] = {{-1, Egxy, Egxz}, {Egyx, -1, Egyz}, {Egzx, Egzy, -1}};
  for (int g = 0; g < 3; ++g) {
    Eigen::Matrix3d omega = Eigen::Matrix3d::Zero();
    omega(pairs[g][0], pairs[g][1]) = 1.0;
    omega(pairs[g][1], pairs[g][0]) = -1.0;
    const Eigen::Matrix3d eo = E * omega;
    Eigen::Matrix<double, kNumCoefficients, 1> v =
        Eigen::Matrix<double, kNumCoefficients, 1>::Zero();
    for (int i = 0; i < 3; ++i) {
      v[Kgx + i] = c[Kgx + i] * eo(i, i);
      v[wxo + i] = -c[wxo + i] * eo(i, i);
      for (int j = 0; j < 3; ++j) {
        if (i != j) v[idx[i][j]] = eo(i, j) - E(i, j) * eo(i, i);
      }
    }
    d.col(g) = v / v.norm();
  }
  return d;
}

namespace {

// Sine of the largest principal angle between span(basis) (given in physical units, scaled
// into equilibrated space by `scale`) and the orthonormal columns `weakest`.
double subspace_misfit(Eigen::MatrixXd basis, const Eigen::VectorXd& scale,
                       const Eigen::MatrixXd& weakest) {
  for (Eigen::Index j = 0; j < basis.rows(); ++j) basis.row(j) *= scale[j];
  const Eigen::MatrixXd q = Eigen::HouseholderQR<Eigen::MatrixXd>(basis).householderQ() *
                            Eigen::MatrixXd::Identity(basis.rows(), basis.cols());
  const Eigen::MatrixXd resid = weakest - q * (q.transpose() * weakest);
  return Eigen::JacobiSVD<Eigen::MatrixXd>(resid).singularValues()[0];
}

}  // namespace

void ObservabilityOptions::validate() const {
  require_in_range("rank_tolerance", rank_tolerance, 1e-16, 1e-2);
  require_positive("warn_condition", warn_condition);
}

std::string ObservabilityReport::summary() const {
  std::string s = fmt::format(
      "observability: {} positions, rank {} of 12 (9 expected), condition number {:.3g}, "
      "null space vs Egij-Egji {:.2g}, vs exact rotation {:.2g}\n",
      positions, rank, condition_number, antisymmetric_misfit, rotation_misfit);
  s += "  singular values (equilibrated):";
  for (Eigen::Index i = 0; i < singular_values.size(); ++i) {
    s += fmt::format(" {:.3g}", singular_values[i]);
  }
  s += "\n  determined:";
  for (int i = 0; i < kNumObservable; ++i) {
    s += fmt::format(" {}{}", kObservableNames[static_cast<std::size_t>(i)],
                     determined[static_cast<std::size_t>(i)] ? "" : "(NOT)");
  }
  s += "\n  unobservable: Egxy-Egyx Egxz-Egzx Egyz-Egzy (held at their presets)\n";
  for (const auto& w : warnings) s += "  warning: " + w + "\n";
  return s;
}

ObservabilityReport analyse_observability(const StaticPositions& data, const Coefficients& at,
                                          const ObservabilityOptions& options) {
  options.validate();
  if (data.size() < 1) throw_input_error("observability", 0, "no static positions");
  ObservabilityReport rep;
  rep.positions = data.size();

  // 12-column Jacobian, equilibrated.
  const Eigen::MatrixXd jac = residual_jacobian(data.N, at);
  rep.column_scale = jac.colwise().norm().transpose();
  Eigen::MatrixXd js = jac;
  for (int j = 0; j < kNumCoefficients; ++j) {
    const double s = rep.column_scale[j];
    js.col(j) /= (s > 0.0 ? s : 1.0);
  }
  // Pad to at least 12 rows so the SVD always returns 12 right singular vectors.
  Eigen::MatrixXd padded = Eigen::MatrixXd::Zero(std::max<Eigen::Index>(js.rows(), 12), 12);
  padded.topRows(js.rows()) = js;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(padded, Eigen::ComputeFullV);
  rep.singular_values = svd.singularValues();
  const double smax = rep.singular_values[0];
  rep.rank = 0;
  for (int i = 0; i < kNumCoefficients; ++i) {
    if (smax > 0.0 && rep.singular_values[i] > options.rank_tolerance * smax) ++rep.rank;
  }
  rep.condition_number = rep.singular_values[kNumObservable - 1] > 0.0 && rep.rank >= kNumObservable
                             ? smax / rep.singular_values[kNumObservable - 1]
                             : std::numeric_limits<double>::infinity();
  const Eigen::MatrixXd V = svd.matrixV();
  const int nnull = kNumCoefficients - rep.rank;
  rep.null_directions.resize(kNumCoefficients, nnull);
  for (int c = 0; c < nnull; ++c) {
    Eigen::VectorXd v = V.col(rep.rank + c);
    for (int j = 0; j < kNumCoefficients; ++j) {
      const double s = rep.column_scale[j];
      v[j] /= (s > 0.0 ? s : 1.0);  // back to physical units: dp = D^-1 v
    }
    rep.null_directions.col(c) = v / v.norm();
  }

  // Alignment of the 3 weakest directions with the antisymmetric ones and with the exact
  // rotation tangents (equilibrated space).
  const Eigen::MatrixXd weakest = V.rightCols(kNumGauge);
  rep.antisymmetric_misfit = subspace_misfit(antisymmetric_directions(), rep.column_scale, weakest);
  rep.rotation_misfit = subspace_misfit(rotation_null_directions(at), rep.column_scale, weakest);

  // Which gauge-fixed combinations are determined: orthogonal to the null space of dr/dq.
  const Eigen::MatrixXd jq = residual_jacobian_observable(data.N, at);
  Eigen::VectorXd qscale = jq.colwise().norm().transpose();
  Eigen::MatrixXd jqs = jq;
  for (int j = 0; j < kNumObservable; ++j) jqs.col(j) /= (qscale[j] > 0.0 ? qscale[j] : 1.0);
  Eigen::MatrixXd qpad = Eigen::MatrixXd::Zero(std::max<Eigen::Index>(jqs.rows(), 9), 9);
  qpad.topRows(jqs.rows()) = jqs;
  Eigen::JacobiSVD<Eigen::MatrixXd> svdq(qpad, Eigen::ComputeFullV);
  const Eigen::VectorXd sq = svdq.singularValues();
  int rank_q = 0;
  for (int i = 0; i < kNumObservable; ++i) {
    if (sq[0] > 0.0 && sq[i] > options.rank_tolerance * sq[0]) ++rank_q;
  }
  const Eigen::MatrixXd null_q = svdq.matrixV().rightCols(kNumObservable - rank_q);
  for (int i = 0; i < kNumObservable; ++i) {
    const double leak = null_q.cols() > 0 ? null_q.row(i).norm() : 0.0;
    rep.determined[static_cast<std::size_t>(i)] = qscale[i] > 0.0 && leak < 1e-6;
  }

  if (rep.positions < kNumObservable) {
    rep.warnings.push_back(
        fmt::format("only {} positions; at least 9 are needed for the 9 "
                    "observable combinations",
                    rep.positions));
  }
  if (rep.rank < kNumObservable) {
    rep.warnings.push_back(
        fmt::format("rank {} < 9: the attitude set cannot determine all "
                    "observable combinations",
                    rep.rank));
  } else if (rep.condition_number > options.warn_condition) {
    rep.warnings.push_back(
        fmt::format("condition number {:.3g} is large: the attitude set "
                    "determines some combinations poorly",
                    rep.condition_number));
  }
  if (rep.rank > kNumObservable) {
    rep.warnings.push_back(fmt::format(
        "rank {} > 9: the residuals are not a pure norm (numerical noise or a bug)", rep.rank));
  }
  if (rep.rank == kNumObservable && rep.rotation_misfit > 1e-6) {
    rep.warnings.push_back(
        fmt::format("null space differs from the invisible rotation of the "
                    "triad (misfit {:.2g})",
                    rep.rotation_misfit));
  }
  return rep;
}

void require_observable(const ObservabilityReport& report, std::string_view source) {
  if (report.positions < kNumObservable) {
    throw_input_error(source, 0,
                      fmt::format("{} static positions cannot determine the 9 observable "
                                  "combinations (need at least 9 distinct attitudes)",
                                  report.positions));
  }
  if (report.rank <= 1) {
    throw_input_error(source, 0,
                      "all static positions look alike (rank <= 1): the attitudes must differ");
  }
  if (report.rank < kNumObservable) {
    std::string missing;
    for (int i = 0; i < kNumObservable; ++i) {
      if (!report.determined[static_cast<std::size_t>(i)]) {
        missing += (missing.empty() ? "" : ", ") +
                   std::string(kObservableNames[static_cast<std::size_t>(i)]);
      }
    }
    throw_input_error(source, 0,
                      fmt::format("the attitude set is degenerate: Jacobian rank {} < 9; "
                                  "undetermined combinations: {}",
                                  report.rank, missing.empty() ? "(mixtures)" : missing));
  }
}

}  // namespace fogcal::calib
