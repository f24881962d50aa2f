/// @file
/// Confidence intervals of Allan-type deviations: equivalent degrees of freedom (EDF) and the
/// chi-square interval (NIST SP 1065, Riley 2008, sections 5.3-5.4).
///
/// Noise types are the power-law exponents alpha of the "frequency" PSD S_y(f) ~ f^alpha; for
/// a rate sensor the rate plays the part of frequency, so
///     alpha = +2 white PM  (ADEV slope -1:   quantisation Q)
///     alpha =  0 white FM  (ADEV slope -1/2: angle random walk N)
///     alpha = -1 flicker FM(ADEV slope 0:    bias instability B)
///     alpha = -2 RW FM     (ADEV slope +1/2: rate random walk K; also used for the ramp)
/// (alpha = +1, flicker PM, has the same ADEV slope as white PM and is not chosen from a slope.)
///
/// EDF of the fully overlapping Allan variance, Howe, Allan & Barnes (1981) as tabulated in
/// NIST SP 1065 Table 5, N = number of phase points (rate samples + 1), m = cluster size:
///     WPM  (N+1)(N-2m) / (2(N-m))
///     FPM  exp( sqrt( ln((N-1)/(2m)) ln((2m+1)(N-1)/4) ) )
///     WFM  [3(N-1)/(2m) - 2(N-2)/N] 4m^2/(4m^2+5)
///     FFM  m = 1: 2(N-2)^2/(2.3N-4.9);  m >= 2: 5N^2/(4m(N+3m))
///     RWFM (N-2)/(m(N-3)^2) [(N-1)^2 - 3m(N-1) + 4m^2]
/// (the FFM m = 1 form is squared as in SP 1065; without the square it would give edf < 1).
/// EDF of the total variance, SP 1065 Table 7: b N/m - c with (b, c) = (1.50, 0) WFM,
/// (1.17, 0.22) FFM, (0.93, 0.36) RWFM; Table 5 for WPM.
///
/// Interval at confidence level p (SP 1065 eq. 45): with chi^2_q(nu) the q-quantile,
///     sigma_low^2  = nu sigma^2 / chi^2_{(1+p)/2}(nu),
///     sigma_high^2 = nu sigma^2 / chi^2_{(1-p)/2}(nu).
/// The chi-square quantile inverts the regularised lower incomplete gamma function P(nu/2, x/2)
/// (series / Lentz continued fraction, Numerical Recipes 6.2) by safeguarded Newton steps from
/// the Wilson-Hilferty start; for nu > 1e5 the Wilson-Hilferty value itself is returned
/// (relative error < 1e-7 there, tested).
#pragma once

#include <utility>

namespace fogcal::noise {

/// Power-law exponent alpha chosen from a local ADEV log-log slope: the nearest of
/// -1 (WPM, +2), -1/2 (WFM, 0), 0 (FFM, -1), +1/2 and above (RWFM, -2).
int noise_alpha_from_slope(double adev_slope);

/// SP 1065 Table 5 EDF of the overlapping Allan variance (alpha in {2, 1, 0, -1, -2}).
double edf_overlapping_allan(double n_phase, double m, int alpha);

/// SP 1065 Table 7 EDF of the total variance (Table 5 for alpha = 2, 1).
double edf_total_variance(double n_phase, double m, int alpha);

/// Regularised lower incomplete gamma P(a, x), a > 0, x >= 0.
double regularized_gamma_p(double a, double x);

/// The q-quantile of the chi-square distribution with nu > 0 degrees of freedom, 0 < q < 1.
double chi_square_quantile(double q, double nu);

/// (low, high) deviation interval at confidence `level` for a deviation with `edf` dof.
std::pair<double, double> chi_square_interval(double deviation, double edf, double level);

}  // namespace fogcal::noise
