#include "fogcal/noise/dwell_covariance.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <fmt/format.h>

#include "fogcal/core/error.hpp"

namespace fogcal::noise {

namespace {

// (1 - e^{-x}) / x, accurate for small x.
double one_minus_exp_over_x(double x) {
  return x < 1e-300 ? 1.0 : -std::expm1(-x) / x;
}

// 2 (x - 1 + e^{-x}) / x^2, the GM dwell-variance factor Var m / sigma^2, x = T/tau.
double gm_variance_factor(double x) {
  if (x < 0.5) {
    // Series sum_{k>=0} 2 (-x)^k / (k+2)!: the closed form cancels like x^2.
    double term = 1.0;  // (-x)^k / (k+2)! * 2 at k = 0 is 2/2! = 1
    double sum = 0.0;
    for (int k = 0; k < 30; ++k) {
      sum += term;
      if (std::abs(term) < 1e-18 * std::abs(sum)) break;
      term *= -x / (k + 3);
    }
    return sum;
  }
  return 2.0 * (x + std::expm1(-x)) / (x * x);
}

// Relative tolerance for "touching" intervals.
bool touching(double gap, double scale) {
  return std::abs(gap) <= 1e-9 * scale;
}

}  // namespace

void validate_intervals(const std::vector<Interval>& iv, std::string_view field) {
  for (std::size_t i = 0; i < iv.size(); ++i) {
    if (!std::isfinite(iv[i].start_s) || iv[i].start_s < 0.0) {
      throw_option_error(fmt::format("{}[{}].start_s", field, i),
                         fmt::format("{} must be a finite time >= 0 s", iv[i].start_s));
    }
    if (!std::isfinite(iv[i].duration_s) || iv[i].duration_s <= 0.0) {
      throw_option_error(fmt::format("{}[{}].duration_s", field, i),
                         fmt::format("{} must be a finite duration > 0 s", iv[i].duration_s));
    }
  }
  std::vector<std::size_t> order(iv.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return iv[a].start_s < iv[b].start_s; });
  for (std::size_t k = 1; k < order.size(); ++k) {
    const Interval& p = iv[order[k - 1]];
    const Interval& q = iv[order[k]];
    const double gap = q.start_s - (p.start_s + p.duration_s);
    if (gap < 0.0 && !touching(gap, std::max(p.duration_s, q.duration_s))) {
      throw_option_error(
          fmt::format("{}[{}]", field, order[k]),
          fmt::format("overlaps {}[{}] (starts {} s before it ends)", field, order[k - 1], -gap));
    }
  }
}

double gauss_markov_dwell_covariance(double sigma, double tau_s, const Interval& a,
                                     const Interval& b) {
  if (sigma == 0.0) return 0.0;
  const double s2 = sigma * sigma;
  if (a.start_s == b.start_s && a.duration_s == b.duration_s) {
    return s2 * gm_variance_factor(a.duration_s / tau_s);
  }
  const Interval& first = a.start_s <= b.start_s ? a : b;
  const Interval& second = a.start_s <= b.start_s ? b : a;
  const double gap = std::max(0.0, second.start_s - (first.start_s + first.duration_s));
  // sigma^2 tau^2/(T1 T2) (1 - e^{-T1/tau})(1 - e^{-T2/tau}) e^{-gap/tau}
  return s2 * one_minus_exp_over_x(first.duration_s / tau_s) *
         one_minus_exp_over_x(second.duration_s / tau_s) * std::exp(-gap / tau_s);
}

Eigen::MatrixXd dwell_mean_covariance(const NoiseTerms& terms,
                                      const std::vector<Interval>& intervals,
                                      const FlickerBand& band) {
  terms.validate("noise");
  band.validate("flicker");
  validate_intervals(intervals, "intervals");
  std::vector<GaussMarkovComponent> gm = flicker_components(terms.flicker, band);
  if (terms.gauss_markov.sigma > 0.0) {
    gm.push_back({terms.gauss_markov.sigma, terms.gauss_markov.tau_s});
  }
  const auto n = static_cast<Eigen::Index>(intervals.size());
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(n, n);
  const double N2 = terms.white * terms.white;
  const double K2 = terms.random_walk * terms.random_walk;
  const double Q2 = terms.quantisation * terms.quantisation;
  const double R2 = terms.ramp * terms.ramp;
  // The intervals in time order (they do not overlap: validated above).
  std::vector<std::size_t> order(intervals.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
    return intervals[x].start_s < intervals[y].start_s;
  });
  for (Eigen::Index i = 0; i < n; ++i) {
    const Interval& a = intervals[static_cast<std::size_t>(i)];
    const double Ta = a.duration_s;
    const double ca = a.start_s + 0.5 * Ta;
    // Diagonal: white, quantisation, random walk, ramp (the Gauss-Markov parts below).
    C(i, i) = N2 / Ta + 2.0 * Q2 / (Ta * Ta) + K2 * (a.start_s + Ta / 3.0) + R2 * ca * ca;
    for (Eigen::Index j = i + 1; j < n; ++j) {
      const Interval& b = intervals[static_cast<std::size_t>(j)];
      const Interval& first = a.start_s <= b.start_s ? a : b;
      const Interval& second = a.start_s <= b.start_s ? b : a;
      const double gap = second.start_s - (first.start_s + first.duration_s);
      const double cb = b.start_s + 0.5 * b.duration_s;
      double c = K2 * (first.start_s + 0.5 * first.duration_s) + R2 * ca * cb;
      if (Q2 > 0.0 && touching(gap, std::max(Ta, b.duration_s))) {
        c -= Q2 / (Ta * b.duration_s);
      }
      C(i, j) = c;
      C(j, i) = c;
    }
  }
  // Gauss-Markov components: for dwells p < q in time order the covariance is
  // s^2 f_p f_q e^{-(start_q - end_p)/tau} with f = (tau/T)(1 - e^{-T/tau}); the gap factor of
  // q is that of q-1 times e^{-(start_q - start_{q-1})/tau}, so a row costs products, not
  // exponentials (3 n exponentials per component instead of n^2 / 2).
  std::vector<double> f(order.size()), step(order.size());
  for (const auto& g : gm) {
    if (g.sigma == 0.0) continue;
    const double s2 = g.sigma * g.sigma;
    for (std::size_t k = 0; k < order.size(); ++k) {
      const Interval& iv = intervals[order[k]];
      f[k] = one_minus_exp_over_x(iv.duration_s / g.tau_s);
      step[k] = k > 0 ? std::exp(-(iv.start_s - intervals[order[k - 1]].start_s) / g.tau_s) : 0.0;
      const auto d = static_cast<Eigen::Index>(order[k]);
      C(d, d) += s2 * gm_variance_factor(iv.duration_s / g.tau_s);
    }
    for (std::size_t p = 0; p < order.size(); ++p) {
      const Interval& first = intervals[order[p]];
      double decay = 0.0;
      for (std::size_t q = p + 1; q < order.size(); ++q) {
        if (q == p + 1) {
          const double gap =
              std::max(0.0, intervals[order[q]].start_s - (first.start_s + first.duration_s));
          decay = std::exp(-gap / g.tau_s);
        } else {
          decay *= step[q];
        }
        if (decay < 1e-300) break;  // every later dwell is further away
        const double c = s2 * f[p] * f[q] * decay;
        const auto u = static_cast<Eigen::Index>(order[p]), v = static_cast<Eigen::Index>(order[q]);
        C(u, v) += c;
        C(v, u) += c;
      }
    }
  }
  return C;
}

}  // namespace fogcal::noise

namespace fogcal::noise {

double bias_wander_variance(const NoiseTerms& terms, const std::vector<Interval>& intervals,
                            const std::vector<double>& weights, double horizon_s,
                            const FlickerBand& band) {
  if (weights.size() != intervals.size() || intervals.empty()) {
    throw_option_error("weights", "one weight per interval is needed");
  }
  require_in_range("horizon_s", horizon_s, 1e-3, 1e12);
  double end = 0.0;
  for (const Interval& iv : intervals) end = std::max(end, iv.start_s + iv.duration_s);
  std::vector<Interval> all = intervals;
  all.push_back({end, horizon_s});
  const Eigen::MatrixXd C = dwell_mean_covariance(terms, all, band);
  Eigen::VectorXd v(static_cast<Eigen::Index>(all.size()));
  for (std::size_t k = 0; k < weights.size(); ++k) v[static_cast<Eigen::Index>(k)] = -weights[k];
  v[v.size() - 1] = 1.0;
  return std::max(0.0, v.dot(C * v));
}

}  // namespace fogcal::noise
