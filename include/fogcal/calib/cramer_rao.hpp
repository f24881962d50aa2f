/// @file
/// The Cramér-Rao bound of the 9 observable combinations (algorithms.md §8,
/// docs/calibration.md) under the gyro noise model of sim/gyro_noise.hpp.
///
/// With the residual covariance C (calib/residual_noise.hpp, correlated between dwells by the
/// flicker bias instability) and J = dr/dq at the truth (M x 9), the Fisher information is
/// F = J^T C^-1 J and any unbiased estimator of q has covariance >= F^-1. Bias instability
/// does not average away, so the bound for long dwells levels off instead of falling as
/// 1/sqrt(T). For the individual misalignments the bound holds only in the gauge
/// (antisymmetric parts fixed), where Egij = (s_ij + a_ij)/2 has variance var(s_ij)/4.
#pragma once

#include <array>

#include <Eigen/Core>

#include "fogcal/calib/gauge.hpp"
#include "fogcal/model/coefficients.hpp"
#include "fogcal/model/static_positions.hpp"
#include "fogcal/sim/gyro_noise.hpp"

namespace fogcal::calib {

/// The bound: F^-1 over q and the per-coefficient standard deviations in the gauge.
using CramerRaoBound = GaugeCovariance;

/// The bound at `truth` for the positions of `data` (their outputs define the body rates:
/// pass noise-free outputs, or the data themselves at an estimate). InputError when the Fisher
/// information is singular (a degenerate attitude set) or the noise model is all zero.
CramerRaoBound cramer_rao_bound(const StaticPositions& data, const Coefficients& truth,
                                const GyroNoiseOptions& noise);

}  // namespace fogcal::calib
