/// @file
/// The swarms' random numbers. The engine is xoshiro256** (FastRng, core/seed.hpp), seeded from
/// the options' seed: std::mt19937_64's state regeneration was ~40 % of NAFSA's own cost per
/// evaluation. The draws below are the optimisers' main cost per evaluation (one per dimension
/// per candidate), so: no division (multiply by a power of two), and vector draws take two
/// 32-bit uniforms from each 64-bit engine output. Deterministic for a given engine state.
#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "fogcal/core/seed.hpp"

namespace fogcal::optim::detail {

/// The swarms' engine.
using SwarmRng = FastRng;

/// U[0, 1) with 53 random bits.
inline double uniform01(SwarmRng& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

/// U[lo, hi).
inline double uniform(SwarmRng& rng, double lo, double hi) {
  return lo + (hi - lo) * uniform01(rng);
}

/// out_k = U[0, 1) with 32 random bits each, two per engine call.
inline void fill_uniform01(SwarmRng& rng, Eigen::VectorXd& out) {
  const Eigen::Index n = out.size();
  Eigen::Index k = 0;
  for (; k + 1 < n; k += 2) {
    const std::uint64_t r = rng();
    out[k] = static_cast<double>(r & 0xFFFFFFFFULL) * 0x1.0p-32;
    out[k + 1] = static_cast<double>(r >> 32) * 0x1.0p-32;
  }
  if (k < n) out[k] = static_cast<double>(rng() >> 32) * 0x1.0p-32;
}

/// out_k = U[-1, 1) with 32 random bits each, two per engine call.
inline void fill_uniform_pm1(SwarmRng& rng, Eigen::VectorXd& out) {
  fill_uniform01(rng, out);
  out.array() = 2.0 * out.array() - 1.0;
}

}  // namespace fogcal::optim::detail
