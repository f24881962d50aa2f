/// @file
/// Initial alignment (navigation.md "Alignment"): the attitude C_b^n at the end of an
/// alignment window of a vehicle at a known position with no net motion. ENU, body RFU, PSINS
/// Euler convention.
///
/// - static_coarse: double-vector (TRIAD) attitude from the window means of the specific force
///   f^b and angular rate w^b against their ENU counterparts f^n = (0, 0, g) and
///   w_ie^n = w_ie (0, cos L, sin L): C_b^n = M_n M_b^T with M = [v1, v1 x v2, (v1 x v2) x v1]
///   normalised. Accuracy: tilt ~ accelerometer bias / g, heading ~ east gyro bias /
///   (w_ie cos L).
/// - static_fine: static_coarse over the first coarse_fraction of the window, then a
///   zero-velocity Kalman filter over the rest: states phi (attitude error, C~ = (I - [phi x]) C)
///   and dv, dynamics phi' = -w_ie^n x phi + noise, dv' = f^n x phi - 2 w_ie^n x dv + noise,
///   measurement z = v (the vehicle is at rest), feedback of phi and dv after each update.
///   Gyro biases are not estimated: the east bias settles into a heading error, as in a real
///   self-aligned SINS.
/// - moored (swaying, no net motion): inertial-frame coarse alignment, then the same filter.
///   With i0 the navigation frame frozen at t0 and b0 the body frame frozen at t0,
///   C_b^n(t) = C_n^{i0}(t)^T C_{b0}^{i0} C_b^{b0}(t); C_b^{b0} integrates the gyros,
///   C_n^{i0}(t) is the Earth rotation w_ie t about w_ie^n, and C_{b0}^{i0} comes from the
///   double vector of the integrated specific force V^{b0}(t) = int C_b^{b0} f^b and
///   V^{i0}(t) = int C_n^{i0} (0,0,g) at t/2 and t (the sway averages out).
/// - reference: the attitude a data set supplies (log header or reference CSV); no window.
///
/// Latitude from the sensors: sin L = (f . w) / (|f| |w|) (the angle between gravity and the
/// Earth axis), reported whatever the method.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "fogcal/core/enum_names.hpp"
#include "fogcal/geo/attitude.hpp"
#include "fogcal/geo/geodetic.hpp"
#include "fogcal/io/imu_log.hpp"

namespace fogcal::nav {

enum class AlignmentMethod { static_coarse, static_fine, moored, reference };
/// The methods' names (the CLI's `--align` choices).
inline constexpr EnumTable<AlignmentMethod, 4> kAlignmentMethodNames{
    {{AlignmentMethod::static_coarse, "coarse"},
     {AlignmentMethod::static_fine, "static"},
     {AlignmentMethod::moored, "moored"},
     {AlignmentMethod::reference, "reference"}}};
std::string_view to_string(AlignmentMethod m);
/// "coarse" | "static" | "moored" | "reference" (OptionError otherwise).
AlignmentMethod alignment_method_from_string(std::string_view s);

/// The share of the window the coarse stage takes by default for `m` [choice]: 0.5 for moored
/// (the inertial-frame double vector uses the integrated specific force at t/2 and t, and the
/// sway must average out), 0.3 otherwise.
double default_coarse_fraction(AlignmentMethod m);

struct AlignmentOptions {
  AlignmentMethod method = AlignmentMethod::static_fine;
  double align_s = 300.0;  ///< window length (not used by reference)
  /// Share of the window used by the coarse stage; unset: default_coarse_fraction(method).
  std::optional<double> coarse_fraction;
  double kf_interval_s = 0.1;        ///< Kalman update interval
  double gyro_arw_deg_rth = 0.01;    ///< filter process noise on phi (tuning), deg/sqrt(h)
  double accel_vrw_ug_rthz = 50.0;   ///< filter process noise on dv (tuning), ug/sqrt(Hz)
  double velocity_sigma_mps = 0.01;  ///< zero-velocity measurement noise (larger when swaying)
  double initial_tilt_deg = 1.0;     ///< filter prior after the coarse stage
  double initial_heading_deg = 5.0;

  void validate() const;        ///< OptionError naming the field
  double coarse_share() const;  ///< coarse_fraction, or the method's default
};

struct AlignmentResult {
  AlignmentMethod method = AlignmentMethod::static_fine;
  Attitude attitude;  ///< at the end of the window
  Eigen::Quaterniond q_bn = Eigen::Quaterniond::Identity();
  double lat_est_deg = 0.0;                                  ///< from the sensors
  Eigen::Vector3d mean_rate_rads = Eigen::Vector3d::Zero();  ///< body, window mean
  Eigen::Vector3d mean_specific_force_mps2 = Eigen::Vector3d::Zero();
  std::size_t samples = 0;  ///< samples used = index of the first navigation sample
  double t_end_s = 0.0;     ///< time at the end of the window

  std::string summary() const;  ///< one line
};

/// Double-vector attitude C_b^r from two non-parallel vectors seen in r (r1, r2) and in b.
Eigen::Matrix3d dcm_from_vector_pairs(const Eigen::Vector3d& r1, const Eigen::Vector3d& r2,
                                      const Eigen::Vector3d& b1, const Eigen::Vector3d& b2);
/// Static coarse alignment from mean specific force and rate (body) at latitude lat_rad.
Eigen::Matrix3d coarse_alignment(const Eigen::Vector3d& f_b, const Eigen::Vector3d& w_b,
                                 double lat_rad);
/// asin(f . w / (|f| |w|)), rad.
double latitude_from_sensors(const Eigen::Vector3d& f_b, const Eigen::Vector3d& w_b);

/// Aligns on the first align_s of `log` (SI increments with accelerometers) at the known
/// position `pos`. `reference_attitude` is required by the reference method. InputError when
/// the log is shorter than the window or has no accelerometer.
AlignmentResult align(const ImuLog& log, const Geodetic& pos, const AlignmentOptions& options,
                      const std::optional<Attitude>& reference_attitude = std::nullopt);

}  // namespace fogcal::nav
