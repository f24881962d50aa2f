/// @file
/// The gyro noise model shared by the static multi-position simulator, the IMU simulator, the
/// Cramér-Rao bound and the least-squares weights (noise.md): per axis the IEEE Std 952 terms
/// of noise/noise_terms.hpp in deg/h (angle random walk, bias instability as flicker noise
/// whose Allan deviation is flat at 0.664 B, rate random walk, ...), plus what only a FOG
/// triad's output has: a per-position scale-factor jitter, output quantisation and spikes.
///
/// Bias instability is flicker noise by default (a sum of Gauss-Markov processes with
/// log-spaced correlation times, noise/flicker.hpp): it does not average away with longer
/// dwells and it correlates neighbouring dwells. The single first-order Gauss-Markov bias of
/// fogcal 0.1 stays available (`BiasModel::gauss_markov`): its dwell means do average away, as
/// sqrt(2 tau / T), which is why it is not the default.
///
/// The noise is added to the true rate (deg/h) before the FOG model N = K (E w + w0), except
/// quantisation and spikes, which act on the output.
#pragma once

#include <array>
#include <cstdint>

#include "fogcal/core/enum_names.hpp"
#include "fogcal/noise/flicker.hpp"
#include "fogcal/noise/noise_model_file.hpp"
#include "fogcal/noise/noise_terms.hpp"

namespace fogcal {

enum class BiasModel { flicker, gauss_markov };
inline constexpr EnumTable<BiasModel, 2> kBiasModelNames{
    {{BiasModel::flicker, "flicker"}, {BiasModel::gauss_markov, "gauss-markov"}}};

struct GyroNoiseOptions {
  /// Per axis x, y, z, rate unit deg/h. Default: the paper's Table 4 sensor, ARW
  /// 0.0005 deg/sqrt(h) and bias instability 0.005 deg/h (flicker) on every axis.
  std::array<noise::NoiseTerms, 3> axes = paper_axes();
  noise::FlickerBand flicker;  ///< band of the flicker approximation
  /// Scale-factor jitter, ppm (1-sigma, drawn once per static position; paper: 10 ppm
  /// stability).
  double sf_jitter_ppm = 10.0;
  /// Output quantisation step, output units per sample (samples mode; 0 = none).
  double quantisation = 0.0;
  /// Probability that a sample is an outlier spike (samples mode only), and its size, deg/h.
  double spike_probability = 0.0;
  double spike_dph = 1000.0;

  void validate() const;  ///< OptionError naming the field
  /// All noise off (for noise-free tests).
  static GyroNoiseOptions none();
  /// The same datasheet figures on every axis: ARW (deg/sqrt(h)), bias instability (deg/h) as
  /// flicker or as one Gauss-Markov process of correlation time `bias_corr_s`, rate random walk
  /// ((deg/h)/sqrt(h)). OptionError naming the figure (noise.arw_deg_rth, ...) when one is
  /// negative, not finite or absurdly large (> 1e6).
  static GyroNoiseOptions datasheet(double arw_deg_rth, double bias_instability_dph,
                                    BiasModel model = BiasModel::flicker,
                                    double bias_corr_s = 100.0, double rrw_dph_rth = 0.0);
  /// The gyro part of a noise model file (noise/noise_model_file.hpp).
  static GyroNoiseOptions from_model(const noise::ImuNoiseModel& model);
  /// The noise model file's form of this model (gyro only).
  noise::ImuNoiseModel model() const;
  /// True when every axis has the same terms.
  bool uniform() const;
  /// ARW of axis 0, deg/sqrt(h), and bias instability of axis 0, deg/h (flicker B or the
  /// Gauss-Markov sigma), for one-line descriptions.
  double arw_deg_rth() const;
  double bias_instability_dph() const;
  BiasModel bias_model() const;

 private:
  static std::array<noise::NoiseTerms, 3> paper_axes();
};

}  // namespace fogcal
