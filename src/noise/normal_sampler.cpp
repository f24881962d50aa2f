#include "fogcal/noise/normal_sampler.hpp"

namespace fogcal::noise {

namespace detail {

namespace {

// Doornik (2005) constants for 256 layers of equal area v.
constexpr double kR = 3.6541528853610088;
constexpr double kV = 0.00492867323399;

ZigguratTables make_tables() {
  ZigguratTables t{};
  double f = std::exp(-0.5 * kR * kR);
  t.x[0] = kV / f;  // width of the base strip, whose area v includes the tail
  t.x[1] = kR;
  t.x[256] = 0.0;
  for (int i = 2; i < 256; ++i) {
    // Equal areas: x_i (f(x_i) - f(x_{i-1})) = v  =>  x_i = sqrt(-2 ln(v/x_{i-1} + f(x_{i-1})))
    t.x[i] = std::sqrt(-2.0 * std::log(kV / t.x[i - 1] + f));
    f = std::exp(-0.5 * t.x[i] * t.x[i]);
  }
  for (int i = 0; i < 256; ++i) t.ratio[i] = t.x[i + 1] / t.x[i];
  return t;
}

}  // namespace

const ZigguratTables& ziggurat_tables() {
  static const ZigguratTables tables = make_tables();
  return tables;
}

}  // namespace detail

bool NormalSampler::slow(unsigned i, double u, double& z) {
  if (i == 0) {
    // Marsaglia (1964) tail beyond r: x = -ln(U1)/r, accept if -2 ln(U2) > x^2.
    double x, y;
    do {
      x = -std::log(uniform()) / detail::kR;
      y = -std::log(uniform());
    } while (y + y < x * x);
    z = u < 0.0 ? -(detail::kR + x) : detail::kR + x;
    return true;
  }
  // Wedge: accept (x, y) under the density, y uniform between f(x_i) and f(x_{i+1}),
  // all relative to f(x) to need one exponential per bound.
  const double x = u * t_->x[i];
  const double f0 = std::exp(-0.5 * (t_->x[i] * t_->x[i] - x * x));
  const double f1 = std::exp(-0.5 * (t_->x[i + 1] * t_->x[i + 1] - x * x));
  if (f1 + uniform() * (f0 - f1) < 1.0) {
    z = x;
    return true;
  }
  return false;
}

}  // namespace fogcal::noise
