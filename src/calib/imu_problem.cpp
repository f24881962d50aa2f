#include "fogcal/calib/imu_problem.hpp"

#include <cmath>

#include <ceres/jet.h>
#include <fmt/format.h>
#include <Eigen/Geometry>

#include "fogcal/calib/gauge.hpp"
#include "fogcal/calib/transition_integration.hpp"
#include "fogcal/core/error.hpp"
#include "fogcal/geo/earth.hpp"
#include "fogcal/geo/rotation.hpp"
#include "fogcal/geo/units.hpp"
#include "fogcal/model/fog_model.hpp"
#include "fogcal/model/indicator.hpp"
#include "fogcal/noise/dwell_covariance.hpp"

namespace fogcal::calib {

namespace {

using Jet = ceres::Jet<double, kNumImuParameters>;
using Gradient = Eigen::Matrix<double, 3, kNumImuParameters>;

constexpr std::array<std::string_view, kNumImuParameters> kParameterNames = {
    "Kgx",       "Kgy",       "Kgz",       "wxo",       "wyo",  "wzo",  "Egxy+Egyx", "Egxz+Egzx",
    "Egyz+Egzy", "Egxy-Egyx", "Egxz-Egzx", "Egyz-Egzy", "Kax",  "Kay",  "Kaz",       "axo",
    "ayo",       "azo",       "Eayx",      "Eazx",      "Eazy", "K2ax", "K2ay",      "K2az"};

// Gyro coefficients (canonical) from z: K, w0 as they are, Egij = (s + a)/2, Egji = (s - a)/2.
template <typename T>
void gyro_from_parameters(const T* z, T* p) {
  for (int i = 0; i < 6; ++i) p[i] = z[i];
  for (std::size_t pair = 0; pair < 3; ++pair) {
    const T s = z[6 + pair], a = z[9 + pair];
    p[kMisalignmentPairs[pair][0]] = T(0.5) * (s + a);
    p[kMisalignmentPairs[pair][1]] = T(0.5) * (s - a);
  }
}

// What one evaluation knows about dwell k: compensated rates and verticals with their
// gradients, and the dwell residuals.
struct DwellState {
  Eigen::Vector3d w, f, u;  // deg/h, m/s^2, unit
  double f_norm = 0.0;
  Gradient dw, du;
  Jet accel_norm, norm, vertical;
};

struct State {
  CompensationMap<double> map;
  Eigen::Matrix<double, 9, kNumImuParameters> dM;
  Gradient db;
  std::vector<DwellState> dwells;
};

template <typename V>
Eigen::Vector3d values(const V& j) {
  return {j[0].a, j[1].a, j[2].a};
}
template <typename V>
Gradient gradients(const V& j) {
  Gradient g;
  for (int i = 0; i < 3; ++i) g.row(i) = j[i].v.transpose();
  return g;
}

State evaluate_state(const ImuDwellData& data, const ImuParameters& z, double gravity,
                     double sin_lat) {
  State st;
  Jet zj[kNumImuParameters];
  for (int i = 0; i < kNumImuParameters; ++i) zj[i] = Jet(z[i], i);
  Jet pg[kNumCoefficients];
  gyro_from_parameters(zj, pg);
  const Jet* pa = zj + kAccelOffset;
  const CompensationMap<Jet> mj = make_compensation_map(pg);
  for (int i = 0; i < 9; ++i) {
    st.map.M[i] = mj.M[i].a;
    st.dM.row(i) = mj.M[i].v.transpose();
  }
  for (int i = 0; i < 3; ++i) {
    st.map.b[i] = mj.b[i].a;
    st.db.row(i) = mj.b[i].v.transpose();
  }
  const double w_ie = wgs84::kEarthRateDph;
  for (const ImuDwell& d : data.dwells) {
    DwellState s;
    Jet w[3], f[3];
    mj.apply(d.gyro.data(), w);
    s.w = values(w);
    s.dw = gradients(w);
    s.norm = norm_residual(mj, d.gyro.data());
    if (data.has_accel) {
      accel_inverse(pa, d.accel.data(), f);
      const Jet fn = sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
      const Jet u[3] = {f[0] / fn, f[1] / fn, f[2] / fn};
      s.f = values(f);
      s.f_norm = fn.a;
      s.u = values(u);
      s.du = gradients(u);
      s.accel_norm = fn - gravity;
      s.vertical = w[0] * u[0] + w[1] * u[1] + w[2] * u[2] - w_ie * sin_lat;
    }
    st.dwells.push_back(std::move(s));
  }
  return st;
}

// Two unit vectors orthogonal to u.
Eigen::Matrix<double, 3, 2> orthogonal_basis(const Eigen::Vector3d& u) {
  Eigen::Index least = 0;
  u.cwiseAbs().minCoeff(&least);
  const Eigen::Vector3d e1 = u.cross(Eigen::Vector3d::Unit(least)).normalized();
  Eigen::Matrix<double, 3, 2> b;
  b.col(0) = e1;
  b.col(1) = u.cross(e1).normalized();
  return b;
}

// Earth's rotation over the transition removed: C = exp(-[w x] T) Q.
Eigen::Matrix3d earth_removal(const Eigen::Vector3d& w_dph, double duration_s) {
  const Eigen::Vector3d w = w_dph * units::kDph;
  const double n = w.norm();
  if (!(n > 0.0)) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(-n * duration_s, w / n).toRotationMatrix();
}

// The rotation residual of one transition and its pieces.
struct RotationTerm {
  Eigen::Vector2d r;
  Eigen::Matrix3d E, C;
  Eigen::Vector3d v;                       // carried vertical C^T u_k
  Eigen::Matrix<double, 2, 3> d_psi;       // dr / dpsi_tot
  Eigen::Matrix<double, 2, 3> d_uk, d_un;  // dr / du_k, dr / du_{k+1}
  TransitionRotation rot;
};

RotationTerm rotation_term(const ImuTransition& t, const DwellState& a, const DwellState& b,
                           const Eigen::Matrix<double, 3, 2>& basis,
                           const CompensationMap<double>& map, bool sensitivity,
                           const Eigen::Vector3d& white = Eigen::Vector3d::Zero()) {
  RotationTerm rt;
  rt.rot = integrate_transition(t.gyro, t.dt_s, map, sensitivity, white);
  rt.E = earth_removal(a.w, rt.rot.duration_s);
  rt.C = rt.E * rt.rot.rotation;
  rt.v = rt.C.transpose() * a.u;
  rt.r = basis.transpose() * b.u.cross(rt.v);
  const Eigen::Matrix<double, 2, 3> bu = basis.transpose() * skew(b.u);
  rt.d_uk = bu * rt.C.transpose();
  rt.d_psi = rt.d_uk * skew(a.u);
  rt.d_un = -basis.transpose() * skew(rt.v);
  return rt;
}

}  // namespace

std::string SourceSet::name() const {
  std::string s;
  const bool on[3] = {norm, vertical, rotation};
  for (std::size_t i = 0; i < 3; ++i) {
    if (!on[i]) continue;
    if (!s.empty()) s.push_back('+');
    s.append(kSourceNames[i].name);
  }
  return s.empty() ? "none" : s;
}

SourceSet SourceSet::parse(const std::vector<std::string>& names, std::string_view field) {
  SourceSet s{false, false, false};
  for (const std::string& n : names) {
    switch (parse_enum(kSourceNames, n, field)) {
      case Source::norm:
        s.norm = true;
        break;
      case Source::vertical:
        s.vertical = true;
        break;
      case Source::rotation:
        s.rotation = true;
        break;
    }
  }
  if (s.empty()) throw_option_error(field, "no source given: " + enum_choices(kSourceNames));
  return s;
}

std::string_view imu_parameter_name(int i) {
  return kParameterNames[static_cast<std::size_t>(i)];
}

ImuParameters imu_parameters(const Coefficients& g, const AccelCoefficients& a) {
  ImuParameters z;
  const ObservableVector q = observable_part(g);
  const GaugeVector anti = gauge_part(g);
  for (int i = 0; i < kNumObservable; ++i) z[i] = q[i];
  for (int i = 0; i < 3; ++i) z[kNumObservable + i] = anti[static_cast<std::size_t>(i)];
  for (int i = 0; i < kNumAccelCoefficients; ++i) z[kAccelOffset + i] = a[i];
  return z;
}

void split_imu_parameters(const ImuParameters& z, Coefficients& g, AccelCoefficients& a) {
  gyro_from_parameters(z.data(), g.data());
  for (int i = 0; i < kNumAccelCoefficients; ++i) a[i] = z[kAccelOffset + i];
}

Eigen::Matrix<double, kNumImuParameters, kNumImuParameters> canonical_from_parameters() {
  Eigen::Matrix<double, kNumImuParameters, kNumImuParameters> j =
      Eigen::Matrix<double, kNumImuParameters, kNumImuParameters>::Identity();
  j.topLeftCorner<kNumCoefficients, kNumObservable>() = observable_jacobian();
  j.block<kNumCoefficients, kNumGauge>(0, kNumObservable) =
      antisymmetric_directions() / std::sqrt(2.0);
  return j;
}

ImuProblem::ImuProblem(const ImuDwellData& data, const Geodetic& site,
                       const ImuParameters& reference, double gravity_mps2)
    : data_(data),
      site_(site),
      gravity_(std::isnan(gravity_mps2) ? normal_gravity(site) : gravity_mps2) {
  data_.check_consistent();
  if (data_.has_accel) {
    const State st = evaluate_state(data_, reference, gravity_, std::sin(site_.lat_rad));
    for (const ImuTransition& t : data_.transitions) {
      bases_.push_back(orthogonal_basis(st.dwells[static_cast<std::size_t>(t.from + 1)].u));
    }
  }
}

int ImuProblem::residual_count(const SourceSet& s) const {
  const int m = data_.size();
  int n = data_.has_accel ? m : 0;
  if (s.norm) n += m;
  if (s.vertical && data_.has_accel) n += m;
  if (s.rotation && data_.has_accel) n += 2 * static_cast<int>(data_.transitions.size());
  return n;
}

std::vector<ResidualInfo> ImuProblem::residual_info(const SourceSet& s) const {
  std::vector<ResidualInfo> out;
  const int m = data_.size();
  auto add = [&](const char* kind, int count, int comps) {
    for (int k = 0; k < count; ++k) {
      for (int c = 0; c < comps; ++c) out.push_back({kind, k, c});
    }
  };
  if (data_.has_accel) add("accel-norm", m, 1);
  if (s.norm) add("norm", m, 1);
  if (s.vertical && data_.has_accel) add("vertical", m, 1);
  if (s.rotation && data_.has_accel) add("rotation", static_cast<int>(data_.transitions.size()), 2);
  return out;
}

void ImuProblem::evaluate(const SourceSet& s, const ImuParameters& z, Eigen::VectorXd& r,
                          Eigen::MatrixXd* jac) const {
  const State st = evaluate_state(data_, z, gravity_, std::sin(site_.lat_rad));
  const int rows = residual_count(s);
  r.resize(rows);
  if (jac != nullptr) jac->setZero(rows, kNumImuParameters);
  int row = 0;
  auto put = [&](const Jet& j) {
    r[row] = j.a;
    if (jac != nullptr) jac->row(row) = j.v.transpose();
    ++row;
  };
  const bool accel = data_.has_accel;
  if (accel) {
    for (const DwellState& d : st.dwells) put(d.accel_norm);
  }
  if (s.norm) {
    for (const DwellState& d : st.dwells) put(d.norm);
  }
  if (s.vertical && accel) {
    for (const DwellState& d : st.dwells) put(d.vertical);
  }
  if (s.rotation && accel) {
    for (std::size_t k = 0; k < data_.transitions.size(); ++k) {
      const ImuTransition& t = data_.transitions[k];
      const DwellState& a = st.dwells[static_cast<std::size_t>(t.from)];
      const DwellState& b = st.dwells[static_cast<std::size_t>(t.from + 1)];
      const RotationTerm rt = rotation_term(t, a, b, bases_[k], st.map, jac != nullptr);
      r.segment<2>(row) = rt.r;
      if (jac != nullptr) {
        const Eigen::Matrix3Xd dpsi = rt.E * rt.rot.parameter_sensitivity(st.dM, st.db) -
                                      rt.rot.duration_s * units::kDph * a.dw;
        jac->middleRows<2>(row) = rt.d_psi * dpsi + rt.d_uk * a.du + rt.d_un * b.du;
      }
      row += 2;
    }
  }
}

Eigen::Matrix3d ImuProblem::measured_turn(int k, const ImuParameters& z) const {
  const State st = evaluate_state(data_, z, gravity_, std::sin(site_.lat_rad));
  const ImuTransition& t = data_.transitions.at(static_cast<std::size_t>(k));
  const TransitionRotation rot = integrate_transition(t.gyro, t.dt_s, st.map, false);
  return earth_removal(st.dwells[static_cast<std::size_t>(t.from)].w, rot.duration_s) *
         rot.rotation;
}

Eigen::MatrixXd ImuProblem::residual_covariance(const SourceSet& s, const ImuParameters& z,
                                                const GyroNoiseOptions& gyro,
                                                const AccelNoiseOptions& accel,
                                                bool gyro_about_average) const {
  gyro.validate();
  accel.validate();
  const State st = evaluate_state(data_, z, gravity_, std::sin(site_.lat_rad));
  const int m = data_.size();
  const int rows = residual_count(s);
  const auto nt = static_cast<int>(data_.transitions.size());
  // Derivatives with respect to the elementary noises, axis-major per dwell (a m + k).
  Eigen::MatrixXd g_w = Eigen::MatrixXd::Zero(rows, 3 * m);
  Eigen::MatrixXd g_f = Eigen::MatrixXd::Zero(rows, 3 * m);
  Eigen::MatrixXd g_j = Eigen::MatrixXd::Zero(rows, 3 * m);
  Eigen::MatrixXd g_t = Eigen::MatrixXd::Zero(rows, 3 * nt);
  Eigen::MatrixXd cov_t = Eigen::MatrixXd::Zero(3 * nt, 3 * nt);
  auto set3 = [m](Eigen::MatrixXd& g, int row, int k, const Eigen::Vector3d& v) {
    for (int a = 0; a < 3; ++a) g(row, a * m + k) += v[a];
  };
  int row = 0;
  const bool has_accel = data_.has_accel;
  if (has_accel) {
    for (int k = 0; k < m; ++k) set3(g_f, row++, k, st.dwells[static_cast<std::size_t>(k)].u);
  }
  if (s.norm) {
    for (int k = 0; k < m; ++k) {
      const DwellState& d = st.dwells[static_cast<std::size_t>(k)];
      const Eigen::Vector3d dir = d.w.normalized();
      set3(g_w, row, k, dir);
      set3(g_j, row++, k, dir.cwiseProduct(d.w));
    }
  }
  if (s.vertical && has_accel) {
    for (int k = 0; k < m; ++k) {
      const DwellState& d = st.dwells[static_cast<std::size_t>(k)];
      set3(g_w, row, k, d.u);
      set3(g_j, row, k, d.u.cwiseProduct(d.w));
      set3(g_f, row++, k, (d.w - d.u * d.u.dot(d.w)) / d.f_norm);
    }
  }
  if (s.rotation && has_accel) {
    Eigen::Vector3d white;
    for (std::size_t a = 0; a < 3; ++a)
      white[static_cast<Eigen::Index>(a)] = std::pow(gyro.axes[a].white, 2);
    for (int k = 0; k < nt; ++k) {
      const ImuTransition& t = data_.transitions[static_cast<std::size_t>(k)];
      const int from = t.from;
      const DwellState& a = st.dwells[static_cast<std::size_t>(from)];
      const DwellState& b = st.dwells[static_cast<std::size_t>(from + 1)];
      const RotationTerm rt =
          rotation_term(t, a, b, bases_[static_cast<std::size_t>(k)], st.map, true, white);
      const double to_rad_T = rt.rot.duration_s * units::kDph;
      const Eigen::Matrix<double, 2, 3> pe = rt.d_psi * rt.E;
      // Dwell bias: integrated through the turn, and in the Earth-rate removal.
      const Eigen::Matrix<double, 2, 3> dw = pe * rt.rot.rate_sensitivity - rt.d_psi * to_rad_T;
      const Eigen::Matrix<double, 2, 3> dj =
          pe * rt.rot.jitter_sensitivity - rt.d_psi * to_rad_T * a.w.asDiagonal();
      const Eigen::Matrix3d pa = (Eigen::Matrix3d::Identity() - a.u * a.u.transpose()) / a.f_norm;
      const Eigen::Matrix3d pb = (Eigen::Matrix3d::Identity() - b.u * b.u.transpose()) / b.f_norm;
      const Eigen::Matrix<double, 2, 3> dfa = rt.d_uk * pa, dfb = rt.d_un * pb;
      for (int c = 0; c < 2; ++c, ++row) {
        set3(g_w, row, from, dw.row(c).transpose());
        set3(g_j, row, from, dj.row(c).transpose());
        set3(g_f, row, from, dfa.row(c).transpose());
        set3(g_f, row, from + 1, dfb.row(c).transpose());
        g_t.block<1, 3>(row, 3 * k) = pe.row(c);
      }
      cov_t.block<3, 3>(3 * k, 3 * k) = rt.rot.white_covariance;
    }
  }
  // Dwell-mean covariances per axis (noise/dwell_covariance.hpp).
  std::vector<noise::Interval> intervals;
  for (const ImuDwell& d : data_.dwells) intervals.push_back({d.start_s, d.dwell_s});
  Eigen::MatrixXd cov = Eigen::MatrixXd::Zero(rows, rows);
  // m - 1 w^T m: the dwell means about their length-weighted average.
  Eigen::MatrixXd about_average = Eigen::MatrixXd::Identity(m, m);
  if (gyro_about_average) {
    Eigen::RowVectorXd w(m);
    for (int k = 0; k < m; ++k) w[k] = data_.dwells[static_cast<std::size_t>(k)].dwell_s;
    about_average -= Eigen::VectorXd::Ones(m) * (w / w.sum());
  }
  for (int a = 0; a < 3; ++a) {
    const auto as = static_cast<std::size_t>(a);
    if (!gyro.axes[as].is_zero()) {
      Eigen::MatrixXd c = noise::dwell_mean_covariance(gyro.axes[as], intervals, gyro.flicker);
      if (gyro_about_average) c = about_average * c * about_average.transpose();
      const auto g = g_w.middleCols(a * m, m);
      cov.noalias() += g * c * g.transpose();
    }
    if (has_accel && !accel.axes[as].is_zero()) {
      const Eigen::MatrixXd c =
          noise::dwell_mean_covariance(accel.axes[as], intervals, accel.flicker);
      const auto g = g_f.middleCols(a * m, m);
      cov.noalias() += g * c * g.transpose();
    }
  }
  const double j = 1e-6 * gyro.sf_jitter_ppm;
  cov.noalias() += (j * j) * g_j * g_j.transpose();
  if (nt > 0) cov.noalias() += g_t * cov_t * g_t.transpose();
  return cov;
}

}  // namespace fogcal::calib
