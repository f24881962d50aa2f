/// @file
/// Trajectories from segments and their exact truth (navigation.md "Simulation").
///
/// A trajectory starts at a position, attitude and speed and runs through segments:
///   static      no motion (speed must be 0)
///   accelerate  speed changes at accel_mps2 along the track
///   turn        base heading changes at turn_rate_dps (constant speed)
///   cruise      constant speed and heading
///   sway        like cruise (or moored at speed 0) with the oscillation block required
/// Any segment may carry an oscillation block: roll/pitch/yaw = amp sin(2 pi tau / period),
/// faded in and out over ramp_s (smooth cosine window) so that attitude and rate stay continuous.
///
/// Kinematics (ENU, body Right-Forward-Up, PSINS Euler angles C_b^n = Rz(yaw) Rx(pitch) Ry(roll)):
/// the track is horizontal, v^n = s (-sin psi_b, cos psi_b, 0) with the base heading psi_b (yaw
/// positive counter-clockwise, so heading 0 = north, 90 = west); the body attitude is the base
/// attitude plus the oscillations. Position integrates v^n through the Earth model of
/// geo/earth.hpp (RK4). The gyro and accelerometer see
///   w_ib^b = w_nb^b(Euler rates) + C_n^b (w_ie^n + w_en^n),
///   f^b    = C_n^b (dv^n/dt + (2 w_ie^n + w_en^n) x v^n - g^n),
/// integrated over each sample interval by Simpson's rule, so the increments are what an ideal
/// IMU would output, consistent with the mechanisation.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>

#include "fogcal/geo/attitude.hpp"
#include "fogcal/geo/geodetic.hpp"

namespace fogcal {

struct Oscillation {
  double roll_amp_deg = 0.0;
  double roll_period_s = 10.0;
  double pitch_amp_deg = 0.0;
  double pitch_period_s = 7.0;
  double yaw_amp_deg = 0.0;
  double yaw_period_s = 15.0;
  double ramp_s = 5.0;  ///< fade-in/out time at both ends of the segment

  bool active() const { return roll_amp_deg != 0.0 || pitch_amp_deg != 0.0 || yaw_amp_deg != 0.0; }
};

enum class SegmentKind { static_, accelerate, turn, cruise, sway };

struct Segment {
  SegmentKind kind = SegmentKind::static_;
  double duration_s = 0.0;
  double accel_mps2 = 0.0;     ///< accelerate
  double turn_rate_dps = 0.0;  ///< turn (positive = counter-clockwise seen from above = left)
  Oscillation oscillation;
};

struct TrajectorySpec {
  std::string name = "custom";
  Geodetic origin = Geodetic::from_degrees(45.7, 126.6, 0.0);  ///< position at t = 0
  Attitude initial;                                            ///< base attitude at t = 0
  double initial_speed_mps = 0.0;
  double rate_hz = 100.0;  ///< IMU sample rate
  std::vector<Segment> segments;

  double duration_s() const;
  std::size_t samples() const;  ///< total number of IMU samples
  /// OptionError naming the field: durations must be whole numbers of samples, speed must stay
  /// >= 0, static segments need speed 0, oscillation periods > 0, ramps fit the segment.
  void validate() const;
};

/// Built-in presets: "static24h" (45.7N 126.6E, 24 h at 100 Hz) and "lake" (a ~1.5 h ship run
/// with a moored, swaying start, speed and heading changes and manoeuvres).
TrajectorySpec trajectory_preset(std::string_view name);
std::vector<std::string> trajectory_preset_names();

/// Segments file (JSON): {"name", "lat_deg", "lon_deg", "h_m", "roll_deg", "pitch_deg",
/// "yaw_deg", "speed_mps", "rate_hz", "segments": [{"type": "static|accelerate|turn|cruise|sway",
/// "duration_s", "accel_mps2", "turn_rate_dps", "oscillation": {"roll_amp_deg", ...}}]}.
/// Unknown keys are rejected (InputError naming the file and the key).
TrajectorySpec trajectory_from_json(const nlohmann::json& j, std::string_view source);
TrajectorySpec read_trajectory(const std::filesystem::path& path);

/// Truth at one instant.
struct TruthSample {
  double t_s = 0.0;
  Attitude attitude;
  Eigen::Matrix3d c_bn = Eigen::Matrix3d::Identity();
  Eigen::Vector3d vel_enu_mps = Eigen::Vector3d::Zero();
  Geodetic pos;
};

/// Sequential generator: `next` returns the ideal increments of the next sample interval and
/// advances the truth. Static segments without oscillation use the closed form.
class TrajectoryGenerator {
 public:
  explicit TrajectoryGenerator(const TrajectorySpec& spec);

  std::size_t samples() const { return total_; }
  std::size_t index() const { return k_; }
  double dt_s() const { return dt_; }
  bool done() const { return k_ >= total_; }
  /// Ideal angle (rad) and velocity (m/s) increments over (t_k, t_k + dt]; body RFU.
  void next(Eigen::Vector3d& dtheta_rad, Eigen::Vector3d& dv_mps);
  /// Truth at the current time (after the last `next`, or t = 0).
  TruthSample truth() const;

 private:
  struct Kin;  // kinematics at one instant (defined in the .cpp)
  Kin kinematics(double t_abs) const;
  void start_segment();

  TrajectorySpec spec_;
  double dt_ = 0.01;
  std::size_t total_ = 0;
  std::size_t k_ = 0;
  std::size_t seg_ = 0;        ///< current segment
  std::size_t seg_end_k_ = 0;  ///< first sample index after the current segment
  double seg_t0_ = 0.0;        ///< start time of the current segment
  double seg_yaw0_rad_ = 0.0;  ///< base heading at the segment start
  double seg_speed0_ = 0.0;    ///< speed at the segment start
  bool seg_constant_ = false;  ///< closed-form segment (static, no oscillation)
  Eigen::Vector3d const_dtheta_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d const_dv_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d pos_ =
      Eigen::Vector3d::Zero();  ///< truth (lat_rad, lon_rad, h_m) at t_k: RK4 state
};

}  // namespace fogcal
