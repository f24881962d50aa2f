/// @file
/// Strapdown inertial mechanisation on increments (Savage 1998; Titterton & Weston ch. 11),
/// ENU navigation frame, body Right-Forward-Up, attitude as the quaternion of C_b^n.
///
/// One update over the sample interval T from t_{k-1} to t_k, with angle and velocity
/// increments (dtheta_k, dv_k) in the body frame:
///
///  Midpoint Earth quantities: velocity and position are extrapolated to t_{k-1} + T/2 from the
///  last two states, x_mid = x_{k-1} + (x_{k-1} - x_{k-2})/2; w_ie^n, w_en^n, g there.
///
///  Attitude, the mechanisation's coning term (two-sample: current plus previous increment):
///    phi_k   = dtheta_k + (1/12) dtheta_{k-1} x dtheta_k                     (coning)
///    zeta_k  = w_in^n(mid) T                                                  (frame rotation)
///    q_k     = q(-zeta_k) * q_{k-1} * q(phi_k)
///
///  Velocity, with rotation and sculling compensation:
///    dv_rs   = dv_k + 1/2 dtheta_k x dv_k
///              + 1/12 (dtheta_{k-1} x dv_k + dv_{k-1} x dtheta_k)             (sculling)
///    dv_sf^n = (I - 1/2 [zeta_k x]) C_b^n(k-1) dv_rs
///    v_k     = v_{k-1} + dv_sf^n + (g^n - (2 w_ie^n + w_en^n) x v_mid) T
///
///  Position, trapezoidal: (lat, lon, h)_k = (lat, lon, h)_{k-1} + M_pv(mid) (v_{k-1} + v_k)/2 T
///  with M_pv = diag(1/(R_M+h), 1/((R_N+h) cos L), 1).
///
///  Vertical channel: free inertial (diverges), fixed height (v_U = 0, h = reference) or damped by
///  a second-order loop on h - h_ref (time constant tau: k1 = 2/tau, k2 = 1/tau^2).
///
/// No heap allocation per sample; fixed-size Eigen types only.
#pragma once

#include <cmath>
#include <limits>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "fogcal/geo/earth.hpp"
#include "fogcal/geo/geodetic.hpp"
#include "fogcal/geo/rotation.hpp"

namespace fogcal::nav {

/// Navigation state at one instant.
struct NavState {
  double t_s = 0.0;
  Eigen::Quaterniond q_bn = Eigen::Quaterniond::Identity();  ///< C_b^n (body RFU -> ENU)
  Eigen::Vector3d vel_enu_mps = Eigen::Vector3d::Zero();     ///< ENU velocity, m/s
  Geodetic pos;
};

enum class VerticalChannel {
  free_inertial,  ///< unaided: the height diverges (gravity feedback)
  fixed_height,   ///< v_U = 0, h = reference height (default: static runs, ships)
  damped,         ///< second-order loop on h - reference height
};

struct MechanisationOptions {
  VerticalChannel vertical = VerticalChannel::fixed_height;
  /// Reference height for fixed_height / damped, m. NaN = the initial height.
  double reference_height_m = std::numeric_limits<double>::quiet_NaN();
  /// Time constant of the damped vertical loop, s.
  double vertical_tau_s = 100.0;
  /// Coning and sculling corrections (off only to study their effect).
  bool coning = true;
  bool sculling = true;

  void validate() const;  ///< OptionError naming the field
};

/// Two-sample coning correction: phi = dtheta_k + (1/12) dtheta_{k-1} x dtheta_k.
inline Eigen::Vector3d coning_rotation_vector(const Eigen::Vector3d& dtheta_prev,
                                              const Eigen::Vector3d& dtheta) {
  return dtheta + dtheta_prev.cross(dtheta) / 12.0;
}

/// Rotation plus sculling compensated velocity increment (body frame):
/// dv + 1/2 dtheta x dv + 1/12 (dtheta_prev x dv + dv_prev x dtheta).
inline Eigen::Vector3d sculling_velocity_increment(const Eigen::Vector3d& dtheta_prev,
                                                   const Eigen::Vector3d& dv_prev,
                                                   const Eigen::Vector3d& dtheta,
                                                   const Eigen::Vector3d& dv) {
  return dv + 0.5 * dtheta.cross(dv) + (dtheta_prev.cross(dv) + dv_prev.cross(dtheta)) / 12.0;
}

/// The strapdown integrator. Copyable value type; one `update` per IMU sample.
class Mechanisation {
 public:
  explicit Mechanisation(const NavState& initial, const MechanisationOptions& options = {});

  /// Integrates one sample interval of length dt_s with body increments (rad, m/s).
  void update(const Eigen::Vector3d& dtheta_rad, const Eigen::Vector3d& dv_mps, double dt_s);

  /// Attitude-only update (no navigation-frame rotation, no velocity): for coning studies and
  /// for the body-frame integration of inertial-frame alignment.
  static void update_body_attitude(Eigen::Quaterniond& q, const Eigen::Vector3d& dtheta_prev,
                                   const Eigen::Vector3d& dtheta, bool coning = true);

  const NavState& state() const { return s_; }
  /// Replaces attitude and velocity (alignment feedback), keeping the increment history.
  void correct(const Eigen::Quaterniond& q_bn, const Eigen::Vector3d& vel_enu_mps);
  double reference_height_m() const { return h_ref_; }
  void set_reference_height(double h_m) { h_ref_ = h_m; }

 private:
  MechanisationOptions opt_;
  NavState s_;
  Eigen::Vector3d prev_dtheta_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d prev_dv_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d prev_vel_ = Eigen::Vector3d::Zero();  ///< v_{k-2} for the midpoint
  Geodetic prev_pos_;                                   ///< pos_{k-2}
  double h_ref_ = 0.0;
};

}  // namespace fogcal::nav
