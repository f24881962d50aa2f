#include "fogcal/noise/noise_generator.hpp"

#include <algorithm>
#include <cmath>

#include "fogcal/core/error.hpp"
#include "fogcal/core/seed.hpp"

namespace fogcal::noise {

namespace {

constexpr std::size_t kChunk = 2048;
// Stream indices of derive_seed(seed, .).
constexpr std::uint64_t kWhiteStream = 0, kWalkStream = 1, kRampStream = 2, kLegacyGmStream = 3,
                        kFlickerStream0 = 16;

}  // namespace

NoiseGenerator::NoiseGenerator(const NoiseTerms& terms, double dt_s, std::uint64_t seed,
                               const FlickerBand& band)
    : dt_s_(dt_s),
      white_(derive_seed(seed, kWhiteStream)),
      walk_normal_(derive_seed(seed, kWalkStream)) {
  terms.validate("noise");
  require_positive("dt_s", dt_s);
  band.validate("flicker");
  double white_var = terms.white * terms.white / dt_s;
  if (terms.random_walk > 0.0) {
    walk_step_ = terms.random_walk * std::sqrt(dt_s);
    // Brownian-bridge part of the interval mean: variance K^2 dt / 12, white.
    white_var += terms.random_walk * terms.random_walk * dt_s / 12.0;
  }
  if (terms.ramp > 0.0) {
    const bool negative = (splitmix64(derive_seed(seed, kRampStream)) >> 63) != 0;
    ramp_slope_ = negative ? -terms.ramp : terms.ramp;
  }
  std::vector<std::pair<GaussMarkovComponent, std::uint64_t>> gm;
  const auto flicker = flicker_components(terms.flicker, band);
  for (std::size_t i = 0; i < flicker.size(); ++i) gm.push_back({flicker[i], kFlickerStream0 + i});
  if (terms.gauss_markov.sigma > 0.0) {
    gm.push_back({{terms.gauss_markov.sigma, terms.gauss_markov.tau_s}, kLegacyGmStream});
  }
  for (const auto& [c, stream] : gm) {
    NormalSampler normal(derive_seed(seed, stream));
    const double s = c.sigma;
    // Capped at 2^30 samples per step (positions stay in int for the vectorised loop).
    const auto steps = static_cast<std::int64_t>(
        std::min(std::floor(c.tau_s / (kStepsPerTau * dt_s)), 1073741824.0));
    if (steps <= 1) {
      // Exact interval mean over one sample, x = dt/tau, phi = e^{-x}:
      //   ybar = beta x_k + w2,  x_{k+1} = phi x_k + w1,
      //   Var w1 = s^2 (1 - phi^2), Cov(w1, w2) = s^2 (1 - phi)^2 / x,
      //   Var w2 = (2 s^2 / x^2) [x - 2 (1 - phi) + (1 - phi^2)/2].
      const double x = dt_s / c.tau_s;
      const double one_phi = -std::expm1(-x);
      const double one_phi2 = -std::expm1(-2.0 * x);
      const double var_w1 = s * s * one_phi2;
      const double cov = s * s * one_phi * one_phi / x;
      const double var_w2 = 2.0 * s * s / (x * x) * (x - 2.0 * one_phi + 0.5 * one_phi2);
      FastGm f{0.0, 1.0 - one_phi, std::sqrt(var_w1), one_phi / x, cov / std::sqrt(var_w1), normal};
      white_var += std::max(0.0, var_w2 - cov * cov / var_w1);
      f.x = s * f.normal();  // stationary start
      fast_.push_back(f);
    } else {
      const double h = static_cast<double>(steps) * dt_s;
      const double phi = std::exp(-h / c.tau_s);
      SlowGm g{0.0,
               0.0,
               phi,
               s * std::sqrt(-std::expm1(-2.0 * h / c.tau_s)),
               1.0 / static_cast<double>(steps),
               steps,
               0,
               normal};
      g.prev = s * g.normal();
      g.next = g.phi * g.prev + g.innovation * g.normal();
      slow_.push_back(g);
    }
  }
  white_std_ = std::sqrt(white_var);
  buffer_.reserve(kChunk);
}

void NoiseGenerator::refill() {
  buffer_.resize(kChunk);
  generate_chunk(buffer_.data(), kChunk);
  pos_ = 0;
}

void NoiseGenerator::fill(double* out, std::size_t n) {
  // Samples already in the buffer come first, so next() and fill() share one sequence.
  const std::size_t have = std::min(n, buffer_.size() - pos_);
  std::copy_n(buffer_.data() + pos_, have, out);
  pos_ += have;
  out += have;
  n -= have;
  while (n > 0) {
    const std::size_t len = std::min(n, kChunk);
    generate_chunk(out, len);
    out += len;
    n -= len;
  }
}

std::vector<double> NoiseGenerator::generate(std::size_t n) {
  std::vector<double> out(n);
  fill(out.data(), n);
  return out;
}

void NoiseGenerator::generate_chunk(double* out, std::size_t len) {
  if (white_std_ > 0.0) {
    white_.fill(out, len, white_std_);
  } else {
    std::fill_n(out, len, 0.0);
  }
  // Each loop works on local copies of its state and sampler: stores to out cannot alias
  // them, so they stay in registers.
  if (walk_step_ > 0.0) {
    // Interval mean W_k + step z/2 (+ the bridge, in the white term); W_{k+1} = W_k + step z.
    const double step = walk_step_, half = 0.5 * walk_step_;
    double w = walk_;
    NormalSampler normal = walk_normal_;
    for (std::size_t j = 0; j < len; ++j) {
      const double z = normal();
      out[j] += w + half * z;
      w += step * z;
    }
    walk_ = w;
    walk_normal_ = normal;
  }
  if (ramp_slope_ != 0.0) {
    // Interval mean of R t: R at the interval's centre (from the absolute index, so that the
    // value does not depend on the chunking).
    for (std::size_t j = 0; j < len; ++j) {
      const auto k = static_cast<std::int64_t>(index_ + j);
      out[j] += ramp_slope_ * ((static_cast<double>(k) + 0.5) * dt_s_);
    }
  }
  for (FastGm& f : fast_) {
    const double phi = f.phi, innovation = f.innovation, beta = f.beta, gamma = f.gamma;
    double x = f.x;
    NormalSampler normal = f.normal;
    for (std::size_t j = 0; j < len; ++j) {
      const double z = normal();
      out[j] += beta * x + gamma * z;
      x = phi * x + innovation * z;
    }
    f.x = x;
    f.normal = normal;
  }
  for (SlowGm& g : slow_) {
    std::size_t j = 0;
    while (j < len) {
      const auto count = static_cast<int>(
          std::min<std::int64_t>(static_cast<std::int64_t>(len - j), g.steps - g.pos));
      // Linear interpolation from prev (at the step's start) to next, at interval midpoints,
      // from the position inside the step (independent of the chunking).
      const double slope = (g.next - g.prev) * g.inv_steps;
      const double prev = g.prev;
      const int pos = static_cast<int>(g.pos);
      double* o = out + j;
      for (int q = 0; q < count; ++q) {
        o[q] += prev + slope * (static_cast<double>(pos + q) + 0.5);
      }
      j += static_cast<std::size_t>(count);
      g.pos += count;
      if (g.pos == g.steps) {
        g.pos = 0;
        g.prev = g.next;
        g.next = g.phi * g.next + g.innovation * g.normal();
      }
    }
  }
  index_ += len;
}

}  // namespace fogcal::noise
