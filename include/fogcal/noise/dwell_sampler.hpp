/// @file
/// Fast Monte Carlo of dwell means: one realisation of the correlated dwell means of one axis
/// is m = L z with C = L L^T the covariance of dwell_covariance.hpp and z ~ N(0, I) — the same
/// second moments as simulating the whole record with NoiseGenerator and averaging it, at a
/// cost of O(n^2) per draw instead of O(samples). Gaussian for every term (the generator's
/// random-sign ramp is not; its second moment is the same).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "fogcal/noise/dwell_covariance.hpp"
#include "fogcal/noise/normal_sampler.hpp"

namespace fogcal::noise {

class DwellMeanSampler {
 public:
  /// `covariance` symmetric positive semi-definite (OptionError "covariance" otherwise). The
  /// factor is the Cholesky factor, or V sqrt(Lambda) of the eigen-decomposition when C is
  /// only semi-definite (e.g. ramp only), eigenvalues down to -1e-12 max|C| taken as zero.
  explicit DwellMeanSampler(const Eigen::MatrixXd& covariance);

  /// One realisation (u).
  Eigen::VectorXd draw(NormalSampler& normal) const;
  /// `count` realisations as columns, seeded.
  Eigen::MatrixXd draw(std::size_t count, std::uint64_t seed) const;

  const Eigen::MatrixXd& factor() const { return factor_; }

 private:
  Eigen::MatrixXd factor_;
};

/// `count` realisations (columns) of the dwell means of one axis for these terms and
/// intervals: DwellMeanSampler(dwell_mean_covariance(...)).draw(count, seed).
Eigen::MatrixXd draw_dwell_means(const NoiseTerms& terms, const std::vector<Interval>& intervals,
                                 std::size_t count, std::uint64_t seed,
                                 const FlickerBand& band = {});

}  // namespace fogcal::noise
