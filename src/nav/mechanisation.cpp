#include "fogcal/nav/mechanisation.hpp"

#include "fogcal/core/error.hpp"

namespace fogcal::nav {

void MechanisationOptions::validate() const {
  if (!std::isnan(reference_height_m)) {
    require_in_range("mechanisation.reference_height_m", reference_height_m, -1e4, 1e5);
  }
  require_positive("mechanisation.vertical_tau_s", vertical_tau_s);
}

Mechanisation::Mechanisation(const NavState& initial, const MechanisationOptions& options)
    : opt_(options), s_(initial) {
  opt_.validate();
  s_.q_bn.normalize();
  prev_vel_ = s_.vel_enu_mps;
  prev_pos_ = s_.pos;
  h_ref_ = std::isnan(opt_.reference_height_m) ? s_.pos.h_m : opt_.reference_height_m;
  if (opt_.vertical == VerticalChannel::fixed_height) {
    s_.pos.h_m = h_ref_;
    s_.vel_enu_mps.z() = 0.0;
    prev_pos_ = s_.pos;
    prev_vel_ = s_.vel_enu_mps;
  }
}

void Mechanisation::correct(const Eigen::Quaterniond& q_bn, const Eigen::Vector3d& vel_enu_mps) {
  s_.q_bn = q_bn.normalized();
  s_.vel_enu_mps = vel_enu_mps;
  prev_vel_ = vel_enu_mps;
  if (opt_.vertical == VerticalChannel::fixed_height) {
    s_.vel_enu_mps.z() = 0.0;
    prev_vel_.z() = 0.0;
  }
}

void Mechanisation::update_body_attitude(Eigen::Quaterniond& q, const Eigen::Vector3d& dtheta_prev,
                                         const Eigen::Vector3d& dtheta, bool coning) {
  const Eigen::Vector3d phi = coning ? coning_rotation_vector(dtheta_prev, dtheta) : dtheta;
  q = q * quaternion_from_rotation_vector(phi);
  q.normalize();
}

void Mechanisation::update(const Eigen::Vector3d& dtheta, const Eigen::Vector3d& dv, double dt) {
  // Midpoint extrapolation of velocity and position from the last two states.
  const Eigen::Vector3d vel_mid = 1.5 * s_.vel_enu_mps - 0.5 * prev_vel_;
  const Geodetic pos_mid{1.5 * s_.pos.lat_rad - 0.5 * prev_pos_.lat_rad,
                         1.5 * s_.pos.lon_rad - 0.5 * prev_pos_.lon_rad,
                         1.5 * s_.pos.h_m - 0.5 * prev_pos_.h_m};
  const EarthPoint e = earth_point(pos_mid, vel_mid);
  const Eigen::Vector3d zeta = e.w_in_n() * dt;

  // Velocity: rotation + sculling compensated specific-force increment, then gravity/Coriolis.
  const Eigen::Vector3d dv_rs =
      opt_.sculling ? sculling_velocity_increment(prev_dtheta_, prev_dv_, dtheta, dv)
                    : Eigen::Vector3d(dv + 0.5 * dtheta.cross(dv));
  const Eigen::Vector3d dv_b_n = s_.q_bn * dv_rs;
  const Eigen::Vector3d dv_sf = dv_b_n - 0.5 * zeta.cross(dv_b_n);
  Eigen::Vector3d vel_new = s_.vel_enu_mps + dv_sf + e.gravity_coriolis(vel_mid) * dt;

  // Vertical channel.
  double h_new = 0.0;
  switch (opt_.vertical) {
    case VerticalChannel::fixed_height:
      vel_new.z() = 0.0;
      h_new = h_ref_;
      break;
    case VerticalChannel::damped: {
      const double k1 = 2.0 / opt_.vertical_tau_s;
      const double k2 = 1.0 / (opt_.vertical_tau_s * opt_.vertical_tau_s);
      const double dh = s_.pos.h_m - h_ref_;
      vel_new.z() -= k2 * dh * dt;
      h_new = s_.pos.h_m + (0.5 * (s_.vel_enu_mps.z() + vel_new.z()) - k1 * dh) * dt;
      break;
    }
    case VerticalChannel::free_inertial:
      h_new = s_.pos.h_m + 0.5 * (s_.vel_enu_mps.z() + vel_new.z()) * dt;
      break;
  }

  // Position: trapezoidal integration with the midpoint radii.
  const Eigen::Vector3d vel_avg = 0.5 * (s_.vel_enu_mps + vel_new);
  prev_pos_ = s_.pos;
  s_.pos.lat_rad += vel_avg.y() / e.rm_h * dt;
  s_.pos.lon_rad += vel_avg.x() / (e.rn_h * e.cos_lat) * dt;
  s_.pos.h_m = h_new;

  // Attitude: body rotation with the coning term, navigation-frame rotation by -zeta.
  const Eigen::Vector3d phi = opt_.coning ? coning_rotation_vector(prev_dtheta_, dtheta) : dtheta;
  s_.q_bn = quaternion_from_rotation_vector(-zeta) * s_.q_bn * quaternion_from_rotation_vector(phi);
  s_.q_bn.normalize();

  prev_vel_ = s_.vel_enu_mps;
  s_.vel_enu_mps = vel_new;
  prev_dtheta_ = dtheta;
  prev_dv_ = dv;
  s_.t_s += dt;
}

}  // namespace fogcal::nav
