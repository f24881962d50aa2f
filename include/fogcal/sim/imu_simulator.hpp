/// @file
/// IMU simulation along a trajectory (navigation.md "Simulation"): ideal increments from
/// sim/trajectory.hpp, then the sensor errors:
///
///  gyro   w_k = dtheta_k / T (deg/h) + the noise of gyro_noise.hpp generated in time
///         (noise/noise_generator.hpp: white rate noise, flicker bias instability, rate random
///         walk), then N_k = (1 + j) K (E w_k + w0) with the "now" coefficients (fog_forward,
///         paper eq. 11) and a per-run scale jitter j; quantisation with the remainder carried
///         to the next sample.
///  accel  f_k = (1 + s) dv_k / T + b + white noise (velocity random walk, ug/sqrt(Hz)).
///  GNSS   truth position every interval_s plus white horizontal/vertical noise.
///
/// The IMU is stored raw (kind rate, gyro_unit output, accel_unit mps2; io/imu_csv.hpp) so that
/// any coefficient set can re-navigate it. Truth is kept every truth_interval_s (attitude,
/// velocity, position), always including t = 0 and the end.
#pragma once

#include <cstdint>
#include <functional>

#include <Eigen/Core>

#include "fogcal/io/imu_csv.hpp"
#include "fogcal/io/imu_log.hpp"
#include "fogcal/io/trajectory_log.hpp"
#include "fogcal/model/coefficients.hpp"
#include "fogcal/sim/accel_noise.hpp"
#include "fogcal/sim/gyro_noise.hpp"
#include "fogcal/sim/trajectory.hpp"

namespace fogcal {

struct AccelErrorOptions {
  Eigen::Vector3d bias_ug{30.0, -20.0, 40.0};  ///< constant bias per axis, ug (1 ug = 9.80665e-6)
  Eigen::Vector3d scale_ppm{20.0, -15.0, 10.0};
  /// White noise density, ug/sqrt(Hz) (default: sim/accel_noise.hpp).
  double vrw_ug_rthz = AccelNoiseOptions::kDefaultVrwUgRtHz;

  void validate() const;
  static AccelErrorOptions none();
};

struct GnssOptions {
  bool enabled = true;
  double interval_s = 1.0;
  double horizontal_sigma_m = 0.5;  ///< DGPS-like, per axis
  double vertical_sigma_m = 1.0;

  void validate() const;
};

struct ImuSimOptions {
  Coefficients now = Coefficients::paper_preset();  ///< the triad's current ("now") coefficients
  GyroNoiseOptions gyro_noise;
  AccelErrorOptions accel;
  GnssOptions gnss;
  double truth_interval_s = 1.0;
  std::uint64_t seed = 1;

  void validate() const;  ///< OptionError naming the field
  /// No noise, no accelerometer errors, no GNSS noise (coefficients still applied).
  static ImuSimOptions noise_free(const Coefficients& now);
  /// Removes the noise, the accelerometer errors and the GNSS noise; keeps everything else.
  void silence();
};

struct ImuSimResult {
  RawImuLog imu;        ///< raw outputs
  TrajectoryLog truth;  ///< with velocity and attitude
  TrajectoryLog gnss;   ///< empty when disabled
  TrajectorySpec spec;
};

/// Progress: the fraction of the samples simulated (called every 65536 samples).
ImuSimResult simulate_imu(const TrajectorySpec& spec, const ImuSimOptions& options,
                          const std::function<void(double)>& progress = {});

/// Perfect SI increments along a trajectory (no sensor model), with the truth every
/// truth_interval_s in `truth` when given.
ImuLog simulate_ideal_increments(const TrajectorySpec& spec, TrajectoryLog* truth = nullptr,
                                 double truth_interval_s = 1.0);

}  // namespace fogcal
