/// @file
/// Simulation of the hand-rotated calibration experiment (spec/full-imu.md): the ideal
/// increments of a rotation schedule (sim/rotation_schedule.hpp) through both sensors' errors.
///
///  gyro   w_i = dtheta_i / dt (deg/h) + gyro noise (sim/gyro_noise.hpp, generated in time by
///         noise/noise_generator.hpp: ARW, flicker bias instability, ...), then
///         N_i = (1 + j_k) K (E w_i + w0) (model/fog_model.hpp) with a scale-factor jitter j_k
///         drawn per dwell and per axis that holds from the start of dwell k through the turn
///         that leaves it; quantisation with the remainder carried (pulse counting).
///  accel  f_i = dv_i / dt (m/s^2) + accelerometer noise (sim/accel_noise.hpp: VRW, flicker bias
///         instability), then N_a = K_a (E_a f + K2_a o (E_a f)^2 + a_0) (model/accel_model.hpp).
///
/// Samples mode (default): every sample, labelled P01, P02, ... in the dwells and "transition"
/// in the turns (a samples CSV: io/samples_csv.hpp; or an IMU CSV for navigate,
/// raw_imu_log()).
/// Means mode (`means_only`, for Monte Carlo studies): the dwell means are drawn from their exact
/// joint distribution (noise/dwell_covariance.hpp, the model the calibration's weights and bound
/// use; the averaged part of each dwell is all of it, as with labels) and only the samples of
/// each transition window are generated, with the white gyro noise and the jitter (the bias
/// during a few-second turn moves the carried vertical by ~0.02 arcsec and is left out), giving
/// the ImuDwellData that calibration consumes (io/imu_dwells.hpp) at a fraction of the cost.
#pragma once

#include <cstdint>

#include "fogcal/io/imu_dwells.hpp"
#include "fogcal/io/imu_log.hpp"
#include "fogcal/io/samples.hpp"
#include "fogcal/model/accel_model.hpp"
#include "fogcal/model/coefficients.hpp"
#include "fogcal/sim/accel_noise.hpp"
#include "fogcal/sim/gyro_noise.hpp"
#include "fogcal/sim/rotation_schedule.hpp"

namespace fogcal {

struct RotationSimOptions {
  RotationScheduleOptions schedule;
  Coefficients gyro_truth = Coefficients::paper_preset();
  AccelCoefficients accel_truth = default_accel_truth();
  GyroNoiseOptions gyro_noise;    ///< default: the paper's Table 4 sensor
  AccelNoiseOptions accel_noise;  ///< default: navigation grade
  bool means_only = false;
  int margin_samples = 10;  ///< means mode: transition windows reach this far into the dwells
  std::uint64_t seed = 1;

  void validate() const;  ///< OptionError naming the field
  /// A navigation-grade accelerometer triad with realistic errors: K = 1 + (60, -40, 25) ppm,
  /// biases (80, -50, 120) ug, misalignments (25, -15, 30) arcsec, no quadratic term.
  static AccelCoefficients default_accel_truth();
  /// Noise off on both sensors (the coefficients still apply).
  static RotationSimOptions noise_free();
};

struct RotationSimResult {
  RotationSchedule schedule;
  SampleLog samples;   ///< samples mode: t, gyro outputs, accelerometer outputs (m/s^2), labels
  ImuDwellData means;  ///< means mode: dwell means and transition windows
};

RotationSimResult simulate_rotation_schedule(const RotationSimOptions& options);

/// The samples of a samples-mode result as a raw IMU log (kind rate, gyro counts, accel m/s^2,
/// site and initial attitude in the header), for `fogcal navigate`.
RawImuLog raw_imu_log(const RotationSimResult& result);

}  // namespace fogcal
