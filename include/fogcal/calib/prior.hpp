/// @file
/// What is known before the data, and the search boxes of the swarms that follow from it.
///
/// A recalibration starts from the preset (the last calibration) and the coefficients have
/// drifted since by an unknown amount. `Prior` states how far, in physical terms, as half-widths
/// around the preset: scale factors in ppm of the preset, biases in deg/h, misalignments in
/// arcsec. The swarms search the box preset +- half-width; an estimate on the edge of its box
/// is the box's answer, not the data's (calib/recalibration.hpp warns).
///
/// Defaults [choice]: navigation-grade FOG triads drift by tens of ppm, a few 0.001 deg/h and
/// a few arcsec between calibrations (navigation.md); the box is set wider, +-500 ppm,
/// +-0.05 deg/h, +-60 arcsec, so that it holds the drift with margin and also the statistical
/// scatter of an Earth-rate-norm estimate with the paper's sensor (~150 ppm, ~0.0015 deg/h,
/// 1-sigma): a box narrower than the scatter decides the answer.
///
/// The paper's Table 1 box (`BoxKind::paper`) stays available: K +-(5.0, 2.0, 0.1) bit*h/deg,
/// meant for K ~ 645 bit*h/deg and converted relative to the preset (so it means the same for any
/// output unit: 7770, 3098 and 155 ppm), w0 +-(0.005, 0.002, 0.0001) deg/h,
/// E +-(5e-4, 2e-4, 1e-5, 5e-6, 2e-6, 1e-6) rad.
///
/// Simulated studies draw their truth from the prior [choice]: preset + (half-width / 3) z with
/// z ~ N(0, 1) per coefficient, truncated to the box (the box is the prior's 3-sigma range), so
/// that the truth does not sit at the centre of the box.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string_view>

#include <nlohmann/json_fwd.hpp>

#include "fogcal/core/enum_names.hpp"
#include "fogcal/model/coefficients.hpp"

namespace fogcal::calib {

enum class BoxKind { prior, paper };
inline constexpr EnumTable<BoxKind, 2> kBoxKindNames{
    {{BoxKind::prior, "prior"}, {BoxKind::paper, "paper"}}};

struct Prior {
  double scale_factor_ppm = 500.0;    ///< half-width of K, ppm of the preset
  double bias_dph = 0.05;             ///< half-width of w0, deg/h
  double misalignment_arcsec = 60.0;  ///< half-width of each Egij, arcsec
  void validate() const;              ///< OptionError naming the field
};

/// Reads a prior file {"scale_factor_ppm": ..., "bias_dph": ..., "misalignment_arcsec": ...}
/// (absent keys keep the defaults; unknown keys are an InputError naming the file).
Prior prior_from_json(const nlohmann::json& j, std::string_view source);
Prior read_prior(const std::filesystem::path& path);

/// Half-widths of the search box per coefficient (canonical order, the coefficients' units).
std::array<double, kNumCoefficients> box_half_widths(const Coefficients& preset, BoxKind box,
                                                     const Prior& prior);

/// A truth drawn from the prior around the preset (see the file comment), seeded.
Coefficients draw_truth(const Coefficients& preset, const Prior& prior, std::uint64_t seed);

}  // namespace fogcal::calib
