/// @file
/// The `fogcal reproduce` section on issue 10: norm-only against full calibration (norm,
/// vertical and rotations) of the same simulated hand-rotated experiment (the default 24 cube
/// attitudes by 90 deg turns, the paper's gyro, a navigation-grade accelerometer), through the
/// facade of calib/imu_calibration.hpp. Self-contained: one call gives the section's content
/// (added to the report's Document by `add_to`) and the JSON object the report embeds.
#pragma once

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "fogcal/report/document.hpp"

namespace fogcal::report {

struct FullImuSection {
  std::string heading;          ///< the section's title
  std::string intro;            ///< the experiment, one paragraph
  Table table;                  ///< per coefficient: norm and full error and std
  std::string reading;          ///< what the table shows, one paragraph
  nlohmann::ordered_json json;  ///< truth, per source set estimate, error, std; the scenario
  double wall_s = 0.0;

  /// Appends the section (heading, paragraphs, table) to `doc`.
  void add_to(Document& doc) const;
};

/// Simulates the experiment (dwell means drawn from their exact joint distribution and the
/// turns' samples: seconds, not minutes; `quick`: 120 s dwells instead of 300 s) with `seed` and
/// calibrates it twice.
FullImuSection full_imu_section(std::uint64_t seed, bool quick);

}  // namespace fogcal::report
