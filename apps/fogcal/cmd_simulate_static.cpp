// fogcal simulate static: multi-position static data from a simulated FOG triad.
#include <memory>

#include <fmt/format.h>

#include "commands.hpp"
#include "fogcal/core/error.hpp"
#include "fogcal/core/output_file.hpp"
#include "fogcal/io/positions_csv.hpp"
#include "fogcal/io/samples_csv.hpp"
#include "fogcal/model/coefficients.hpp"
#include "fogcal/sim/attitudes.hpp"
#include "fogcal/sim/static_simulator.hpp"

namespace fogcal::cli {

namespace {

struct SimulateStaticArgs {
  std::string truth;
  std::string positions = "24";
  double lat_deg = 45.7;
  double dwell_s = 300.0;
  double rate_hz = 100.0;
  std::uint64_t seed = 1;
  bool samples = false;
  double transition_s = 0.0;
  double arw = GyroNoiseOptions{}.arw_deg_rth;
  double bias_instability = GyroNoiseOptions{}.bias_instability_dph;
  double bias_corr_s = GyroNoiseOptions{}.bias_corr_s;
  double sf_jitter_ppm = GyroNoiseOptions{}.sf_jitter_ppm;
  double quantisation = 0.0;
  double spike_probability = 0.0;
  bool no_noise = false;
  std::string out;
  bool force = false;
};

void run(const SimulateStaticArgs& a) {
  StaticSimOptions o;
  if (!a.truth.empty()) o.truth = read_coefficients(a.truth);
  o.attitudes = attitudes_from_spec(a.positions, derive_seed(a.seed, 0xA77));
  o.site = Geodetic::from_degrees(a.lat_deg, o.site.lon_deg(), o.site.h_m);
  o.dwell_s = a.dwell_s;
  o.rate_hz = a.rate_hz;
  o.seed = a.seed;
  o.samples = a.samples;
  o.transition_s = a.transition_s;
  o.noise.arw_deg_rth = a.arw;
  o.noise.bias_instability_dph = a.bias_instability;
  o.noise.bias_corr_s = a.bias_corr_s;
  o.noise.sf_jitter_ppm = a.sf_jitter_ppm;
  o.noise.quantisation = a.quantisation;
  o.noise.spike_probability = a.spike_probability;
  if (a.no_noise) o.noise = GyroNoiseOptions::none();
  check_output_path(a.out, a.force);
  const StaticSimResult r = simulate_static(o);
  if (a.samples) {
    write_samples_csv(a.out, *r.samples, a.force);
  } else {
    write_positions_csv(a.out, r.positions, a.force);
  }
  fmt::print("simulated {} positions at {:.4f} deg N, dwell {} s, seed {}{}\n", r.positions.size(),
             o.site.lat_deg(), o.dwell_s, o.seed,
             a.samples ? fmt::format(", {} samples at {} Hz", r.samples->size(), o.rate_hz) : "");
  fmt::print("wrote {}\n", a.out);
}

}  // namespace

void register_simulate_static(CLI::App& simulate) {
  auto args = std::make_shared<SimulateStaticArgs>();
  CLI::App* sub = simulate.add_subcommand(
      "static",
      "Simulate multi-position static data (defaults: paper Table 4 sensor, 24 cube "
      "attitudes, 45.7 deg N, 300 s dwell, truth = paper preset)");
  sub->add_option("--truth", args->truth, "True coefficients JSON (default: paper Table 3 preset)")
      ->check(CLI::ExistingFile);
  sub->add_option("--positions", args->positions,
                  "Attitude set: 24 | 12 | random:N | CSV with roll_deg,pitch_deg,yaw_deg")
      ->capture_default_str();
  sub->add_option("--lat", args->lat_deg, "Latitude, deg")
      ->capture_default_str()
      ->check(CLI::Range(-89.9, 89.9));
  sub->add_option("--dwell", args->dwell_s, "Dwell per position, s")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  sub->add_option("--rate", args->rate_hz, "Sample rate, Hz")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  sub->add_option("--seed", args->seed, "Random seed")->capture_default_str();
  sub->add_flag("--samples", args->samples,
                "Write raw samples (samples CSV) instead of position means");
  sub->add_option("--transition", args->transition_s,
                  "Samples mode: rotation time between positions, s")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1e4));
  sub->add_option("--arw", args->arw, "Angle random walk, deg/sqrt(h)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 10.0));
  sub->add_option("--bias-instability", args->bias_instability, "Gauss-Markov bias sigma, deg/h")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 100.0));
  sub->add_option("--bias-corr", args->bias_corr_s, "Gauss-Markov correlation time, s")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  sub->add_option("--sf-jitter", args->sf_jitter_ppm, "Scale-factor jitter per position, ppm")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1e5));
  sub->add_option("--quantisation", args->quantisation, "Output quantisation step (samples mode)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1e6));
  sub->add_option("--spikes", args->spike_probability,
                  "Outlier spike probability per sample (samples mode)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 0.5));
  sub->add_flag("--no-noise", args->no_noise, "Noise-free data");
  sub->add_option("--out", args->out, "Output CSV (positions, or samples with --samples)")
      ->required();
  sub->add_flag("--force", args->force, "Overwrite an existing output");
  sub->callback([args] { run(*args); });
}

}  // namespace fogcal::cli
