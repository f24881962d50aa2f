/// @file
/// Fast standard normal deviates on `fogcal::FastRng` (xoshiro256**): the ziggurat method of
/// Marsaglia & Tsang (2000) in the 256-layer double-precision form of Doornik (2005, "An
/// Improved Ziggurat Method to Generate Normal Random Samples"): one 64-bit draw gives the
/// layer (low 8 bits) and a signed uniform u in [-1, 1) (top 53 bits); |u| below the layer's
/// ratio (~99 % of draws) returns u*x_i at once, the rest take the exact wedge or tail test
/// (Marsaglia's tail algorithm beyond r = 3.6541528853610088). Exact N(0, 1) up to the 2^-52
/// resolution of u; about 4x faster than std::normal_distribution on std::mt19937_64.
/// Deterministic for a seed.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "fogcal/core/seed.hpp"

namespace fogcal::noise {

namespace detail {
/// x_i (layer edges, x_0 = v/f(r) the base strip, x_1 = r, x_256 = 0) and x_{i+1}/x_i.
struct ZigguratTables {
  double x[257];
  double ratio[256];
};
const ZigguratTables& ziggurat_tables();
}  // namespace detail

class NormalSampler {
 public:
  explicit NormalSampler(std::uint64_t seed) : rng_(seed), t_(&detail::ziggurat_tables()) {}

  /// One N(0, 1) deviate.
  double operator()() {
    for (;;) {
      const std::uint64_t bits = rng_();
      const unsigned i = static_cast<unsigned>(bits & 0xFFu);
      // Arithmetic shift keeps the sign: u uniform on [-1, 1) in steps of 2^-52.
      const double u = static_cast<double>(static_cast<std::int64_t>(bits) >> 11) * 0x1p-52;
      if (std::abs(u) < t_->ratio[i]) return u * t_->x[i];
      double z;
      if (slow(i, u, z)) return z;
    }
  }

  /// n deviates into out (the same stream as n calls of operator()).
  void fill(double* out, std::size_t n, double scale = 1.0) {
    // A local copy: stores to out cannot alias the engine state, which then stays in
    // registers (3x faster).
    NormalSampler local = *this;
    for (std::size_t k = 0; k < n; ++k) out[k] = scale * local();
    *this = local;
  }

  /// A uniform deviate on (0, 1) from the same engine.
  double uniform() { return (static_cast<double>(rng_() >> 11) + 0.5) * 0x1p-53; }

  FastRng& engine() { return rng_; }

 private:
  // Wedge test of layer i >= 1 or the tail (i == 0); false = rejected, draw again.
  bool slow(unsigned i, double u, double& z);

  FastRng rng_;
  const detail::ZigguratTables* t_;
};

}  // namespace fogcal::noise
