// fogcal simulate static: multi-position static data from a simulated FOG triad.
#include <memory>

#include <fmt/format.h>

#include "cli_options.hpp"
#include "commands.hpp"
#include "fogcal/core/output_file.hpp"
#include "fogcal/core/seed.hpp"
#include "fogcal/io/positions_csv.hpp"
#include "fogcal/io/samples_csv.hpp"
#include "fogcal/model/coefficients.hpp"
#include "fogcal/sim/attitudes.hpp"
#include "fogcal/sim/static_simulator.hpp"
#include "imu_flags.hpp"

namespace fogcal::cli {

namespace {

struct SimulateStaticArgs {
  std::string truth, positions = "24", out;
  double lat_deg = StaticSimOptions{}.site.lat_deg();
  double quantisation = 0.0, spike_probability = 0.0;
  bool no_noise = false, force = false;
  NoiseFlags noise;
  RotationFlags rotations;
  StaticSimOptions o;
};

void run(SimulateStaticArgs& a, const CLI::App& sub) {
  StaticSimOptions& o = a.o;
  if (!a.truth.empty()) o.truth = read_coefficients(a.truth);
  o.attitudes = attitudes_from_spec(a.positions, derive_seed(o.seed, 0xA77));
  o.site = Geodetic::from_degrees(a.lat_deg, o.site.lon_deg(), o.site.h_m);
  o.noise = a.no_noise ? GyroNoiseOptions::none() : a.noise.options(sub);
  o.noise.quantisation = a.quantisation;
  o.noise.spike_probability = a.spike_probability;
  if (a.rotations.enabled) {
    if (!o.samples) throw_option_error("--rotations", "simulates raw samples: add --samples");
    fmt::print("{}\n", a.rotations.run(o, a.positions == "24", a.no_noise, sub, a.noise.file, a.out,
                                       a.force));
    return;
  }
  o.validate();
  check_output_path(a.out, a.force);
  const StaticSimResult r = simulate_static(o);
  if (o.samples) {
    write_samples_csv(a.out, *r.samples, a.force);
  } else {
    write_positions_csv(a.out, r.positions, a.force);
  }
  fmt::print("simulated {} positions at {:.4f} deg N, dwell {} s, seed {}{}\n", r.positions.size(),
             o.site.lat_deg(), o.dwell_s, o.seed,
             o.samples ? fmt::format(", {} samples at {} Hz", r.samples->size(), o.rate_hz) : "");
  fmt::print("wrote {}\n", a.out);
}

}  // namespace

void register_simulate_static(CLI::App& simulate) {
  auto a = std::make_shared<SimulateStaticArgs>();
  CLI::App* sub = simulate.add_subcommand(
      "static",
      "Simulate multi-position static data (defaults: paper Table 4 sensor with flicker bias "
      "instability, 24 cube attitudes, 45.7 deg N, 300 s dwell, truth = paper preset)");
  sub->add_option("--truth", a->truth, "True coefficients JSON (default: paper Table 3 preset)")
      ->check(CLI::ExistingFile);
  sub->add_option("--positions", a->positions,
                  "Attitude set: 24 | 12 | random:N | CSV with roll_deg,pitch_deg,yaw_deg")
      ->capture_default_str();
  sub->add_option("--lat", a->lat_deg, "Latitude, deg")->capture_default_str();
  sub->add_option("--dwell", a->o.dwell_s, "Dwell per position, s")->capture_default_str();
  sub->add_option("--rate", a->o.rate_hz, "Sample rate, Hz")->capture_default_str();
  sub->add_option("--seed", a->o.seed, "Random seed")->capture_default_str();
  sub->add_flag("--samples", a->o.samples,
                "Write raw samples (samples CSV) instead of position means");
  sub->add_option("--transition", a->o.transition_s,
                  "Time between dwells, s (samples mode: a rate-table move)")
      ->capture_default_str();
  a->noise.add(*sub, "of the simulated triad");
  sub->add_option("--quantisation", a->quantisation, "Output quantisation step (samples mode)")
      ->capture_default_str();
  sub->add_option("--spikes", a->spike_probability,
                  "Outlier spike probability per sample (samples mode)")
      ->capture_default_str();
  sub->add_flag("--no-noise", a->no_noise, "Noise-free data");
  a->rotations.add(*sub);
  sub->add_option("--out", a->out, "Output CSV (positions, or samples with --samples)")->required();
  sub->add_flag("--force", a->force, "Overwrite an existing output");
  sub->callback([a, sub] { run(*a, *sub); });
}

}  // namespace fogcal::cli
