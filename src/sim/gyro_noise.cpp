#include "fogcal/sim/gyro_noise.hpp"

#include <fmt/format.h>

#include "fogcal/core/error.hpp"
#include "fogcal/noise/datasheet.hpp"

namespace fogcal {

std::array<noise::NoiseTerms, 3> GyroNoiseOptions::paper_axes() {
  noise::NoiseTerms t;
  t.white = noise::datasheet::white_from_arw_deg_rth(0.0005);
  t.flicker = 0.005;
  return {t, t, t};
}

void GyroNoiseOptions::validate() const {
  for (int a = 0; a < 3; ++a)
    axes[static_cast<std::size_t>(a)].validate(fmt::format("noise.axes[{}]", a));
  flicker.validate("noise.flicker");
  require_in_range("noise.sf_jitter_ppm", sf_jitter_ppm, 0.0, 1e5);
  require_in_range("noise.quantisation", quantisation, 0.0, 1e6);
  require_in_range("noise.spike_probability", spike_probability, 0.0, 0.5);
  require_in_range("noise.spike_dph", spike_dph, 0.0, 1e9);
}

GyroNoiseOptions GyroNoiseOptions::none() {
  GyroNoiseOptions n;
  n.axes = {};
  n.sf_jitter_ppm = 0.0;
  return n;
}

GyroNoiseOptions GyroNoiseOptions::datasheet(double arw_deg_rth, double bias_instability_dph,
                                             BiasModel model, double bias_corr_s,
                                             double rrw_dph_rth) {
  // Judged in the datasheet's units, under the names the scenario JSON uses: converted first, a
  // bad --arw would be reported as a white-noise density the user never wrote.
  constexpr double kMax = 1e6;
  require_in_range("noise.arw_deg_rth", arw_deg_rth, 0.0, kMax);
  require_in_range("noise.bias_instability_dph", bias_instability_dph, 0.0, kMax);
  require_in_range("noise.rrw_dph_rth", rrw_dph_rth, 0.0, kMax);
  if (model == BiasModel::gauss_markov) require_positive("noise.bias_corr_s", bias_corr_s);
  GyroNoiseOptions n;
  noise::NoiseTerms t;
  t.white = noise::datasheet::white_from_arw_deg_rth(arw_deg_rth);
  t.random_walk = noise::datasheet::random_walk_from_rrw_dph_rth(rrw_dph_rth);
  if (model == BiasModel::flicker) {
    t.flicker = bias_instability_dph;
  } else {
    t.gauss_markov = {bias_instability_dph, bias_corr_s};
  }
  n.axes = {t, t, t};
  return n;
}

GyroNoiseOptions GyroNoiseOptions::from_model(const noise::ImuNoiseModel& model) {
  GyroNoiseOptions n;
  n.axes = model.gyro;
  n.flicker = model.flicker;
  return n;
}

noise::ImuNoiseModel GyroNoiseOptions::model() const {
  noise::ImuNoiseModel m;
  m.gyro = axes;
  m.flicker = flicker;
  return m;
}

bool GyroNoiseOptions::uniform() const {
  auto same = [](const noise::NoiseTerms& a, const noise::NoiseTerms& b) {
    return a.quantisation == b.quantisation && a.white == b.white && a.flicker == b.flicker &&
           a.random_walk == b.random_walk && a.ramp == b.ramp &&
           a.gauss_markov.sigma == b.gauss_markov.sigma &&
           a.gauss_markov.tau_s == b.gauss_markov.tau_s;
  };
  return same(axes[0], axes[1]) && same(axes[0], axes[2]);
}

double GyroNoiseOptions::arw_deg_rth() const {
  return noise::datasheet::arw_deg_rth_from_white(axes[0].white);
}

double GyroNoiseOptions::bias_instability_dph() const {
  return bias_model() == BiasModel::flicker ? axes[0].flicker : axes[0].gauss_markov.sigma;
}

BiasModel GyroNoiseOptions::bias_model() const {
  return axes[0].gauss_markov.sigma > 0.0 && axes[0].flicker == 0.0 ? BiasModel::gauss_markov
                                                                    : BiasModel::flicker;
}

}  // namespace fogcal
