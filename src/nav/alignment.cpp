#include "fogcal/nav/alignment.hpp"

#include <cmath>

#include <fmt/format.h>

#include "fogcal/core/error.hpp"
#include "fogcal/geo/earth.hpp"
#include "fogcal/geo/units.hpp"
#include "fogcal/nav/mechanisation.hpp"

namespace fogcal::nav {

using units::kDeg;

std::string_view to_string(AlignmentMethod m) {
  return enum_name(kAlignmentMethodNames, m);
}

AlignmentMethod alignment_method_from_string(std::string_view s) {
  return parse_enum(kAlignmentMethodNames, s, "align");
}

double default_coarse_fraction(AlignmentMethod m) {
  return m == AlignmentMethod::moored ? 0.5 : 0.3;
}

double AlignmentOptions::coarse_share() const {
  return coarse_fraction.value_or(default_coarse_fraction(method));
}

void AlignmentOptions::validate() const {
  if (method != AlignmentMethod::reference) require_positive("alignment.align_s", align_s);
  if (coarse_fraction) require_in_range("alignment.coarse_fraction", *coarse_fraction, 0.05, 1.0);
  require_positive("alignment.kf_interval_s", kf_interval_s);
  require_positive("alignment.gyro_arw_deg_rth", gyro_arw_deg_rth);
  require_positive("alignment.accel_vrw_ug_rthz", accel_vrw_ug_rthz);
  require_positive("alignment.velocity_sigma_mps", velocity_sigma_mps);
  require_positive("alignment.initial_tilt_deg", initial_tilt_deg);
  require_positive("alignment.initial_heading_deg", initial_heading_deg);
}

std::string AlignmentResult::summary() const {
  return fmt::format(
      "alignment {}: roll {:.4f} deg, pitch {:.4f} deg, yaw {:.4f} deg, latitude "
      "from sensors {:.3f} deg, {} samples",
      to_string(method), attitude.roll_deg, attitude.pitch_deg, attitude.yaw_deg, lat_est_deg,
      samples);
}

Eigen::Matrix3d dcm_from_vector_pairs(const Eigen::Vector3d& r1, const Eigen::Vector3d& r2,
                                      const Eigen::Vector3d& b1, const Eigen::Vector3d& b2) {
  auto triad = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    Eigen::Matrix3d m;
    const Eigen::Vector3d c = a.cross(b);
    m.col(0) = a.normalized();
    m.col(1) = c.normalized();
    m.col(2) = c.cross(a).normalized();
    return m;
  };
  return triad(r1, r2) * triad(b1, b2).transpose();
}

Eigen::Matrix3d coarse_alignment(const Eigen::Vector3d& f_b, const Eigen::Vector3d& w_b,
                                 double lat_rad) {
  const Eigen::Vector3d f_n(0.0, 0.0, 1.0);  // only directions matter
  return dcm_from_vector_pairs(f_n, earth_rate_enu(lat_rad), f_b, w_b);
}

double latitude_from_sensors(const Eigen::Vector3d& f_b, const Eigen::Vector3d& w_b) {
  const double s = f_b.dot(w_b) / (f_b.norm() * w_b.norm());
  return std::asin(std::clamp(s, -1.0, 1.0));
}

namespace {

using Mat6 = Eigen::Matrix<double, 6, 6>;
using Vec6 = Eigen::Matrix<double, 6, 1>;

// Zero-velocity Kalman filter over samples [begin, end) from attitude q (at `begin`).
Eigen::Quaterniond fine_alignment(const ImuLog& log, std::size_t begin, std::size_t end,
                                  const Eigen::Quaterniond& q0, const Geodetic& pos,
                                  const AlignmentOptions& o) {
  const EarthPoint e = earth_point(pos, Eigen::Vector3d::Zero());
  const Eigen::Vector3d g_n(0.0, 0.0, -e.g_mps2);
  Eigen::Quaterniond q = q0;
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  Mat6 P = Mat6::Zero();
  const double tilt = o.initial_tilt_deg * kDeg;
  const double head = o.initial_heading_deg * kDeg;
  P.diagonal() << tilt * tilt, tilt * tilt, head * head, 0.01, 0.01, 0.01;
  const double q_phi = std::pow(o.gyro_arw_deg_rth * kDeg / 60.0, 2);    // rad^2/s
  const double q_v = std::pow(o.accel_vrw_ug_rthz * units::kMicroG, 2);  // (m/s)^2/s
  const double r = o.velocity_sigma_mps * o.velocity_sigma_mps;
  Eigen::Vector3d prev_dth = Eigen::Vector3d::Zero();
  Eigen::Vector3d prev_dv = Eigen::Vector3d::Zero();
  Eigen::Vector3d dv_n_sum = Eigen::Vector3d::Zero();
  double t_acc = 0.0;
  const Eigen::Matrix3d w_ie_x = skew(e.w_ie_n);
  for (std::size_t k = begin; k < end; ++k) {
    const auto c = static_cast<Eigen::Index>(k);
    const double dt = k > 0 ? log.t_s[k] - log.t_s[k - 1] : log.dt_s;
    const Eigen::Vector3d dth = log.dtheta_rad.col(c);
    const Eigen::Vector3d dv = log.dv_mps.col(c);
    const Eigen::Vector3d zeta = e.w_ie_n * dt;
    const Eigen::Vector3d dv_b = sculling_velocity_increment(prev_dth, prev_dv, dth, dv);
    Eigen::Vector3d dv_n = q * dv_b;
    dv_n -= 0.5 * zeta.cross(dv_n);
    v += dv_n + (g_n - 2.0 * e.w_ie_n.cross(v)) * dt;
    q = quaternion_from_rotation_vector(-zeta) * q *
        quaternion_from_rotation_vector(coning_rotation_vector(prev_dth, dth));
    q.normalize();
    prev_dth = dth;
    prev_dv = dv;
    dv_n_sum += dv_n;
    t_acc += dt;
    if (t_acc + 1e-9 < o.kf_interval_s && k + 1 < end) continue;
    // Propagate over the batch with the mean specific force.
    const Eigen::Vector3d f_n = dv_n_sum / t_acc;
    Mat6 F = Mat6::Zero();
    F.block<3, 3>(0, 0) = -w_ie_x;
    F.block<3, 3>(3, 0) = skew(f_n);
    F.block<3, 3>(3, 3) = -2.0 * w_ie_x;
    const Mat6 Ft = F * t_acc;
    const Mat6 Phi = Mat6::Identity() + Ft + 0.5 * Ft * Ft;
    Mat6 Q = Mat6::Zero();
    Q.diagonal() << q_phi, q_phi, q_phi, q_v, q_v, q_v;
    P = Phi * P * Phi.transpose() + Q * t_acc;
    // Update with z = v (H = [0 I]).
    const Eigen::Matrix3d S = P.block<3, 3>(3, 3) + r * Eigen::Matrix3d::Identity();
    const Eigen::Matrix<double, 6, 3> K = P.block<6, 3>(0, 3) * S.inverse();
    const Vec6 x = K * v;
    Mat6 IKH = Mat6::Identity();
    IKH.block<6, 3>(0, 3) -= K;
    P = IKH * P * IKH.transpose() + r * K * K.transpose();  // Joseph form
    // Feedback: C = (I + [phi x]) C~, v = v~ - dv.
    q = quaternion_from_rotation_vector(x.head<3>()) * q;
    q.normalize();
    v -= x.tail<3>();
    dv_n_sum.setZero();
    t_acc = 0.0;
  }
  return q;
}

// Inertial-frame coarse alignment over samples [0, end).
Eigen::Quaterniond inertial_frame_alignment(const ImuLog& log, std::size_t end,
                                            const Geodetic& pos) {
  const EarthPoint e = earth_point(pos, Eigen::Vector3d::Zero());
  const Eigen::Vector3d axis = e.w_ie_n.normalized();
  const Eigen::Vector3d f_n(0.0, 0.0, e.g_mps2);
  Eigen::Quaterniond q_b = Eigen::Quaterniond::Identity();  // C_b^{b0}
  Eigen::Vector3d v_b0 = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_i0 = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_b0_half = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_i0_half = Eigen::Vector3d::Zero();
  Eigen::Vector3d prev_dth = Eigen::Vector3d::Zero();
  Eigen::Vector3d prev_dv = Eigen::Vector3d::Zero();
  const std::size_t half = end / 2;
  double t = 0.0;
  for (std::size_t k = 0; k < end; ++k) {
    const auto c = static_cast<Eigen::Index>(k);
    const double dt = k > 0 ? log.t_s[k] - log.t_s[k - 1] : log.dt_s;
    const Eigen::Vector3d dth = log.dtheta_rad.col(c);
    const Eigen::Vector3d dv = log.dv_mps.col(c);
    v_b0 += q_b * sculling_velocity_increment(prev_dth, prev_dv, dth, dv);
    const Eigen::AngleAxisd c_n_i0(wgs84::kEarthRate * (t + 0.5 * dt), axis);
    v_i0 += c_n_i0 * f_n * dt;
    Mechanisation::update_body_attitude(q_b, prev_dth, dth);
    prev_dth = dth;
    prev_dv = dv;
    t += dt;
    if (k + 1 == half) {
      v_b0_half = v_b0;
      v_i0_half = v_i0;
    }
  }
  const Eigen::Matrix3d c_b0_i0 = dcm_from_vector_pairs(v_i0_half, v_i0, v_b0_half, v_b0);
  const Eigen::Matrix3d c_n_i0 = Eigen::AngleAxisd(wgs84::kEarthRate * t, axis).toRotationMatrix();
  Eigen::Quaterniond q(c_n_i0.transpose() * c_b0_i0 * q_b.toRotationMatrix());
  q.normalize();
  return q;
}

}  // namespace

AlignmentResult align(const ImuLog& log, const Geodetic& pos, const AlignmentOptions& o,
                      const std::optional<Attitude>& reference_attitude) {
  o.validate();
  AlignmentResult res;
  res.method = o.method;
  if (!log.has_accel()) throw_input_error(log.source, 0, "alignment needs accelerometer data");
  if (log.size() < 2) throw_input_error(log.source, 0, "too few samples to align");
  std::size_t n = 0;
  if (o.method == AlignmentMethod::reference) {
    if (!reference_attitude) {
      throw_option_error("align",
                         "reference alignment needs an attitude (log header or "
                         "reference CSV with roll_deg,pitch_deg,yaw_deg)");
    }
    n = 0;
  } else {
    n = static_cast<std::size_t>(std::llround(o.align_s / log.dt_s));
    if (n < 10 || n > log.size()) {
      throw_input_error(log.source, 0,
                        fmt::format("alignment window {} s needs {} samples, the log has {}",
                                    o.align_s, n, log.size()));
    }
  }
  // Window means (also for reference: the first align_s or the whole log, for lat_est).
  const std::size_t nm =
      n > 0 ? n
            : std::min<std::size_t>(log.size(),
                                    static_cast<std::size_t>(std::llround(o.align_s / log.dt_s)));
  const double t_win = log.t_s[nm - 1] - log.t_s[0] + log.dt_s;
  res.mean_rate_rads =
      log.dtheta_rad.leftCols(static_cast<Eigen::Index>(nm)).rowwise().sum() / t_win;
  res.mean_specific_force_mps2 =
      log.dv_mps.leftCols(static_cast<Eigen::Index>(nm)).rowwise().sum() / t_win;
  res.lat_est_deg = latitude_from_sensors(res.mean_specific_force_mps2, res.mean_rate_rads) / kDeg;
  res.samples = n;
  res.t_end_s = n > 0 ? log.t_s[n - 1] : log.t_s[0] - log.dt_s;

  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  switch (o.method) {
    case AlignmentMethod::reference:
      q = Eigen::Quaterniond(dcm_from_attitude(*reference_attitude));
      break;
    case AlignmentMethod::static_coarse:
      q = Eigen::Quaterniond(
          coarse_alignment(res.mean_specific_force_mps2, res.mean_rate_rads, pos.lat_rad));
      break;
    case AlignmentMethod::static_fine: {
      const std::size_t nc = std::max<std::size_t>(
          10, static_cast<std::size_t>(std::llround(o.coarse_share() * static_cast<double>(n))));
      const double tc = log.t_s[nc - 1] - log.t_s[0] + log.dt_s;
      const Eigen::Vector3d f =
          log.dv_mps.leftCols(static_cast<Eigen::Index>(nc)).rowwise().sum() / tc;
      const Eigen::Vector3d w =
          log.dtheta_rad.leftCols(static_cast<Eigen::Index>(nc)).rowwise().sum() / tc;
      q = Eigen::Quaterniond(coarse_alignment(f, w, pos.lat_rad));
      q = fine_alignment(log, nc, n, q, pos, o);
      break;
    }
    case AlignmentMethod::moored: {
      const std::size_t nc = std::max<std::size_t>(
          10, static_cast<std::size_t>(std::llround(o.coarse_share() * static_cast<double>(n))));
      q = inertial_frame_alignment(log, nc, pos);
      if (nc < n) q = fine_alignment(log, nc, n, q, pos, o);
      break;
    }
  }
  res.q_bn = q.normalized();
  res.attitude = attitude_from_dcm(res.q_bn.toRotationMatrix());
  return res;
}

}  // namespace fogcal::nav
