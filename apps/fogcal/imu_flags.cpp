#include "imu_flags.hpp"

#include <fmt/format.h>

#include "cli_options.hpp"
#include "fogcal/core/error.hpp"
#include "fogcal/core/output_file.hpp"
#include "fogcal/io/imu_csv.hpp"
#include "fogcal/io/samples_csv.hpp"
#include "fogcal/model/imu_coefficients.hpp"
#include "fogcal/noise/noise_model_file.hpp"

namespace fogcal::cli {

void AccelNoiseFlags::add(CLI::App& app, const std::string& what) {
  app.add_option("--vrw", vrw_ug_rthz, "Accelerometer velocity random walk, ug/sqrt(Hz), " + what)
      ->capture_default_str();
  app.add_option("--accel-bias-instability", bias_instability_ug,
                 "Accelerometer bias instability B, ug (flicker), " + what)
      ->capture_default_str();
}

AccelNoiseOptions AccelNoiseFlags::options(const CLI::App& app,
                                           const std::string& noise_file) const {
  AccelNoiseOptions n = AccelNoiseOptions::datasheet(vrw_ug_rthz, bias_instability_ug);
  if (!noise_file.empty()) {
    const noise::ImuNoiseModel model = noise::read_noise_model(noise_file);
    if (model.accel) {
      for (const char* f : {"--vrw", "--accel-bias-instability"}) {
        if (app.count(f) > 0) {
          throw_option_error(f,
                             "the --noise file has an accelerometer model: give one or the other");
        }
      }
      n = AccelNoiseOptions::from_model(model);
    }
  }
  n.validate();
  return n;
}

void RotationFlags::add(CLI::App& app) {
  app.add_flag("--rotations", enabled,
               "With --samples: a hand-rotated schedule, dwells joined by single-axis turns, with "
               "accelerometers (default: the 24 cube attitudes by 90 deg turns about body axes)");
  app.add_option("--accel-truth", accel_truth,
                 "--rotations: true accelerometer coefficients (an IMU coefficients file; default: "
                 "a navigation-grade triad with errors)")
      ->check(CLI::ExistingFile);
  app.add_option("--min-rate", schedule.min_rate_dps, "--rotations: lowest peak turn rate, deg/s")
      ->capture_default_str();
  app.add_option("--max-rate", schedule.max_rate_dps, "--rotations: highest peak turn rate, deg/s")
      ->capture_default_str();
  app.add_option("--format", format, "--rotations: samples-csv or imu-csv (for navigate)")
      ->check(CLI::IsMember({"samples-csv", "imu-csv"}))
      ->capture_default_str();
  accel_noise.add(app, "--rotations: of the simulated accelerometers");
}

std::string RotationFlags::run(const StaticSimOptions& base, bool default_attitudes, bool no_noise,
                               const CLI::App& app, const std::string& noise_file,
                               const std::string& out, bool force) const {
  RotationSimOptions o;
  o.schedule = schedule;
  if (!default_attitudes) o.schedule.attitudes = base.attitudes;
  o.schedule.site = base.site;
  o.schedule.dwell_s = base.dwell_s;
  o.schedule.rate_hz = base.rate_hz;
  o.schedule.seed = o.seed = base.seed;
  o.gyro_truth = base.truth;
  o.gyro_noise = base.noise;
  if (!accel_truth.empty()) {
    const ImuCoefficients c = read_imu_coefficients(accel_truth);
    if (!c.accel) throw_input_error(accel_truth, 0, "no accelerometer coefficients ('accel')");
    o.accel_truth = *c.accel;
  }
  o.accel_noise = no_noise ? AccelNoiseOptions::none() : accel_noise.options(app, noise_file);
  check_output_path(out, force);
  const RotationSimResult r = simulate_rotation_schedule(o);
  if (format == "imu-csv") {
    write_imu_csv(out, raw_imu_log(r), force);
  } else {
    write_samples_csv(out, r.samples, force);
  }
  return fmt::format(
      "simulated {} dwells and {} turns at {:.4f} deg N, dwell {} s, {} samples at "
      "{} Hz, seed {}\nwrote {} ({})",
      r.schedule.dwells(), r.schedule.turns.size(), base.site.lat_deg(), base.dwell_s,
      r.samples.size(), base.rate_hz, base.seed, out, format);
}

}  // namespace fogcal::cli
