/// @file
/// Flicker (1/f) bias instability approximated by a sum of independent first-order
/// Gauss-Markov (GM) processes with log-spaced correlation times (noise.md "Flicker from
/// Gauss-Markov processes" [choice]).
///
/// One GM process x with autocovariance sigma^2 exp(-|t|/tau) has the Allan variance
/// (noise.md; Papoulis-style double integral of the autocovariance)
///
///     sigma_A^2(T) = (sigma^2 tau^2 / T^2) (2T/tau - 3 + 4 e^{-T/tau} - e^{-2T/tau})
///
/// rising like (2/3) sigma^2 T/tau for T << tau, falling like 2 sigma^2 tau/T for T >> tau.
///
/// Construction (our choice): the correlation times are tau_i = tau_min_s * 10^{i/per_decade},
/// i = -ceil(per_decade/2)..K with tau_K >= tau_max_s (half a decade of components below the
/// band: a GM Allan variance rises only like T/tau below its peak, so without them the floor
/// sags by 8 % at tau_min_s). The
/// variances w_i = sigma_i^2 / B^2 solve a non-negative least-squares problem on the *relative*
/// error of the summed Allan variance, sum_i w_i g_i(T) / (2 ln2/pi) - 1, over a grid of 24
/// cluster times per decade from tau_min_s to tau_K. NNLS rather than an equal-peak rule
/// because the end components must be raised to keep the edges flat (they lack a neighbour on
/// one side); for two per decade the interior weights come out nearly equal (sigma_i ~ 0.6 B),
/// for denser bands NNLS leaves some components at zero. Result (tested): the summed Allan
/// deviation is within 0.5 % of 0.664 B over [tau_min_s, tau_max_s] for per_decade 2, within
/// 2 % for per_decade 1..10. Below tau_min_s it
/// falls like sqrt(T), above tau_max_s like 1/sqrt(T).
///
/// Note: true 1/f noise has no finite variance; the GM sum truncates it at tau_max_s, so the
/// *absolute* variance of a dwell mean grows with log(tau_max_s) while Allan variances and
/// differences of dwell means within the band do not depend on it.
#pragma once

#include <string_view>
#include <vector>

namespace fogcal::noise {

/// The band of correlation times of the flicker approximation.
struct FlickerBand {
  double tau_min_s = 1.0;  ///< shortest correlation time, s
  /// Longest correlation time, s: 1e6 s keeps the floor flat beyond a day-long log and keeps
  /// multi-day dwell sequences correlated as 1/f noise is.
  double tau_max_s = 1e6;
  int per_decade = 2;  ///< components per decade (1..10); 2 gives < 0.5 % ripple

  /// OptionError naming `field`.<member>: tau_min_s > 0, tau_max_s >= 10 tau_min_s,
  /// 1 <= per_decade <= 10, at most 200 components.
  void validate(std::string_view field) const;
  bool operator==(const FlickerBand&) const = default;
};

/// One GM component: autocovariance sigma^2 exp(-|t|/tau_s), sigma in u.
struct GaussMarkovComponent {
  double sigma = 0.0;
  double tau_s = 1.0;
};

/// The GM components approximating bias instability B (u); empty when B == 0. The band is
/// validated (OptionError "flicker.<member>").
std::vector<GaussMarkovComponent> flicker_components(double bias_instability,
                                                     const FlickerBand& band = {});

/// Allan variance of one GM process at cluster time T (formula above), u^2. Evaluated by a
/// series for T/tau < 0.5, where the closed form cancels.
double gauss_markov_allan_variance(double sigma, double tau_s, double T_s);

/// Allan variance of a sum of independent GM components at cluster time T, u^2.
double gauss_markov_allan_variance(const std::vector<GaussMarkovComponent>& components, double T_s);

}  // namespace fogcal::noise
