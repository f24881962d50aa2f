/// @file
/// Sample quantiles, by linear interpolation between order statistics (Hyndman & Fan type 7,
/// the default of R and NumPy): q(p) = x_(h) + (h - floor h)(x_(floor h + 1) - x_(h)),
/// h = p (n - 1) on the sorted sample, 0-based.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

namespace fogcal {

/// The p-quantile (p in 0..1, clamped) of a sorted sample; 0 for an empty one.
inline double sorted_quantile(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) return 0.0;
  const double h = std::clamp(p, 0.0, 1.0) * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

/// The p-quantile of any sample.
inline double quantile(std::vector<double> values, double p) {
  std::sort(values.begin(), values.end());
  return sorted_quantile(values, p);
}

}  // namespace fogcal
