// Option binding for the whole-IMU commands (calibrate, simulate static --rotations): the
// accelerometer noise flags (one set of defaults: AccelNoiseOptions); the input flags are in
// input_flags.hpp.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "fogcal/io/imu_samples.hpp"
#include "fogcal/sim/accel_noise.hpp"
#include "fogcal/sim/rotation_simulator.hpp"
#include "fogcal/sim/static_simulator.hpp"

namespace fogcal::cli {

/// --vrw and --accel-bias-instability; with a --noise model file, its accelerometer part.
struct AccelNoiseFlags {
  double vrw_ug_rthz = AccelNoiseOptions::kDefaultVrwUgRtHz;
  double bias_instability_ug = AccelNoiseOptions::kDefaultBiasInstabilityUg;
  void add(CLI::App& app, const std::string& what);
  /// `noise_file`: the --noise model (empty: none); OptionError when both are given.
  AccelNoiseOptions options(const CLI::App& app, const std::string& noise_file) const;
};

/// `simulate static --rotations`: a hand-rotated schedule with accelerometers. The shared
/// static flags (truth, attitudes, site, dwell, rate, seed, gyro noise) come in `base`.
struct RotationFlags {
  bool enabled = false;
  std::string accel_truth;  ///< IMU coefficients file (its accel part) or none: the default
  std::string format = "samples-csv";
  AccelNoiseFlags accel_noise;
  RotationScheduleOptions schedule;  ///< turn rates and ramps
  void add(CLI::App& app);
  /// Simulates and writes `out`; returns what was written, one line.
  std::string run(const StaticSimOptions& base, bool default_attitudes, bool no_noise,
                  const CLI::App& app, const std::string& noise_file, const std::string& out,
                  bool force) const;
};

}  // namespace fogcal::cli
