/// @file
/// Covariance of the dwell means of one axis: the mean rate noise over each of a list of time
/// intervals (static positions), for every term of `NoiseTerms` (noise.md "Dwell means and
/// their covariance"). The matrix C goes into the Fisher information J^T C^-1 J of the bound
/// and, through its Cholesky factor, into generalised least squares and the fast Monte Carlo
/// of dwell_sampler.hpp.
///
/// Time origin t = 0 is the start of the record (the random-walk and ramp terms need one).
/// Intervals [a_i, a_i + T_i] may have any lengths and any gaps, in any order, must not
/// overlap and must start at t >= 0. m_i = (1/T_i) int_{a_i}^{a_i+T_i} x(t) dt. Per term:
///
/// * white rate noise N (two-sided density N^2): Var m_i = N^2/T_i, independent between dwells.
/// * each Gauss-Markov component (flicker sum of flicker.hpp, the optional single GM), with
///   autocovariance sigma^2 e^{-|t|/tau}; exact double integrals:
///       Var m_i = (2 sigma^2 tau/T) [1 - (tau/T)(1 - e^{-T/tau})]
///       Cov(m_i, m_j) = sigma^2 tau^2/(T_i T_j) (1 - e^{-T_i/tau})(1 - e^{-T_j/tau}) e^{-g/tau}
///   for i before j, g = a_j - (a_i + T_i) >= 0 the gap (noise.md gives the equal-length case).
/// * rate random walk K: x = K W(t), W a Wiener process with W(0) = 0, Cov = K^2 min(s,t):
///       Var m_i = K^2 (a_i + T_i/3),  Cov(m_i, m_j) = K^2 (a_i + T_i/2)  for i before j
///   (exact double integrals of min(s,t) over the two intervals).
/// * quantisation Q: white angle noise of standard deviation Q at each dwell boundary (the
///   model behind 3Q^2/tau^2): Var m_i = 2Q^2/T_i^2; dwells that touch (g = 0, sharing a
///   boundary sample) have Cov = -Q^2/(T_i T_j), otherwise 0.
/// * rate ramp R: a random slope of standard deviation R, x = R xi t, xi ~ (0, 1):
///       Cov(m_i, m_j) = R^2 c_i c_j,  c = a + T/2 the interval centre
///   (the generator's ramp has a random sign, which has exactly this second moment).
/// Units: u^2 for terms in u (noise_terms.hpp).
#pragma once

#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "fogcal/noise/flicker.hpp"
#include "fogcal/noise/noise_terms.hpp"

namespace fogcal::noise {

/// A dwell: [start_s, start_s + duration_s], s.
struct Interval {
  double start_s = 0.0;
  double duration_s = 0.0;
};

/// OptionError naming `field`[i] unless every start is finite and >= 0, every duration finite
/// and > 0, and no two intervals overlap (touching is allowed).
void validate_intervals(const std::vector<Interval>& intervals, std::string_view field);

/// The covariance of the dwell means (formulas above), intervals.size() square, u^2.
/// Validates the terms ("noise"), the band ("flicker") and the intervals ("intervals").
Eigen::MatrixXd dwell_mean_covariance(const NoiseTerms& terms,
                                      const std::vector<Interval>& intervals,
                                      const FlickerBand& band = {});

/// How far the bias wanders from what an experiment averaged: the variance, u^2, of
///     m_H - sum_k w_k m_k
/// with m_k the dwell means (weights w, sum w = 1) and m_H the mean over the `horizon_s`
/// seconds that follow the last interval: the constant part of the bias error a navigation
/// over that horizon sees after a calibration that achieved the experiment's average. From
/// dwell_mean_covariance over the intervals and the horizon. Under flicker the figure depends
/// on the band's tau_max (1/f noise has no variance of its own): state the band with it.
double bias_wander_variance(const NoiseTerms& terms, const std::vector<Interval>& intervals,
                            const std::vector<double>& weights, double horizon_s,
                            const FlickerBand& band = {});

/// Cov(m_i, m_j) of one Gauss-Markov process (sigma, tau) for two non-overlapping intervals or
/// Var m_i when they are the same interval; the building block above, exposed for tests.
double gauss_markov_dwell_covariance(double sigma, double tau_s, const Interval& a,
                                     const Interval& b);

}  // namespace fogcal::noise
