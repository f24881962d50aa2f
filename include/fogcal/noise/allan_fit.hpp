/// @file
/// Fit of the IEEE 952 noise model to an Allan curve (allan.hpp):
///
///     sigma^2(tau) = 3Q^2/tau^2 + N^2/tau + (2 ln2/pi) B^2 + K^2 tau/3 + R^2 tau^2/2
///
/// Point estimate: the model is linear in c = (Q^2, N^2, B^2, K^2, R^2) >= 0. Iteratively
/// reweighted non-negative least squares (Lawson-Hanson) on the Allan *variances*, weight of
/// point i = sqrt(edf_i / 2) / model_i (the chi-square standard deviation of sigma_i^2 is
/// model_i sqrt(2/edf_i)); the weights use the model, not the data, so that low points are not
/// favoured; 20 iterations at most. The coefficients are the square roots.
///
/// Term selection: all allowed terms are fitted; a term is dropped, with the reason in
/// FittedTerm::note, when (1) the fit puts it at zero (no support), (2) the tau range cannot
/// see it (its share of the model stays below min_share at every tau), or (3) it is not
/// significant: c_k < significance * sd(c_k) with sd from the bootstrap below. The remaining
/// terms are refitted and their uncertainties re-estimated.
///
/// Uncertainty (our choice): parametric bootstrap. Allan values at neighbouring tau are strongly
/// correlated (the clusters overlap and share data), so weighted-least-squares errors that treat
/// them as independent are several times too small. Instead `bootstrap_replicates` logs are
/// simulated from the fitted model with NoiseGenerator (plus white angle noise of standard
/// deviation Q for quantisation, the model behind 3Q^2/tau^2), each the same duration as the
/// original, re-estimated with the same Allan options at the same tau, and refitted with the
/// same terms; the standard deviation of each coefficient over the replicates is its standard
/// error. Logs longer than max_bootstrap_samples are re-simulated at dt * 2^j (the smallest j
/// that fits), which leaves every Allan value at tau >= dt 2^j statistically unchanged; the
/// few shortest taus are then not in the replicates' fits, which can only make the reported
/// error of the short-tau terms (Q, N) larger (conservative). Seeded (derive_seed(seed, r)):
/// deterministic. With the default 40 replicates a standard error is itself known to ~11 %.
/// The same replicates give the bias correction value = 2 value - mean(replicates) (on by
/// default), which removes e.g. the -0.4 % bias of B that the Gauss-Markov approximation of
/// flicker (flicker.hpp) leaves when the data came from the generator.
/// Tested (allan_fit_test.cpp, 100 seeded logs per case): the +-2 sd intervals cover the true
/// N, B, K, R in 93-97 % of logs; the reported sd is within ~15 % of the empirical spread.
///
/// Classic read-offs (IEEE 952 C.1, from the curve, no fit): N = sigma(tau) sqrt(tau) at the
/// tau whose local slope is nearest -1/2 (the "tau = 1 h" value in deg/sqrt(h) when u = deg/h);
/// B = min sigma / 0.664; K = sigma(tau) sqrt(3/tau) at the tau beyond the minimum whose slope
/// is nearest +1/2 (the "tau = 3 h" value in its units). NaN when no slope within +-0.15.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include "fogcal/noise/allan.hpp"
#include "fogcal/noise/flicker.hpp"
#include "fogcal/noise/noise_terms.hpp"

namespace fogcal::noise {

/// Index of the five power-law terms in arrays: Q, N, B, K, R.
enum class NoiseTerm : int { quantisation = 0, white, flicker, random_walk, ramp };
inline constexpr int kNumNoiseTerms = 5;
std::string_view to_string(NoiseTerm term);

struct AllanFitOptions {
  /// Parametric bootstrap replicates (>= 10; 0 = naive weighted-least-squares errors, which
  /// are too small: for comparison only).
  int bootstrap_replicates = 40;
  std::uint64_t seed = 1;
  /// A term is kept when c_k >= significance * sd(c_k) (variance scale).
  double significance = 2.0;
  /// A term whose share of the model is below this at every tau is "not seen".
  double min_share = 0.02;
  /// Replicates longer than this are simulated at a coarser sample interval.
  std::size_t max_bootstrap_samples = std::size_t{1} << 22;
  /// Terms the fit may use (index NoiseTerm).
  std::array<bool, kNumNoiseTerms> allow = {true, true, true, true, true};
  /// Flicker band of the bootstrap simulation.
  FlickerBand flicker;
  /// Subtract the bootstrap estimate of the bias (mean of the replicates minus the fitted
  /// value) from each coefficient.
  bool bias_correction = true;

  /// OptionError naming the field ("fit.bootstrap_replicates", ...).
  void validate() const;
};

struct FittedTerm {
  double value = 0.0;  ///< coefficient (Q u*s, N u*sqrt(s), B u, K u/sqrt(s), R u/s); 0 if dropped
  double std = 0.0;    ///< standard error (bootstrap unless replicates == 0)
  double uncorrected = 0.0;  ///< the fit's value before the bootstrap bias correction
  bool included = false;
  std::string note;  ///< why dropped, or "slope ..." reading when included
};

struct ClassicReadOffs {
  double white = 0.0, white_tau_s = 0.0;              ///< N, u*sqrt(s), and where read
  double flicker = 0.0, flicker_tau_s = 0.0;          ///< B = min sigma / 0.664, u
  double random_walk = 0.0, random_walk_tau_s = 0.0;  ///< K, u/sqrt(s)
};

struct AllanFitResult {
  NoiseTerms terms;                             ///< fitted coefficients (dropped terms 0)
  std::array<FittedTerm, kNumNoiseTerms> term;  ///< Q, N, B, K, R with errors and notes
  ClassicReadOffs read_offs;
  std::vector<double> model_adev;  ///< fitted sigma(tau) at the curve's tau
  double chi2 = 0.0;               ///< weighted misfit (correlated points!)
  int points = 0;                  ///< tau values used
  int bootstrap_replicates = 0;
  double bootstrap_dt_s = 0.0;  ///< sample interval of the replicates
  /// One line per term: value +- 2 sd, slope, or why it was dropped.
  std::string summary() const;
};

/// Fits a curve from allan_deviation (which carries n, dt and the options the bootstrap
/// repeats). OptionError for bad options; InputError "allan curve" when it has < 2 points.
AllanFitResult fit_allan_curve(const AllanCurve& curve, const AllanFitOptions& options = {});

/// The weighted NNLS point fit alone (c = squared coefficients) on the allowed terms.
std::array<double, kNumNoiseTerms> fit_allan_variances(
    const AllanCurve& curve, const std::array<bool, kNumNoiseTerms>& allow);

/// Basis function of term k: sigma^2 contribution per unit c_k at tau (3/tau^2, 1/tau, ...).
double allan_basis(NoiseTerm term, double tau_s);

}  // namespace fogcal::noise
