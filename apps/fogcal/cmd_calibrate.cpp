// fogcal calibrate: both triads of an IMU from one hand-rotated multi-position log, through
// the library's facade (calib/imu_calibration.hpp).
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cli_options.hpp"
#include "cli_progress.hpp"
#include "commands.hpp"
#include "fogcal/calib/imu_calibration.hpp"
#include "fogcal/core/output_file.hpp"
#include "imu_flags.hpp"
#include "input_flags.hpp"

namespace fogcal::cli {

namespace {

struct CalibrateArgs {
  std::string file, preset, json, out, table;
  double lat_deg = std::nan(""), height_m = 0.0, gravity_mps2 = std::nan("");
  std::vector<std::string> sources{"norm", "vertical", "rotation"};
  bool strict = false, force = false, hold_quadratic = false;
  ProgressFlags progress;
  NoiseFlags noise;
  AccelNoiseFlags accel_noise;
  InputFlags input;
  calib::ImuCalibrationOptions o;
};

void run(CalibrateArgs& a, const CLI::App& sub) {
  declare_outputs({a.json, a.out, a.table}, {}, a.force);
  a.o.sources = calib::SourceSet::parse(a.sources, "--sources");
  a.o.input = a.input.imu_samples();
  a.o.dwells.max_gap_s = a.input.max_gap_s;
  // Given flags are judged as given (NaN included); the height applies to the log's site too.
  if (sub.count("--height") > 0) {
    require_in_range("--height", a.height_m, -1e4, 1e5);
    a.o.height_m = a.height_m;
  }
  if (sub.count("--lat") > 0) {
    require_in_range("--lat", a.lat_deg, -90.0, 90.0);
    a.o.site = Geodetic::from_degrees(a.lat_deg, 0.0, a.height_m);
  }
  if (sub.count("--gravity") > 0) {
    require_in_range("--gravity", a.gravity_mps2, 9.7, 9.9);
    a.o.gravity_mps2 = a.gravity_mps2;
  }
  if (!a.preset.empty()) a.o.preset = read_imu_coefficients(a.preset);
  a.o.solve.lm.noise = a.noise.options(sub);
  a.o.solve.accel_noise = a.accel_noise.options(sub, a.noise.file);
  a.o.solve.estimate_quadratic = !a.hold_quadratic;
  report::ProgressReporter progress(stderr, a.progress.options());
  const calib::ImuCalibrationReport r =
      calib::calibrate_imu_file(a.file, a.o, progress.fraction("calibrate"));
  progress.finish();
  const std::string text = r.brief_report();
  fmt::print("{}", text);
  print_warnings(r.warnings, r.advisories);
  if (!a.json.empty()) write_text_file(a.json, r.to_json().dump(2) + "\n", a.force);
  if (!a.table.empty())
    write_text_file(a.table, with_warnings(text, r.warnings, r.advisories), a.force);
  if (!a.out.empty()) write_imu_coefficients(a.out, r.estimate, a.force);
  exit_code() = r.exit_code(a.strict);
}

}  // namespace

void register_calibrate(CLI::App& app) {
  auto a = std::make_shared<CalibrateArgs>();
  auto* sub = app.add_subcommand(
      "calibrate",
      "Calibrate gyros and accelerometers from one hand-rotated multi-position log (no "
      "turntable): Earth-rate norm, verticals and the rotations between the dwells");
  sub->add_option("FILE", a->file,
                  "Samples CSV (t,Ngx,Ngy,Ngz,ax,ay,az), delimited CSV (csv) or IMU log")
      ->required()
      ->check(CLI::ExistingFile);
  a->input.add(*sub);
  a->input.add_axes_map(*sub);
  sub->add_option("--lat", a->lat_deg, "Latitude, deg (default: the log header's)");
  sub->add_option("--height", a->height_m, "Height above the ellipsoid, m")->capture_default_str();
  sub->add_option("--gravity", a->gravity_mps2,
                  "Measured local gravity, m/s^2 (default: normal gravity, WGS84 Somigliana, at "
                  "--lat/--height)");
  sub->add_option("--horizon-h", a->o.horizon_h,
                  "Hours after the experiment at which the gyro bias' wander is predicted")
      ->capture_default_str();
  sub->add_option("--temp-span-warn", a->o.temp_span_warn_c,
                  "Warn when the dwells' mean temperatures (a temp column) span more than this, "
                  "deg C: the coefficients are then a mixture over that range")
      ->capture_default_str();
  sub->add_flag("--partial", a->o.partial,
                "When the log cannot determine every coefficient the sources must: estimate what "
                "it determines and hold the rest at the preset (a warning), instead of refusing");
  sub->add_option("--sources", a->sources, "Gyro information used: norm,vertical,rotation")
      ->delimiter(',')
      ->check(CLI::IsMember(enum_names(calib::kSourceNames)))
      ->capture_default_str();
  sub->add_option("--preset", a->preset,
                  "Preset IMU coefficients JSON {gyro, accel} (start and held values; default: "
                  "ideal triads)")
      ->check(CLI::ExistingFile);
  sub->add_option("--min-dwell", a->o.dwells.min_dwell_s,
                  "Shortest dwell averaged, s (shorter ones are dropped, with a warning)")
      ->capture_default_str();
  a->input.add_max_gap(*sub);
  add_enum(*sub, "--weights", a->o.solve.lm.weighting, calib::kWeightingNames,
           "Full covariance (generalised least squares), variances only, or none");
  sub->add_flag("--hold-quadratic", a->hold_quadratic,
                "Hold the accelerometer quadratic terms K2 at the preset");
  a->noise.add(*sub, "for the weights and the bounds");
  a->accel_noise.add(*sub, "for the weights and the bounds");
  sub->add_option("--json", a->json, "Write the result JSON here");
  sub->add_option("--out", a->out, "Write the IMU coefficients file here (navigate reads it)");
  sub->add_option("--table", a->table, "Write the text report (markdown) here");
  sub->add_flag("--strict", a->strict, "Exit with code 3 when there are warnings");
  sub->add_flag("--force", a->force, "Overwrite existing output files");
  a->progress.add(*sub);
  sub->callback([a, sub] { run(*a, *sub); });
}

}  // namespace fogcal::cli
