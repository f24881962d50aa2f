// The goodness-of-fit checks that `recalibrate` and `calibrate` share: a reduced chi^2 far from 1
// says the noise model does not describe the scatter of the data, so the standard deviations
// and the bound are off by about sqrt(reduced chi^2). Far above 1 is a fault (a warning, exit 3
// under --strict): the data scatter more than the model allows. Far below 1 is only advice: the
// noise model is pessimistic and the figures are conservative (noise-free data give ~0).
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

/// The warning for a fit whose reduced chi^2 is above kReducedChi2High, nothing otherwise;
/// `advice` says how to give the sensor's noise.
inline std::optional<std::string> poor_fit_warning(double reduced_chi2, std::string_view advice) {
  if (!(reduced_chi2 > kReducedChi2High)) return std::nullopt;
  return fmt::format(
      "poor fit: reduced chi2 = {:.3g} (expected ~1): the data scatter {:.2g} x more than the "
      "noise model allows, so the standard deviations and bounds are too small by about that "
      "factor. Likely causes: the unit moved or settled during dwells (see the per-dwell "
      "residuals), the noise model is optimistic ({}), a term the model lacks (temperature), or "
      "the log is not a multi-position calibration experiment",
      reduced_chi2, std::sqrt(reduced_chi2), advice);
}

/// The advice for a fit whose reduced chi^2 is below kReducedChi2Low (not a fault: it does
/// not fail --strict), nothing otherwise.
inline std::optional<std::string> pessimistic_noise_advice(double reduced_chi2,
                                                           std::string_view advice) {
  if (!(reduced_chi2 < kReducedChi2Low)) return std::nullopt;
  return fmt::format(
      "reduced chi2 = {:.3g} (expected ~1): the data scatter less than the noise model says, so "
      "the standard deviations and bounds are conservative by about x{:.2g} (a pessimistic noise "
      "model; {})",
      reduced_chi2, reduced_chi2 > 0.0 ? 1.0 / std::sqrt(reduced_chi2) : INFINITY, advice);
}

}  // namespace fogcal::calib::detail
