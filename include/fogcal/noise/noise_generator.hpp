/// @file
/// Time-domain noise of one sensor axis: the rate noise of NoiseTerms (noise_terms.hpp) as a
/// uniformly sampled series, sample k being the *mean* rate noise over [k dt, (k+1) dt] (what
/// an integrating sensor reports), t = 0 at construction. Terms:
///
/// * white N: N/sqrt(dt) z_k (the interval mean of white noise of density N^2).
/// * rate random walk K: x = K W(t), W(0) = 0; the exact interval mean is
///   W_k + sqrt(dt)(z_k/2 + b_k) with b_k the Brownian-bridge mean, variance dt/12, which is
///   independent of everything else and so merged into the white term.
/// * ramp R: R s t with a seeded random sign s = +-1 (mean 0, second moment R^2 t^2: the random
///   slope of dwell_covariance.hpp; the Allan variance R^2 tau^2/2 is exact for either sign).
/// * flicker B: the Gauss-Markov sum of flicker.hpp, plus the optional single GM bias. Each GM
///   component (sigma, tau) is advanced with the exact discretisation
///   x(t+h) = e^{-h/tau} x(t) + sigma sqrt(1 - e^{-2h/tau}) z, started stationary:
///   - fast components (tau < 2 * 50 dt) every sample, with the exact interval mean
///     ybar_k = x_k (1 - phi)/(dt/tau) + w2_k, (x_{k+1}, w2_k) jointly Gaussian given x_k; the
///     part of w2 not explained by the innovation of x is white and merged into the white term;
///   - slow components (multi-rate) every n = floor(tau / (50 dt)) >= 2 samples, i.e. with
///     h = n dt <= tau/50, linearly interpolated in between; sample k gets the interpolant's
///     mean over its interval (its value at the midpoint). The interpolation only loses the
///     component's own Allan variance at cluster times below h, where that component
///     contributes < 2 % of its share (tested: the flicker floor stays within a few %).
/// * quantisation Q is NOT generated: the simulators quantise their outputs themselves.
///
/// Each term draws from its own NormalSampler stream (seeded by derive_seed(seed, term)), so
/// next() and fill() in any chunking give identical samples: deterministic for a seed. Cost:
/// about one normal deviate per sample per white/random-walk/fast-GM term and one add per slow
/// component (~20 ns per sample for white + flicker with the default band at 100 Hz, i.e.
/// ~0.5 s for a 24 h, 3-axis log; bench/noise_bench.cpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "fogcal/noise/flicker.hpp"
#include "fogcal/noise/noise_terms.hpp"
#include "fogcal/noise/normal_sampler.hpp"

namespace fogcal::noise {

class NoiseGenerator {
 public:
  /// Slow GM components are stepped at h <= tau / kStepsPerTau.
  static constexpr int kStepsPerTau = 50;

  /// Validates terms ("noise"), dt_s ("dt_s" > 0) and the band ("flicker").
  NoiseGenerator(const NoiseTerms& terms, double dt_s, std::uint64_t seed,
                 const FlickerBand& band = {});

  /// The rate noise of the next sample interval, u.
  double next() {
    if (pos_ == buffer_.size()) refill();
    return buffer_[pos_++];
  }
  /// The next n samples into out (identical to n calls of next()).
  void fill(double* out, std::size_t n);
  /// The next n samples.
  std::vector<double> generate(std::size_t n);

  double dt_s() const { return dt_s_; }
  /// Number of GM components stepped every sample / multi-rate (for tests and benchmarks).
  std::size_t fast_components() const { return fast_.size(); }
  std::size_t slow_components() const { return slow_.size(); }

 private:
  struct FastGm {
    double x, phi, innovation, beta, gamma;
    NormalSampler normal;
  };
  struct SlowGm {
    double prev, next, phi, innovation, inv_steps;
    std::int64_t steps, pos;  // samples per step, position inside the current step
    NormalSampler normal;
  };
  void refill();
  void generate_chunk(double* out, std::size_t len);

  double dt_s_;
  double white_std_ = 0.0;
  NormalSampler white_;
  double walk_ = 0.0, walk_step_ = 0.0;
  NormalSampler walk_normal_;
  double ramp_slope_ = 0.0;
  std::vector<FastGm> fast_;
  std::vector<SlowGm> slow_;
  std::uint64_t index_ = 0;  // samples generated (into the buffer or out)
  std::vector<double> buffer_;
  std::size_t pos_ = 0;
};

}  // namespace fogcal::noise
