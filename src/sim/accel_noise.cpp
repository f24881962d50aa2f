#include "fogcal/sim/accel_noise.hpp"

#include <fmt/format.h>

#include "fogcal/noise/datasheet.hpp"

namespace fogcal {

std::array<noise::NoiseTerms, 3> AccelNoiseOptions::datasheet_axes(double vrw_ug_rthz,
                                                                   double bias_instability_ug,
                                                                   double rrw_ug_rts) {
  noise::NoiseTerms t;
  t.white = noise::datasheet::white_from_vrw_ug_rthz(vrw_ug_rthz);
  t.flicker = noise::datasheet::accel_from_ug(bias_instability_ug);
  t.random_walk = noise::datasheet::accel_from_ug(rrw_ug_rts);
  return {t, t, t};
}

void AccelNoiseOptions::validate() const {
  for (int a = 0; a < 3; ++a)
    axes[static_cast<std::size_t>(a)].validate(fmt::format("accel_noise.axes[{}]", a));
  flicker.validate("accel_noise.flicker");
}

AccelNoiseOptions AccelNoiseOptions::none() {
  AccelNoiseOptions n;
  n.axes = {};
  return n;
}

AccelNoiseOptions AccelNoiseOptions::datasheet(double vrw_ug_rthz, double bias_instability_ug,
                                               double rrw_ug_rts) {
  AccelNoiseOptions n;
  n.axes = datasheet_axes(vrw_ug_rthz, bias_instability_ug, rrw_ug_rts);
  return n;
}

AccelNoiseOptions AccelNoiseOptions::from_model(const noise::ImuNoiseModel& model) {
  AccelNoiseOptions n;
  if (model.accel) n.axes = *model.accel;
  n.flicker = model.flicker;
  return n;
}

double AccelNoiseOptions::vrw_ug_rthz() const {
  return noise::datasheet::vrw_ug_rthz_from_white(axes[0].white);
}

double AccelNoiseOptions::bias_instability_ug() const {
  return noise::datasheet::ug_from_accel(axes[0].flicker);
}

}  // namespace fogcal
