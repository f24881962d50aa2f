#include "swarm_flags.hpp"

#include <string>

#include "cli_options.hpp"
#include "fogcal/calib/prior.hpp"

namespace fogcal::cli {

void add_swarm_flags(CLI::App& app, calib::ThreePhaseOptions& tp, bool nafsa_knobs) {
  add_enum(app, "--indicator", tp.indicator, kIndicatorNames,
           "Swarms: sigma (paper eq. 14, ill-posed) or rms");
  add_enum(app, "--phases", tp.mode, calib::kPhaseModeNames,
           "Swarms: the paper's cyclic K, w0, E phases or one joint swarm over the 9 observable");
  add_enum(app, "--box", tp.box, calib::kBoxKindNames,
           "Swarms: search box from the prior (--prior) or the paper's Table 1 relative to the "
           "preset");
  app.add_option_function<std::string>(
         "--prior", [&tp](const std::string& file) { tp.prior = calib::read_prior(file); },
         "Prior JSON {scale_factor_ppm, bias_dph, misalignment_arcsec}: half-widths of the "
         "search box around the preset (default 500 ppm, 0.05 deg/h, 60 arcsec)")
      ->check(CLI::ExistingFile);
  app.add_option("--max-cycles", tp.max_cycles, "Swarms: three-phase cycle cap")
      ->capture_default_str();
  if (!nafsa_knobs) return;
  app.add_option("--cf-min", tp.nafsa.cf_min, "NAFSA: contraction factor minimum (paper)")
      ->capture_default_str();
  app.add_option("--cf-max", tp.nafsa.cf_max, "NAFSA: contraction factor maximum (paper)")
      ->capture_default_str();
  app.add_option("--visual-floor", tp.nafsa.visual_floor,
                 "NAFSA: Visual floor, fraction of the box half-width (paper: 0)")
      ->capture_default_str();
  app.add_option("--try-number", tp.nafsa.try_number, "NAFSA: individual-behaviour attempts")
      ->capture_default_str();
}

void apply_given_swarm_flags(const CLI::App& app, const calib::ThreePhaseOptions& given,
                             calib::ThreePhaseOptions& to) {
  auto given_flag = [&app](const char* name) {
    const CLI::Option* o = app.get_option_no_throw(name);
    return o != nullptr && o->count() > 0;
  };
  if (given_flag("--indicator")) to.indicator = given.indicator;
  if (given_flag("--phases")) to.mode = given.mode;
  if (given_flag("--box")) to.box = given.box;
  if (given_flag("--prior")) to.prior = given.prior;
  if (given_flag("--max-cycles")) to.max_cycles = given.max_cycles;
  if (given_flag("--cf-min")) to.nafsa.cf_min = given.nafsa.cf_min;
  if (given_flag("--cf-max")) to.nafsa.cf_max = given.nafsa.cf_max;
  if (given_flag("--visual-floor")) to.nafsa.visual_floor = given.nafsa.visual_floor;
  if (given_flag("--try-number")) to.nafsa.try_number = given.nafsa.try_number;
}

}  // namespace fogcal::cli
