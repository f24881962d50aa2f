// The goodness-of-fit check that `recalibrate` and `calibrate` share: a reduced chi^2 far from 1
// says the noise model does not describe the scatter of the data, so the standard deviations
// and the bound are off by about sqrt(reduced chi^2).
#pragma once

#include <cmath>
#include <optional>
#include <string>
#include <string_view>

#include <fmt/format.h>

namespace fogcal::calib::detail {

/// Reduced chi^2 outside this range: the noise model does not describe the scatter.
inline constexpr double kReducedChi2Low = 0.2;
inline constexpr double kReducedChi2High = 5.0;

/// The warning for a fit whose reduced chi^2 is outside [kReducedChi2Low, kReducedChi2High],
/// nothing otherwise; `advice` says how to give the sensor's noise.
inline std::optional<std::string> poor_fit_warning(double reduced_chi2, std::string_view advice) {
  if (reduced_chi2 >= kReducedChi2Low && reduced_chi2 <= kReducedChi2High) return std::nullopt;
  return fmt::format(
      "the noise model does not describe the scatter of the data: reduced chi2 = {:.3g} "
      "(expected ~1); the standard deviations and the bounds are off by about x{:.2g} ({})",
      reduced_chi2, std::sqrt(reduced_chi2), advice);
}

}  // namespace fogcal::calib::detail
