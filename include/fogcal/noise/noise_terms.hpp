/// @file
/// The sensor noise model of one axis (noise.md, IEEE Std 952-1997 Annex C): five power-law
/// terms and, optionally, the legacy single first-order Gauss-Markov bias.
///
/// Units: the module is unit-agnostic. Rates are in a "rate unit" u (deg/h for gyros, m/s^2 for
/// accelerometers; see noise_units.hpp for datasheet conversions), time in s. For a rate output
/// averaged over clusters of length tau the Allan variance is (IEEE 952 eq. C.1)
///
///     sigma^2(tau) = 3Q^2/tau^2 + N^2/tau + (2 ln2/pi) B^2 + K^2 tau/3 + R^2 tau^2/2
///
/// with slopes of sigma(tau) on a log-log plot of -1 (Q), -1/2 (N), 0 (B), +1/2 (K), +1 (R);
/// the flicker floor is sigma = sqrt(2 ln2/pi) B = 0.664 B. The optional Gauss-Markov term adds
/// gauss_markov_allan_variance() of flicker.hpp (noise.md "Flicker from Gauss-Markov").
#pragma once

#include <string_view>

namespace fogcal::noise {

/// First-order Gauss-Markov process with autocovariance sigma^2 exp(-|t|/tau_s) (sigma in u).
/// sigma = 0 switches it off. This is the single-GM bias of the original simulator (sim
/// gyro_noise.hpp), kept as an option: it is *not* bias instability (its dwell means average
/// away for dwells much longer than tau_s).
struct GaussMarkovTerm {
  double sigma = 0.0;  ///< steady-state standard deviation, u
  double tau_s = 0.0;  ///< correlation time, s (> 0 when sigma > 0)
};

/// Noise coefficients of one axis (all >= 0; 0 = term absent).
struct NoiseTerms {
  double quantisation = 0.0;     ///< Q, u*s (angle/velocity quantisation)
  double white = 0.0;            ///< N, u*sqrt(s) (angle/velocity random walk)
  double flicker = 0.0;          ///< B, u (bias instability; Allan floor 0.664 B)
  double random_walk = 0.0;      ///< K, u/sqrt(s) (rate random walk)
  double ramp = 0.0;             ///< R, u/s (rate ramp)
  GaussMarkovTerm gauss_markov;  ///< legacy single Gauss-Markov bias (sigma 0 = off)

  /// OptionError naming `field`.<member> when a coefficient is negative or not finite, or the
  /// Gauss-Markov term is on with a non-positive correlation time.
  void validate(std::string_view field) const;
  /// True when every term is zero.
  bool is_zero() const;
};

/// sigma^2(tau) of eq. (C.1) above plus the Gauss-Markov term, u^2. The flicker term is the
/// ideal 1/f floor (2 ln2/pi) B^2, not its Gauss-Markov approximation. tau_s > 0.
double allan_variance(const NoiseTerms& terms, double tau_s);

/// The factor (2 ln 2 / pi) of the flicker floor; sqrt of it is 0.6643.
inline constexpr double kFlickerAllanFactor = 0.4412712003053032;  // 2*ln(2)/pi

}  // namespace fogcal::noise
