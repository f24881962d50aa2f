#include "fogcal/noise/noise_terms.hpp"

#include <cmath>
#include <limits>
#include <string>

#include <fmt/format.h>

#include "fogcal/core/error.hpp"
#include "fogcal/noise/flicker.hpp"

namespace fogcal::noise {

namespace {

void require_coefficient(std::string_view field, std::string_view member, double value) {
  if (!std::isfinite(value) || value < 0.0) {
    throw_option_error(fmt::format("{}.{}", field, member),
                       fmt::format("{} must be a finite number >= 0", value));
  }
}

}  // namespace

void NoiseTerms::validate(std::string_view field) const {
  require_coefficient(field, "quantisation", quantisation);
  require_coefficient(field, "white", white);
  require_coefficient(field, "flicker", flicker);
  require_coefficient(field, "random_walk", random_walk);
  require_coefficient(field, "ramp", ramp);
  require_coefficient(field, "gauss_markov.sigma", gauss_markov.sigma);
  if (gauss_markov.sigma > 0.0) {
    require_positive(fmt::format("{}.gauss_markov.tau_s", field), gauss_markov.tau_s);
  }
}

bool NoiseTerms::is_zero() const {
  return quantisation == 0.0 && white == 0.0 && flicker == 0.0 && random_walk == 0.0 &&
         ramp == 0.0 && gauss_markov.sigma == 0.0;
}

double allan_variance(const NoiseTerms& t, double tau_s) {
  if (!(tau_s > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  // IEEE 952 eq. C.1, term by term.
  double v = 3.0 * t.quantisation * t.quantisation / (tau_s * tau_s) + t.white * t.white / tau_s +
             kFlickerAllanFactor * t.flicker * t.flicker +
             t.random_walk * t.random_walk * tau_s / 3.0 + 0.5 * t.ramp * t.ramp * tau_s * tau_s;
  if (t.gauss_markov.sigma > 0.0) {
    v += gauss_markov_allan_variance(t.gauss_markov.sigma, t.gauss_markov.tau_s, tau_s);
  }
  return v;
}

}  // namespace fogcal::noise
