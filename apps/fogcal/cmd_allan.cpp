// fogcal allan: noise identification from a static log -- Allan deviation with confidence
// intervals, the 5-term fit with bootstrap errors, JSON (a noise model file too), CSV, plot.
#include <charconv>
#include <filesystem>
#include <memory>
#include <set>

#include <fmt/format.h>

#include "commands.hpp"
#include "fogcal/core/error.hpp"
#include "fogcal/core/output_file.hpp"
#include "fogcal/model/coefficients.hpp"
#include "fogcal/report/allan_input.hpp"
#include "fogcal/report/allan_report.hpp"
#include "fogcal/report/figure.hpp"

namespace fogcal::cli {

namespace {

namespace fs = std::filesystem;

struct AllanArgs {
  std::string file;
  std::string format = "auto";
  std::string coefficients;
  std::string kind = "overlapping";
  bool full_overlap = false;
  int per_decade = 8;
  std::string json;
  std::string csv;
  std::string plot;
  bool force = false;
  std::uint64_t seed = 1;
  int bootstrap = 40;
  std::string axes;
  double start_s = -std::numeric_limits<double>::infinity();
  double end_s = std::numeric_limits<double>::infinity();
  double static_window_s = 10.0;
  double static_threshold = 8.0;
  double fit_tau_min_s = 0.0;
  double fit_tau_max_s = std::numeric_limits<double>::infinity();
};

noise::AllanKind parse_kind(const std::string& s) {
  if (s == "modified") return noise::AllanKind::modified;
  if (s == "total") return noise::AllanKind::total;
  return noise::AllanKind::overlapping;
}

std::array<bool, report::kAllanAxes> parse_axes(const std::string& text) {
  std::array<bool, report::kAllanAxes> axes{};
  std::size_t p = 0;
  while (p <= text.size()) {
    const std::size_t q = std::min(text.find(',', p), text.size());
    const std::string name = text.substr(p, q - p);
    const auto a = parse_enum(report::kAllanAxisNames, name, "--axes");
    axes[static_cast<std::size_t>(a)] = true;
    p = q + 1;
  }
  return axes;
}

void run(const AllanArgs& a) {
  // Every output is checked before the log is read, so that a refusal costs nothing and
  // nothing is written when the analysis fails.
  std::vector<fs::path> outputs;
  if (!a.json.empty()) outputs.emplace_back(a.json);
  if (!a.csv.empty()) outputs.emplace_back(a.csv);
  report::FigureFiles plot;
  if (!a.plot.empty()) {
    const fs::path p(a.plot);
    if (p.extension() != ".png" && p.extension() != ".svg") {
      throw_option_error("--plot", fmt::format("'{}' must end in .png or .svg", a.plot));
    }
    plot = report::figure_files(p);
    outputs.insert(outputs.end(), {plot.image, plot.csv, plot.script});
  }
  std::set<fs::path> seen;
  for (const fs::path& p : outputs) {
    if (!seen.insert(fs::absolute(p).lexically_normal()).second) {
      throw_option_error("--json/--csv/--plot",
                         fmt::format("two outputs would be written to '{}' (the plot also writes "
                                     "its data and script beside the image)",
                                     p.string()));
    }
    check_output_path(p, a.force);
  }
  if (!a.plot.empty() && !report::gnuplot_available()) {
    throw InputError("--plot needs gnuplot on PATH (`make deps` installs gnuplot-nox)");
  }

  report::AllanInputOptions in;
  in.format = a.format;
  if (!a.coefficients.empty()) {
    in.coefficients = read_coefficients(a.coefficients);
    in.coefficients_source = a.coefficients;
  }
  if (!a.axes.empty()) {
    in.axes = parse_axes(a.axes);
    in.axes_explicit = true;
  }
  in.start_s = a.start_s;
  in.end_s = a.end_s;
  report::AllanReportOptions o;
  o.allan.kind = parse_kind(a.kind);
  o.allan.overlap = a.full_overlap ? noise::AllanOverlap::full : noise::AllanOverlap::fast;
  o.allan.per_decade = a.per_decade;
  o.fit.seed = a.seed;
  o.fit.bootstrap_replicates = a.bootstrap;
  o.static_check.window_s = a.static_window_s;
  o.static_check.threshold_sigma = a.static_threshold;
  o.fit_tau_min_s = a.fit_tau_min_s;
  o.fit_tau_max_s = a.fit_tau_max_s;
  if (!(o.fit_tau_max_s > o.fit_tau_min_s)) {
    throw_option_error(
        "--fit-tau-min/--fit-tau-max",
        fmt::format("the fit range [{}, {}] s is empty", a.fit_tau_min_s, a.fit_tau_max_s));
  }
  if (!(a.end_s > a.start_s)) {
    throw_option_error("--start/--end",
                       fmt::format("the window [{}, {}] s is empty", a.start_s, a.end_s));
  }
  o.validate();

  report::AllanInput input = report::read_allan_input(a.file, in);
  fmt::print("{}: {} samples at {:.6g} s ({:.6g} s from t = {:.6g} s), {}; gyro {} -> {}\n",
             input.source, input.samples, input.dt_s, input.duration_s, input.t_begin_s,
             input.format, input.raw_gyro_unit, input.gyro_unit());
  const report::AllanReport r = report::analyse_allan(std::move(input), o);
  fmt::print("{}\n", r.static_check.summary());
  fmt::print("{} deviation, {:.1f} % intervals, {} bootstrap replicates, seed {}:\n",
             noise::to_string(o.allan.kind), 100.0 * o.allan.confidence, o.fit.bootstrap_replicates,
             o.fit.seed);
  fmt::print("{}", report::allan_text(r));
  for (const std::string& n : r.notes) fmt::print("note: {}\n", n);

  if (!a.json.empty()) {
    nlohmann::ordered_json j = report::allan_json(r);
    write_text_file(a.json, j.dump(2) + "\n", a.force);
    fmt::print("wrote {}{}\n", a.json,
               j.contains("noise_model") ? " (also a --noise model file)" : "");
  }
  if (!a.csv.empty()) {
    write_text_file(a.csv, report::allan_csv(r), a.force);
    fmt::print("wrote {}\n", a.csv);
  }
  if (!a.plot.empty()) {
    report::write_figure(report::allan_figure(r), a.plot, a.force);
    fmt::print("wrote {} (data {}, script {})\n", plot.image.string(), plot.csv.string(),
               plot.script.string());
  }
}

}  // namespace

void register_allan(CLI::App& app) {
  auto args = std::make_shared<AllanArgs>();
  CLI::App* sub = app.add_subcommand(
      "allan",
      "Noise identification from a static log: Allan deviation with confidence intervals, "
      "the IEEE 952 5-term fit (N, B, K, Q, R) with bootstrap errors; the JSON is also a "
      "--noise model file");
  sub->add_option("FILE", args->file,
                  "Static log: IMU CSV, PSINS .imu, PSINS binary, FRD increments or samples CSV")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--format", args->format, "Log format: " + report::allan_format_choices())
      ->default_str("auto");
  sub->add_option("--coefficients", args->coefficients,
                  "Coefficients JSON: compensate the gyro outputs to deg/h (needed for raw counts)")
      ->check(CLI::ExistingFile);
  sub->add_option("--kind", args->kind, "Deviation: overlapping | modified | total")
      ->check(CLI::IsMember({"overlapping", "modified", "total"}))
      ->default_str("overlapping");
  sub->add_flag("--full-overlap", args->full_overlap,
                "Overlapping deviation at every cluster start (default: the fast strided mode)");
  sub->add_option("--per-decade", args->per_decade, "Cluster times per decade (8..20)")
      ->check(CLI::Range(8, 20))
      ->default_str("8");
  sub->add_option("--axes", args->axes,
                  "Axes to analyse, comma-separated: gx,gy,gz,ax,ay,az (default: all the log has)");
  sub->add_option("--start", args->start_s, "Analyse from this time stamp on (s, the log's time)");
  sub->add_option("--end", args->end_s, "Analyse up to this time stamp (s, the log's time)");
  sub->add_option("--bootstrap", args->bootstrap,
                  "Bootstrap replicates of the fit's errors (0 = naive errors, too small; >= 10)")
      ->check(CLI::Validator(
          [](const std::string& s) {
            int r = -1;
            const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), r);
            const bool ok = ec == std::errc() && end == s.data() + s.size() &&
                            (r == 0 || (r >= 10 && r <= 10000));
            return ok ? std::string() : "'" + s + "' must be 0 or an integer in 10..10000";
          },
          "0 or 10..10000"))
      ->default_str("40");
  sub->add_option("--static-window", args->static_window_s,
                  "Window of the static check, s (shortened to give >= 10 windows)")
      ->check(CLI::PositiveNumber)
      ->default_str("10");
  sub->add_option("--static-threshold", args->static_threshold,
                  "Static check: a window departs beyond this many robust spreads")
      ->check(CLI::Range(1.0, 1e6))
      ->default_str("8");
  sub->add_option("--fit-tau-min", args->fit_tau_min_s,
                  "Fit only tau >= this (s): leave out what the power-law model does not describe")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--fit-tau-max", args->fit_tau_max_s, "Fit only tau <= this (s)");
  sub->add_option("--json", args->json, "Write the report as JSON (also a --noise model file)");
  sub->add_option("--csv", args->csv, "Write axis,tau_s,adev,ci_low,ci_high,edf rows");
  sub->add_option("--plot", args->plot,
                  "Write the log-log plot (F.png or F.svg, with F.csv and F.gp beside it)");
  sub->add_flag("--force", args->force, "Overwrite existing outputs");
  sub->add_option("--seed", args->seed, "Seed of the bootstrap")->default_str("1");
  sub->callback([args] { run(*args); });
}

}  // namespace fogcal::cli
