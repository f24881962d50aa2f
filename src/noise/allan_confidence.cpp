#include "fogcal/noise/allan_confidence.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace fogcal::noise {

namespace {

// Lower series of P(a, x), x < a + 1 (Numerical Recipes 6.2.5).
double gamma_series(double a, double x) {
  double sum = 1.0 / a, term = sum, ap = a;
  for (int i = 0; i < 100000; ++i) {
    ap += 1.0;
    term *= x / ap;
    sum += term;
    if (std::abs(term) < std::abs(sum) * 1e-16) break;
  }
  return sum * std::exp(-x + a * std::log(x) - std::lgamma(a));
}

// Continued fraction of Q(a, x) = 1 - P(a, x), x >= a + 1, modified Lentz (NR 6.2.7).
double gamma_continued_fraction(double a, double x) {
  constexpr double tiny = 1e-300;
  double b = x + 1.0 - a, c = 1.0 / tiny, d = 1.0 / b, h = d;
  for (int i = 1; i < 100000; ++i) {
    const double an = -i * (i - a);
    b += 2.0;
    d = an * d + b;
    if (std::abs(d) < tiny) d = tiny;
    c = b + an / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double del = d * c;
    h *= del;
    if (std::abs(del - 1.0) < 1e-16) break;
  }
  return std::exp(-x + a * std::log(x) - std::lgamma(a)) * h;
}

double wilson_hilferty(double q, double nu) {
  // x = nu (1 - 2/(9 nu) + z sqrt(2/(9 nu)))^3 with z the normal q-quantile.
  // Normal quantile by Acklam's rational approximation refined by one Halley step.
  static constexpr double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,
                                 -2.759285104469687e+02, 1.383577518672690e+02,
                                 -3.066479806614716e+01, 2.506628277459239e+00};
  static constexpr double b[] = {-5.447609879822406e+01, 1.615858368580409e+02,
                                 -1.556989798598866e+02, 6.680131188771972e+01,
                                 -1.328068155288572e+01};
  static constexpr double c[] = {-7.784894002430293e-03, -3.223964580411365e-01,
                                 -2.400758277161838e+00, -2.549732539343734e+00,
                                 4.374664141464968e+00,  2.938163982698783e+00};
  static constexpr double d[] = {7.784695709041462e-03, 3.224671290700398e-01,
                                 2.445134137142996e+00, 3.754408661907416e+00};
  double z;
  if (q < 0.02425) {
    const double t = std::sqrt(-2.0 * std::log(q));
    z = (((((c[0] * t + c[1]) * t + c[2]) * t + c[3]) * t + c[4]) * t + c[5]) /
        ((((d[0] * t + d[1]) * t + d[2]) * t + d[3]) * t + 1.0);
  } else if (q > 1.0 - 0.02425) {
    const double t = std::sqrt(-2.0 * std::log(1.0 - q));
    z = -(((((c[0] * t + c[1]) * t + c[2]) * t + c[3]) * t + c[4]) * t + c[5]) /
        ((((d[0] * t + d[1]) * t + d[2]) * t + d[3]) * t + 1.0);
  } else {
    const double t = q - 0.5, r = t * t;
    z = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * t /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0);
  }
  const double e = 0.5 * std::erfc(-z / std::sqrt(2.0)) - q;
  const double u = e * std::sqrt(2.0 * std::numbers::pi) * std::exp(0.5 * z * z);
  z -= u / (1.0 + 0.5 * z * u);
  const double k = 2.0 / (9.0 * nu);
  const double base = 1.0 - k + z * std::sqrt(k);
  return nu * std::max(base, 0.0) * std::max(base, 0.0) * std::max(base, 0.0);
}

}  // namespace

int noise_alpha_from_slope(double s) {
  if (s < -0.75) return 2;
  if (s < -0.25) return 0;
  if (s < 0.25) return -1;
  return -2;
}

double edf_overlapping_allan(double N, double m, int alpha) {
  switch (alpha) {
    case 2:
      return (N + 1.0) * (N - 2.0 * m) / (2.0 * (N - m));
    case 1: {
      const double a = (N - 1.0) / (2.0 * m), b = (2.0 * m + 1.0) * (N - 1.0) / 4.0;
      if (a <= 1.0 || b <= 1.0) return 1.0;
      return std::exp(std::sqrt(std::log(a) * std::log(b)));
    }
    case 0:
      return (3.0 * (N - 1.0) / (2.0 * m) - 2.0 * (N - 2.0) / N) * 4.0 * m * m /
             (4.0 * m * m + 5.0);
    case -1:
      if (m == 1.0) return 2.0 * (N - 2.0) * (N - 2.0) / (2.3 * N - 4.9);
      return 5.0 * N * N / (4.0 * m * (N + 3.0 * m));
    default:
      return (N - 2.0) / (m * (N - 3.0) * (N - 3.0)) *
             ((N - 1.0) * (N - 1.0) - 3.0 * m * (N - 1.0) + 4.0 * m * m);
  }
}

double edf_total_variance(double N, double m, int alpha) {
  switch (alpha) {
    case 0:
      return 1.50 * N / m;
    case -1:
      return 1.17 * N / m - 0.22;
    case -2:
      return 0.93 * N / m - 0.36;
    default:
      return edf_overlapping_allan(N, m, alpha);
  }
}

double regularized_gamma_p(double a, double x) {
  if (x <= 0.0) return 0.0;
  if (x < a + 1.0) return std::min(1.0, gamma_series(a, x));
  return std::max(0.0, 1.0 - gamma_continued_fraction(a, x));
}

double chi_square_quantile(double q, double nu) {
  if (!(q > 0.0 && q < 1.0) || !(nu > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  double x = wilson_hilferty(q, nu);
  if (nu > 1e5) return x;
  const double a = 0.5 * nu;
  // Bracket [lo, hi] with P(lo) < q < P(hi), then Newton steps kept inside the bracket.
  double lo = 0.0, hi = std::max(2.0 * nu, 10.0);
  while (regularized_gamma_p(a, 0.5 * hi) < q) hi *= 2.0;
  if (!(x > lo && x < hi)) x = 0.5 * (lo + hi);
  for (int it = 0; it < 200; ++it) {
    const double f = regularized_gamma_p(a, 0.5 * x) - q;
    if (f < 0.0)
      lo = x;
    else
      hi = x;
    // chi-square density at x
    const double pdf = std::exp((a - 1.0) * std::log(0.5 * x) - 0.5 * x - std::lgamma(a)) * 0.5;
    double next = pdf > 0.0 ? x - f / pdf : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - x) <= 1e-14 * x || hi - lo <= 1e-15 * hi) return next;
    x = next;
  }
  return x;
}

std::pair<double, double> chi_square_interval(double deviation, double edf, double level) {
  const double var = deviation * deviation;
  const double hi_q = chi_square_quantile(0.5 * (1.0 + level), edf);
  const double lo_q = chi_square_quantile(0.5 * (1.0 - level), edf);
  return {std::sqrt(edf * var / hi_q), std::sqrt(edf * var / lo_q)};
}

}  // namespace fogcal::noise
