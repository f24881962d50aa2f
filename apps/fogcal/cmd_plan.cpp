// fogcal plan: before the experiment, how long to dwell and at how many attitudes for a given
// precision -- the Cramer-Rao bound against dwell time under the sensor's noise model.
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cli_options.hpp"
#include "commands.hpp"
#include "fogcal/calib/planner.hpp"
#include "fogcal/core/output_file.hpp"
#include "fogcal/report/plan_report.hpp"
#include "fogcal/sim/attitudes.hpp"
#include "imu_flags.hpp"

namespace fogcal::cli {

namespace {

struct PlanArgs {
  std::vector<std::string> positions;
  std::string preset, json, csv, plot;
  bool strict = false, force = false;
  double lat_deg = calib::PlanOptions{}.site.lat_deg();
  std::uint64_t seed = 1;
  NoiseFlags noise;
  AccelNoiseFlags accel_noise;
  std::vector<std::string> sources{"norm"};
  calib::PlanOptions o;
};

void run(PlanArgs& a, const CLI::App& sub) {
  declare_outputs({a.json, a.csv}, {a.plot}, a.force);
  a.o.site = Geodetic::from_degrees(a.lat_deg, a.o.site.lon_deg(), a.o.site.h_m);
  if (!a.preset.empty()) a.o.preset = read_coefficients(a.preset);
  a.o.noise = a.noise.options(sub);
  a.o.sources = calib::SourceSet::parse(a.sources, "--sources");
  if (a.o.sources.needs_accel()) a.o.accel_noise = a.accel_noise.options(sub, a.noise.file);
  for (const std::string& spec : a.positions) {
    a.o.sets.push_back({spec, attitudes_from_spec(spec, a.seed)});
  }
  const calib::PlanResult r = calib::plan_experiment(a.o);
  fmt::print("{}\n{}", report::plan_table(r), r.summary());
  if (!a.json.empty()) write_text_file(a.json, report::plan_json(r).dump(2) + "\n", a.force);
  if (!a.csv.empty()) write_text_file(a.csv, report::plan_csv(r), a.force);
  if (!a.plot.empty()) {
    report::write_figure(report::plan_figure(r), a.plot, a.force);
    fmt::print("{}", report::figure_files(a.plot).written());
  }
  if (a.strict && !r.target_reached()) exit_code() = 3;
}

}  // namespace

void register_plan(CLI::App& app) {
  auto a = std::make_shared<PlanArgs>();
  auto* sub = app.add_subcommand(
      "plan",
      "Plan a static recalibration: the Cramer-Rao bound of the coefficients against dwell "
      "time per attitude set under the sensor's noise model (--noise from `fogcal allan`), and "
      "the dwell that reaches a target or the noise term that prevents it");
  a->noise.add(*sub, "of the sensor to plan for");
  sub->add_option("--positions", a->positions,
                  "Attitude sets to compare: 24 | 12 | random:N | attitudes CSV (repeat or "
                  "comma-separate; default 24)")
      ->delimiter(',');
  sub->add_option_function<std::vector<double>>(
         "--target",
         [a](const std::vector<double>& t) {
           a->o.target = {t.at(0), t.at(1), t.at(2)};
         },
         "Target 1-sigma K_ppm,bias_dph,misalign_arcsec (0 = not checked), e.g. 20,0.001,2")
      ->delimiter(',')
      ->expected(3);
  sub->add_option(
         "--dwell", a->o.dwell_s,
         "Dwell times to evaluate, s, comma-separated (default 30 s .. 30000 s (8.3 h), 3 per "
         "decade)")
      ->delimiter(',');
  sub->add_option("--sources", a->sources,
                  "Information planned for: norm (gyro only, the default) or with vertical and/or "
                  "rotation a hand-rotated schedule with accelerometers (the table then shows "
                  "the bound of each rung norm, norm+vertical, all)")
      ->delimiter(',')
      ->check(CLI::IsMember(enum_names(calib::kSourceNames)))
      ->capture_default_str();
  a->accel_noise.add(*sub, "with --sources vertical/rotation");
  sub->add_option("--transition", a->o.transition_s, "Time between dwells, s")
      ->capture_default_str();
  sub->add_option("--horizon-h", a->o.horizon_h,
                  "Hours after the experiment over which the predicted gyro-bias wander is "
                  "reported")
      ->capture_default_str();
  sub->add_option("--lat", a->lat_deg, "Latitude of the site, deg")->capture_default_str();
  sub->add_option("--preset", a->preset,
                  "Coefficients JSON the bound is evaluated at (default: the paper's preset)")
      ->check(CLI::ExistingFile);
  sub->add_option("--seed", a->seed, "Seed of random:N attitude sets")->capture_default_str();
  sub->add_option("--json", a->json, "Write the plan as JSON");
  sub->add_option("--csv", a->csv, "Write the bound of every coefficient per set and dwell");
  sub->add_option("--plot", a->plot,
                  "Write the log-log plot (F.png or F.svg, with F.csv and F.gp beside it)");
  sub->add_flag("--strict", a->strict, "Exit with code 3 when no set reaches the target");
  sub->add_flag("--force", a->force, "Overwrite existing output files");
  sub->callback([a, sub] { run(*a, *sub); });
}

}  // namespace fogcal::cli
