#include "fogcal/calib/prior.hpp"

#include <algorithm>
#include <random>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "fogcal/core/error.hpp"
#include "fogcal/core/json_file.hpp"
#include "fogcal/core/seed.hpp"
#include "fogcal/geo/units.hpp"

namespace fogcal::calib {

namespace {

// Paper Table 1: initial Visual per dimension (50 fish, 60 iterations).
constexpr std::array<double, 3> kPaperK = {5.0, 2.0, 0.1};            // bit*h/deg, for K ~ 645
constexpr std::array<double, 3> kPaperBias = {0.005, 0.002, 0.0001};  // deg/h
constexpr std::array<double, 6> kPaperE = {5e-4, 2e-4, 1e-5, 5e-6, 2e-6, 1e-6};  // rad

}  // namespace

void Prior::validate() const {
  require_in_range("prior.scale_factor_ppm", scale_factor_ppm, 1e-3, 1e6);
  require_in_range("prior.bias_dph", bias_dph, 1e-9, 1e6);
  require_in_range("prior.misalignment_arcsec", misalignment_arcsec, 1e-6, 1e6);
}

Prior prior_from_json(const nlohmann::json& j, std::string_view source) {
  if (!j.is_object()) throw_input_error(source, 0, "a prior must be a JSON object");
  Prior p;
  for (auto it = j.begin(); it != j.end(); ++it) {
    double* target = nullptr;
    if (it.key() == "scale_factor_ppm") target = &p.scale_factor_ppm;
    if (it.key() == "bias_dph") target = &p.bias_dph;
    if (it.key() == "misalignment_arcsec") target = &p.misalignment_arcsec;
    if (target == nullptr) {
      throw_input_error(source, 0,
                        fmt::format("unknown key '{}' (known: scale_factor_ppm, bias_dph, "
                                    "misalignment_arcsec)",
                                    it.key()));
    }
    if (!it->is_number())
      throw_input_error(source, 0, fmt::format("'{}' must be a number", it.key()));
    *target = it->get<double>();
  }
  try {
    p.validate();
  } catch (const OptionError& e) {
    throw_input_error(source, 0, e.what());
  }
  return p;
}

Prior read_prior(const std::filesystem::path& path) {
  return with_json_errors(path.string(),
                          [&] { return prior_from_json(read_json_file(path), path.string()); });
}

std::array<double, kNumCoefficients> box_half_widths(const Coefficients& preset, BoxKind box,
                                                     const Prior& prior) {
  std::array<double, kNumCoefficients> h{};
  const Coefficients paper = Coefficients::paper_preset();
  for (int i = 0; i < 3; ++i) {
    const auto k = static_cast<std::size_t>(Kgx + i);
    h[k] = box == BoxKind::paper
               ? kPaperK[static_cast<std::size_t>(i)] * (preset[Kgx + i] / paper[Kgx + i])
               : 1e-6 * prior.scale_factor_ppm * preset[Kgx + i];
    h[static_cast<std::size_t>(wxo + i)] =
        box == BoxKind::paper ? kPaperBias[static_cast<std::size_t>(i)] : prior.bias_dph;
  }
  for (int i = 0; i < 6; ++i) {
    h[static_cast<std::size_t>(Egxy + i)] = box == BoxKind::paper
                                                ? kPaperE[static_cast<std::size_t>(i)]
                                                : prior.misalignment_arcsec * units::kArcsec;
  }
  return h;
}

Coefficients draw_truth(const Coefficients& preset, const Prior& prior, std::uint64_t seed) {
  prior.validate();
  const auto h = box_half_widths(preset, BoxKind::prior, prior);
  Rng rng(seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  Coefficients t = preset;
  for (int i = 0; i < kNumCoefficients; ++i) {
    const double z = std::clamp(n01(rng), -3.0, 3.0);
    t[i] += h[static_cast<std::size_t>(i)] / 3.0 * z;
  }
  return t;
}

}  // namespace fogcal::calib
