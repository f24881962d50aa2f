/// @file
/// The IMU noise model file (`--noise N.json`, written by `fogcal allan`): datasheet units on
/// disk, NoiseTerms (noise_terms.hpp) in memory, converted by noise_units.hpp.
///
///     {"gyro":  {"gx": {...}, "gy": {...}, "gz": {...}},
///      "accel": {"ax": {...}, "ay": {...}, "az": {...}},              (optional)
///      "flicker": {"tau_min_s": 1, "tau_max_s": 1e6, "per_decade": 2}} (optional)
///
/// Gyro axis keys (u = deg/h): arw_deg_rth [deg/sqrt(h)], bias_instability_dph [deg/h],
/// rrw_dph_rth [(deg/h)/sqrt(h)], quantisation_arcsec [arcsec], rate_ramp_dph_per_h
/// [(deg/h)/h]; accelerometer axis keys (u = m/s^2): vrw_ug_rthz [ug/sqrt(Hz)],
/// bias_instability_ug [ug], rrw_ug_rts [ug/sqrt(s)], quantisation_ug_s [ug*s],
/// rate_ramp_ug_per_s [ug/s]. Both also take the legacy single Gauss-Markov bias,
/// gauss_markov_dph / gauss_markov_ug (sigma) with gauss_markov_tau_s. Absent keys are 0.
/// Instead of the three axis objects a sensor object may give the keys once for all axes:
/// {"gyro": {"arw_deg_rth": 0.0005, "bias_instability_dph": 0.005}}.
/// The report of `fogcal allan --json` is a model file too: an object with a `noise_model`
/// member is read from that member (in the form above), its other members ignored; an Allan
/// report without one (gyro in output units, or not all gyro axes analysed) is refused with
/// the report's `noise_model_note`.
/// Errors (InputError, "file: ..."): unknown keys (named with their path), a sensor object
/// mixing both forms or missing an axis, values that are not numbers, negative or not finite
/// (named "gyro.gx.arw_deg_rth").
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string_view>

#include <nlohmann/json_fwd.hpp>

#include "fogcal/noise/flicker.hpp"
#include "fogcal/noise/noise_terms.hpp"

namespace fogcal::noise {

struct ImuNoiseModel {
  std::array<NoiseTerms, 3> gyro;                  ///< x, y, z; u = deg/h
  std::optional<std::array<NoiseTerms, 3>> accel;  ///< x, y, z; u = m/s^2
  FlickerBand flicker;
};

/// Parses a model; `source` names the file in errors.
ImuNoiseModel noise_model_from_json(const nlohmann::json& j, std::string_view source);
/// Reads and parses a file (InputError naming it).
ImuNoiseModel read_noise_model(const std::filesystem::path& path);
/// The per-axis form with unit-suffixed keys (every key written, zeros included).
nlohmann::json to_json(const ImuNoiseModel& model);
/// Writes to_json atomically through fogcal::write_text_file (InputError if it exists and
/// !force).
void write_noise_model(const std::filesystem::path& path, const ImuNoiseModel& model, bool force);

/// The paper's Table 4 gyro: ARW 0.0005 deg/sqrt(h) and bias instability 0.005 deg/h on every
/// axis; no accelerometer model.
ImuNoiseModel paper_gyro_noise();

}  // namespace fogcal::noise
