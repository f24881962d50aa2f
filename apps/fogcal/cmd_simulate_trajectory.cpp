// fogcal simulate trajectory: a trajectory (preset or segments JSON) -> raw IMU CSV with the
// "now" coefficients and sensor noise, the truth CSV and optionally a GNSS/DGPS reference CSV.
#include <cmath>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "cli_options.hpp"
#include "cli_progress.hpp"
#include "commands.hpp"
#include "fogcal/core/error.hpp"
#include "fogcal/core/output_file.hpp"
#include "fogcal/io/imu_csv.hpp"
#include "fogcal/io/reference_csv.hpp"
#include "fogcal/sim/imu_simulator.hpp"
#include "fogcal/sim/trajectory.hpp"

namespace fogcal::cli {

namespace {

struct SimTrajArgs {
  std::string preset, segments, coefficients, out, truth, gnss;
  double duration_h = std::nan("");  ///< NaN: the trajectory's own
  bool no_noise = false, force = false;
  ImuSimOptions o;
  ProgressFlags progress;
};

void run(SimTrajArgs& a) {
  // Check every output before the (possibly long) simulation.
  declare_outputs({a.out, a.truth, a.gnss}, {}, a.force);
  TrajectorySpec spec =
      a.segments.empty() ? trajectory_preset(a.preset) : read_trajectory(a.segments);
  if (!std::isnan(a.duration_h)) {
    require_in_range("--duration-h", a.duration_h, 1e-6, 1e4);
    if (spec.segments.size() != 1) {
      throw CLI::ValidationError("--duration-h",
                                 "only for single-segment trajectories (static24h)");
    }
    spec.segments[0].duration_s = a.duration_h * 3600.0;
  }
  if (!a.coefficients.empty()) a.o.now = read_coefficients(a.coefficients);
  if (a.no_noise) a.o.silence();
  a.o.gnss.enabled = !a.gnss.empty();
  fmt::print(stderr, "simulating '{}': {:.2f} h, {} samples at {} Hz, seed {}\n", spec.name,
             spec.duration_s() / 3600.0, spec.samples(), spec.rate_hz, a.o.seed);
  report::ProgressReporter progress(stderr, a.progress.options());
  const ImuSimResult sim = simulate_imu(spec, a.o, progress.fraction("simulating"));
  write_imu_csv(a.out, sim.imu, a.force, progress.fraction("writing " + a.out));
  progress.finish();
  fmt::print("wrote {} (raw gyro outputs, kind=rate gyro_unit=output accel_unit=mps2)\n", a.out);
  write_reference_csv(a.truth, sim.truth, a.force);
  fmt::print("wrote {} ({} truth rows every {} s)\n", a.truth, sim.truth.size(),
             a.o.truth_interval_s);
  if (!a.gnss.empty()) {
    write_reference_csv(a.gnss, sim.gnss, a.force);
    fmt::print("wrote {} ({} GNSS fixes, sigma {} m horizontal)\n", a.gnss, sim.gnss.size(),
               a.o.gnss.horizontal_sigma_m);
  }
}

}  // namespace

void register_simulate_trajectory(CLI::App& simulate) {
  auto a = std::make_shared<SimTrajArgs>();
  CLI::App* sub = simulate.add_subcommand(
      "trajectory",
      "Simulate an IMU along a trajectory (preset static24h|lake or a segments "
      "JSON): raw IMU CSV, truth CSV, optional GNSS CSV");
  auto* preset = sub->add_option("--preset", a->preset, "Built-in trajectory")
                     ->check(CLI::IsMember(trajectory_preset_names()));
  auto* segs = sub->add_option("--segments", a->segments, "Segments JSON file (docs/navigation.md)")
                   ->check(CLI::ExistingFile);
  preset->excludes(segs);
  sub->add_option("--coefficients", a->coefficients,
                  "The triad's current ('now') coefficients JSON (default: the paper's preset)")
      ->check(CLI::ExistingFile);
  sub->add_option("--seed", a->o.seed, "Random seed")->capture_default_str();
  sub->add_option("--out", a->out, "IMU CSV to write")->required();
  sub->add_option("--truth", a->truth, "Truth CSV to write")->required();
  sub->add_option("--gnss", a->gnss, "GNSS/DGPS reference CSV to write (1 Hz, 0.5 m)");
  sub->add_option("--truth-interval-s", a->o.truth_interval_s, "Truth row interval")
      ->capture_default_str();
  sub->add_option("--duration-h", a->duration_h,
                  "Override the duration of a one-segment trajectory");
  sub->add_flag("--no-noise", a->no_noise, "No sensor noise and no accelerometer errors");
  sub->add_flag("--force", a->force, "Overwrite existing outputs");
  a->progress.add(*sub);
  sub->callback([a, preset, segs] {
    if (preset->count() == 0 && segs->count() == 0) {
      throw CLI::RequiredError("--preset or --segments");
    }
    run(*a);
  });
}

}  // namespace fogcal::cli
