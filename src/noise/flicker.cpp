#include "fogcal/noise/flicker.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>

#include <fmt/format.h>
#include <Eigen/Core>

#include "fogcal/core/error.hpp"
#include "fogcal/noise/noise_terms.hpp"
#include "noise/detail/nnls.hpp"

namespace fogcal::noise {

namespace {

constexpr int kGridPerDecade = 24;
// Components start half a decade below tau_min_s: the Allan variance of a GM process rises
// only like T/tau below its peak, so without them the floor sags by ~8 % at tau_min_s.
int steps_below(const FlickerBand& band) {
  return std::max(1, (band.per_decade + 1) / 2);
}

// Number of components K+1 for a band (tau_max widened to a whole number of steps).
int component_count(const FlickerBand& band) {
  const double decades = std::log10(band.tau_max_s / band.tau_min_s);
  return static_cast<int>(std::ceil(decades * band.per_decade - 1e-9)) + 1 + steps_below(band);
}

// g(x) = 2x - 3 + 4e^{-x} - e^{-2x}, the bracket of the GM Allan variance, x = T/tau.
double gm_bracket(double x) {
  if (x < 0.5) {
    // Taylor series sum_{k>=3} (-1)^k (4 - 2^k) x^k / k!: the closed form cancels to x^3.
    double term = x * x * x / 6.0;  // x^k/k! at k = 3
    double pow2 = 8.0;
    double sum = 0.0;
    for (int k = 3; k < 30; ++k) {
      const double t = ((k % 2 == 0) ? 1.0 : -1.0) * (4.0 - pow2) * term;
      sum += t;
      if (std::abs(t) < 1e-18 * std::abs(sum)) break;
      term *= x / (k + 1);
      pow2 *= 2.0;
    }
    return sum;
  }
  return 2.0 * x + 4.0 * std::expm1(-x) - std::expm1(-2.0 * x);
}

// Unit weights w_i (sigma_i^2 for B = 1) of a band, by NNLS on the relative error.
std::vector<GaussMarkovComponent> unit_components(const FlickerBand& band) {
  const int n = component_count(band);
  std::vector<double> taus(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    taus[static_cast<std::size_t>(i)] =
        band.tau_min_s *
        std::pow(10.0, static_cast<double>(i - steps_below(band)) / band.per_decade);
  }
  const double tau_top = taus.back();
  const int rows =
      static_cast<int>(std::ceil(std::log10(tau_top / band.tau_min_s) * kGridPerDecade)) + 1;
  Eigen::MatrixXd A(rows, n);
  Eigen::VectorXd b = Eigen::VectorXd::Ones(rows);
  for (int r = 0; r < rows; ++r) {
    const double T = band.tau_min_s * std::pow(10.0, static_cast<double>(r) / kGridPerDecade);
    for (int i = 0; i < n; ++i) {
      A(r, i) = gauss_markov_allan_variance(1.0, taus[static_cast<std::size_t>(i)], T) /
                kFlickerAllanFactor;
    }
  }
  const Eigen::VectorXd w = detail::nnls(A, b);
  std::vector<GaussMarkovComponent> out;
  for (int i = 0; i < n; ++i) {
    if (w(i) > 0.0) out.push_back({std::sqrt(w(i)), taus[static_cast<std::size_t>(i)]});
  }
  return out;
}

}  // namespace

void FlickerBand::validate(std::string_view field) const {
  require_positive(fmt::format("{}.tau_min_s", field), tau_min_s);
  if (!std::isfinite(tau_max_s) || tau_max_s < 10.0 * tau_min_s) {
    throw_option_error(fmt::format("{}.tau_max_s", field),
                       fmt::format("{} must be >= 10 * tau_min_s = {}", tau_max_s, 10 * tau_min_s));
  }
  if (per_decade < 1 || per_decade > 10) {
    throw_option_error(fmt::format("{}.per_decade", field),
                       fmt::format("{} is outside [1, 10]", per_decade));
  }
  if (component_count(*this) > 200) {
    throw_option_error(
        fmt::format("{}.tau_max_s", field),
        fmt::format("band of {} components is too wide (at most 200)", component_count(*this)));
  }
}

std::vector<GaussMarkovComponent> flicker_components(double bias_instability,
                                                     const FlickerBand& band) {
  band.validate("flicker");
  if (!std::isfinite(bias_instability) || bias_instability < 0.0) {
    throw_option_error("flicker.bias_instability",
                       fmt::format("{} must be a finite number >= 0", bias_instability));
  }
  if (bias_instability == 0.0) return {};
  // The unit weights depend on the band only: cache the last band (calls come in runs).
  static std::mutex mutex;
  static FlickerBand cached_band{0.0, 0.0, 0};
  static std::vector<GaussMarkovComponent> cached;
  std::vector<GaussMarkovComponent> unit;
  {
    std::lock_guard<std::mutex> lock(mutex);
    if (!(cached_band == band)) {
      cached = unit_components(band);
      cached_band = band;
    }
    unit = cached;
  }
  for (auto& c : unit) c.sigma *= bias_instability;
  return unit;
}

double gauss_markov_allan_variance(double sigma, double tau_s, double T_s) {
  if (sigma == 0.0) return 0.0;
  const double x = T_s / tau_s;
  // noise.md: (sigma^2 tau^2 / T^2) (2T/tau - 3 + 4e^{-T/tau} - e^{-2T/tau}).
  return sigma * sigma * gm_bracket(x) / (x * x);
}

double gauss_markov_allan_variance(const std::vector<GaussMarkovComponent>& components,
                                   double T_s) {
  double v = 0.0;
  for (const auto& c : components) v += gauss_markov_allan_variance(c.sigma, c.tau_s, T_s);
  return v;
}

}  // namespace fogcal::noise
