// fogcal navigate: re-navigate an IMU log with a coefficient set and report the positioning
// errors (paper §5): alignment, mechanisation, errors against a reference or the start.
#include <filesystem>
#include <memory>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "fogcal/core/output_file.hpp"
#include "fogcal/geo/units.hpp"
#include "fogcal/io/imu_csv.hpp"
#include "fogcal/io/imu_reader.hpp"
#include "fogcal/io/increments_text.hpp"
#include "fogcal/io/psins_imu.hpp"
#include "fogcal/io/reference_csv.hpp"
#include "fogcal/model/coefficients.hpp"
#include "fogcal/nav/navigate.hpp"
#include "fogcal/report/nav_figures.hpp"
#include "fogcal/report/nav_report.hpp"

namespace fogcal::cli {

namespace {

struct NavigateArgs {
  std::string imu;
  std::string format = "auto";
  std::string coefficients;
  std::string align = "static";
  double align_s = 300.0;
  std::string reference;
  std::vector<double> position;  // lat_deg lon_deg h_m
  double max_duration_s = 0.0;
  double output_interval_s = 1.0;
  std::string out;
  std::string json;
  std::string plot;
  bool force = false;
};

void run(const NavigateArgs& a) {
  if (!a.out.empty()) check_output_path(a.out, a.force);
  if (!a.json.empty()) check_output_path(a.json, a.force);
  std::filesystem::path stem = a.plot;
  if (!a.plot.empty()) {
    if (stem.extension() == ".png") stem.replace_extension();
    // Every file write_figure makes, for the error plot and the trajectory plot.
    for (const std::string& s : {stem.string(), stem.string() + "_trajectory"}) {
      for (const char* ext : {".png", ".csv", ".gp"}) check_output_path(s + ext, a.force);
    }
  }
  const std::unique_ptr<ImuReader> reader =
      open_imu_reader(a.imu, parse_enum(kImuFormatNames, a.format, "--format"));
  const ImuHeader& log = reader->header();
  std::optional<ImuCoefficients> c;
  if (!a.coefficients.empty()) c = read_imu_coefficients(a.coefficients);
  std::optional<TrajectoryLog> ref;
  if (!a.reference.empty()) ref = read_reference_csv(a.reference);
  nav::NavigateOptions o;
  o.alignment.method = nav::alignment_method_from_string(a.align);
  o.alignment.align_s = a.align_s;
  if (o.alignment.method == nav::AlignmentMethod::moored) o.alignment.coarse_fraction = 0.5;
  o.max_duration_s = a.max_duration_s;
  o.output_interval_s = a.output_interval_s;
  if (!a.position.empty()) {
    if (a.position.size() != 3)
      throw CLI::ValidationError("--position", "expects LAT_DEG LON_DEG H_M");
    o.initial_position = Geodetic::from_degrees(a.position[0], a.position[1], a.position[2]);
  }
  fmt::print("{}: samples at {} s, {}{}\n", a.imu, log.dt_s,
             c ? "coefficients " + a.coefficients : std::string("no coefficients (identity)"),
             ref ? ", reference " + a.reference : std::string());
  // The trajectory streams into --out as it is computed; it is kept in memory only for the
  // trajectory plot.
  o.keep_trajectory = !a.plot.empty() && ref;
  std::optional<ReferenceCsvWriter> out;
  if (!a.out.empty()) out.emplace(a.out, a.force, true, true);
  const nav::TrajectorySink sink = [&](std::size_t, const TrajectoryPoint& p) {
    if (out) out->write(p);
  };
  const nav::NavigateResult r = std::move(
      nav::navigate_stream(*reader, {c ? &*c : nullptr}, o, ref ? &*ref : nullptr, sink).front());
  fmt::print("{}\n{}\n", r.alignment.summary(), r.summary());
  if (out) {
    out->commit();
    fmt::print("wrote {}\n", a.out);
  }
  if (!a.json.empty()) {
    nlohmann::ordered_json j = report::navigate_json(r);
    j["imu"] = a.imu;
    j["coefficients"] = a.coefficients;
    j["reference"] = a.reference;
    write_text_file(a.json, j.dump(2) + "\n", a.force);
    fmt::print("wrote {}\n", a.json);
  }
  if (!a.plot.empty()) {
    report::Figure f = report::position_error_figure(
        {a.coefficients.empty() ? "identity" : a.coefficients}, {&r.errors});
    report::write_figure(f, stem, a.force);
    fmt::print("wrote {}.png\n", stem.string());
    if (ref) {
      const report::Figure t =
          report::trajectory_figure({"SINS"}, {&r.trajectory}, &*ref, r.initial_position);
      const std::filesystem::path ts = stem.string() + "_trajectory";
      report::write_figure(t, ts, a.force);
      fmt::print("wrote {}.png\n", ts.string());
    }
  }
}

}  // namespace

void register_navigate(CLI::App& app) {
  auto args = std::make_shared<NavigateArgs>();
  CLI::App* sub = app.add_subcommand(
      "navigate",
      "Navigate an IMU log (fogcal IMU CSV, PSINS .imu or FRD increments text) with "
      "a gyro coefficient set and report the positioning errors");
  sub->add_option("IMU", args->imu, "IMU log")->required()->check(CLI::ExistingFile);
  sub->add_option("--format", args->format, enum_choices(kImuFormatNames))
      ->check(CLI::IsMember(enum_names(kImuFormatNames)))
      ->capture_default_str();
  sub->add_option("--coefficients", args->coefficients,
                  "Gyro coefficients JSON (required for raw outputs; for logs in physical units "
                  "they act on deg/h, identity when omitted)")
      ->check(CLI::ExistingFile);
  sub->add_option("--align", args->align, "static | coarse | moored | reference")
      ->check(CLI::IsMember({"static", "coarse", "moored", "reference"}))
      ->capture_default_str();
  sub->add_option("--align-s", args->align_s, "Alignment window, s")->capture_default_str();
  sub->add_option("--reference", args->reference,
                  "Reference CSV t_s,lat_deg,lon_deg,h_m[,...] (GNSS/DGPS or truth): errors "
                  "against it; without it, against the start position")
      ->check(CLI::ExistingFile);
  sub->add_option("--position", args->position,
                  "Initial LAT_DEG LON_DEG H_M (default: the log header)")
      ->expected(3);
  sub->add_option("--max-duration-s", args->max_duration_s, "Stop after this long (0 = whole log)");
  sub->add_option("--output-interval-s", args->output_interval_s, "Trajectory/error interval")
      ->capture_default_str();
  sub->add_option("--out", args->out, "Trajectory CSV to write (reference CSV layout)");
  sub->add_option("--json", args->json, "Summary JSON to write");
  sub->add_option("--plot", args->plot,
                  "Error plot PNG (and <stem>_trajectory.png with --reference)");
  sub->add_flag("--force", args->force, "Overwrite existing outputs");
  sub->callback([args] { run(*args); });
}

}  // namespace fogcal::cli
