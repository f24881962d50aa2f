// Shared helpers of the calib tests.
#pragma once

#include <cstdlib>
#include <string>

#include "../test_env.hpp"
#include "fogcal/model/coefficients.hpp"
#include "fogcal/sim/static_simulator.hpp"

namespace fogcal::testing {

/// True under ASan/UBSan builds (FOGCAL_SANITIZED=1): shrink run counts.

/// Noise-free 24-position data of the paper's preset.
inline StaticPositions noise_free_positions(
    const Coefficients& truth = Coefficients::paper_preset(),
    std::vector<Attitude> attitudes = {}) {
  StaticSimOptions o;
  o.truth = truth;
  o.noise = GyroNoiseOptions::none();
  o.attitudes = std::move(attitudes);
  return simulate_static(o).positions;
}

/// A truth that differs from the paper preset by realistic drifts (tens of ppm, 1e-3 deg/h,
/// 1e-5 rad), used as the truth while the paper preset is the starting point.
inline Coefficients drifted_truth() {
  Coefficients c = Coefficients::paper_preset();
  c[Kgx] *= 1.0 + 30e-6;
  c[Kgy] *= 1.0 - 20e-6;
  c[Kgz] *= 1.0 + 10e-6;
  c[wxo] += 0.002;
  c[wyo] -= 0.001;
  c[wzo] += 0.0015;
  c[Egxy] += 2e-5;
  c[Egyx] += 1e-5;
  c[Egxz] -= 1e-5;
  c[Egzx] += 2e-5;
  c[Egyz] += 1.5e-5;
  c[Egzy] -= 0.5e-5;
  return c;
}

}  // namespace fogcal::testing
