// fogcal recalibrate: the 12 coefficients of a FOG triad from one multi-position static data
// set, through the library's facade (calib/recalibration.hpp).
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "cli_options.hpp"
#include "cli_progress.hpp"
#include "commands.hpp"
#include "fogcal/calib/recalibration.hpp"
#include "fogcal/core/output_file.hpp"
#include "input_flags.hpp"
#include "swarm_flags.hpp"

namespace fogcal::cli {

namespace {

struct RecalibrateArgs {
  std::string file, preset, json, table, out;
  double lat_deg = std::nan("");
  bool strict = false, force = false;
  StaticDataOptions data;
  InputFlags input;
  NoiseFlags noise;
  ProgressFlags progress;
  calib::RecalibrationOptions o;
};

void run(RecalibrateArgs& a, const CLI::App& sub) {
  declare_outputs({a.json, a.table, a.out}, {}, a.force);
  if (!a.preset.empty()) a.o.preset = read_coefficients(a.preset);
  a.o.estimators.lm.noise = a.noise.options(sub);
  a.o.validate();
  a.input.apply(a.data);
  StaticData data = load_static_data(a.file, a.data);
  if (!std::isnan(a.lat_deg)) {
    require_in_range("--lat", a.lat_deg, -90.0, 90.0);
    data.positions.site = Geodetic::from_degrees(a.lat_deg, 0.0);
  }
  report::ProgressReporter progress(stderr, a.progress.options());
  const calib::RecalibrationReport r = calib::recalibrate(data, a.o, progress.counter(a.o.method));
  progress.finish();
  const std::string text = r.brief_report();
  fmt::print("{}", text);
  print_warnings(r.warnings, r.advisories);
  if (!a.json.empty()) write_text_file(a.json, r.to_json().dump(2) + "\n", a.force);
  if (!a.table.empty())
    write_text_file(a.table, with_warnings(text, r.warnings, r.advisories), a.force);
  if (!a.out.empty()) write_coefficients(a.out, r.estimate, a.force);
  exit_code() = r.exit_code(a.strict);
}

}  // namespace

void register_recalibrate(CLI::App& app) {
  auto a = std::make_shared<RecalibrateArgs>();
  auto* sub = app.add_subcommand(
      "recalibrate",
      "Recalibrate the 12 coefficients from multi-position static data (positions CSV, samples "
      "CSV, delimited CSV, PSINS log or IMU CSV); least squares with its standard deviations by "
      "default");
  sub->add_option("FILE", a->file, "Static data file")->required()->check(CLI::ExistingFile);
  a->input.add(*sub);
  a->input.add_max_gap(*sub);
  a->input.add_axes_map(*sub);
  sub->add_option("--preset", a->preset,
                  "Preset coefficients JSON (the last calibration: starting point, box centre, "
                  "held gauge). Default: an ideal triad in the data's unit")
      ->check(CLI::ExistingFile);
  sub->add_option("--method", a->o.method, calib::estimator_choices())
      ->check(CLI::IsMember(calib::estimator_names()))
      ->capture_default_str();
  add_swarm_flags(*sub, a->o.estimators.three_phase, true);
  add_enum(*sub, "--weights", a->o.estimators.lm.weighting, calib::kWeightingNames,
           "Least squares: full covariance (generalised), per-position variances, or none");
  a->noise.add(*sub, "for the weights and the bound");
  sub->add_option("--runs", a->o.runs, "Monte Carlo runs (fresh swarm seeds; see --bootstrap)")
      ->capture_default_str();
  sub->add_flag("--bootstrap", a->o.bootstrap, "With --runs > 1: resample the positions per run");
  sub->add_option("--seed", a->o.seed, "Master seed")->capture_default_str();
  sub->add_option("--threads", a->o.threads, "Worker threads (0 = all cores)")
      ->capture_default_str();
  sub->add_option("--lat", a->lat_deg, "Latitude, deg (turntable: needed when the file has none)");
  sub->add_option("--json", a->json, "Write the result JSON here (also a coefficients file)");
  sub->add_option("--table", a->table, "Write the text report here");
  sub->add_option("--out", a->out, "Write the estimated coefficients JSON here");
  sub->add_flag("--strict", a->strict, "Exit with code 3 when there are warnings");
  sub->add_flag("--force", a->force, "Overwrite existing output files");
  a->progress.add(*sub);
  sub->callback([a, sub] { run(*a, *sub); });
}

}  // namespace fogcal::cli
