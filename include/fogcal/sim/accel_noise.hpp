/// @file
/// The accelerometer noise model shared by the rotation-schedule simulator, the calibration's
/// weights and its Cramér-Rao bound (the accelerometer counterpart of sim/gyro_noise.hpp):
/// per axis the IEEE Std 1293 terms of noise/noise_terms.hpp with the rate unit u = m/s^2 —
/// velocity random walk as white noise, bias instability as flicker noise (a log-spaced
/// Gauss-Markov sum, noise/flicker.hpp), optionally rate random walk. Flicker does not average
/// away with longer dwells and correlates the dwell means of neighbouring dwells, which is what
/// limits the verticals the transitions are judged against.
///
/// The noise is added to the true specific force before the accelerometer model.
///
/// Defaults, the one place they are stated: a navigation-grade accelerometer, VRW
/// 10 ug/sqrt(Hz) and bias instability 5 ug on every axis.
#pragma once

#include <array>

#include "fogcal/noise/flicker.hpp"
#include "fogcal/noise/noise_model_file.hpp"
#include "fogcal/noise/noise_terms.hpp"

namespace fogcal {

struct AccelNoiseOptions {
  static constexpr double kDefaultVrwUgRtHz = 10.0;
  static constexpr double kDefaultBiasInstabilityUg = 5.0;

  /// Per axis x, y, z, u = m/s^2.
  std::array<noise::NoiseTerms, 3> axes =
      datasheet_axes(kDefaultVrwUgRtHz, kDefaultBiasInstabilityUg);
  noise::FlickerBand flicker;  ///< band of the flicker approximation

  void validate() const;  ///< OptionError naming the field
  /// All noise off.
  static AccelNoiseOptions none();
  /// The same datasheet figures on every axis: VRW (ug/sqrt(Hz)), bias instability (ug,
  /// flicker), rate random walk (ug/sqrt(s)).
  static AccelNoiseOptions datasheet(double vrw_ug_rthz, double bias_instability_ug,
                                     double rrw_ug_rts = 0.0);
  /// The accelerometer part of a noise model file; the defaults when it has none.
  static AccelNoiseOptions from_model(const noise::ImuNoiseModel& model);
  double vrw_ug_rthz() const;          ///< of axis x
  double bias_instability_ug() const;  ///< of axis x

 private:
  static std::array<noise::NoiseTerms, 3> datasheet_axes(double vrw_ug_rthz,
                                                         double bias_instability_ug,
                                                         double rrw_ug_rts = 0.0);
};

}  // namespace fogcal
