// fogcal reproduce: the paper's whole study in one command, one report with figures.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>

#include <fmt/format.h>

#include "commands.hpp"
#include "fogcal/core/output_file.hpp"
#include "fogcal/report/reproduce.hpp"

namespace fogcal::cli {

namespace {

struct ReproduceArgs {
  std::string out = "fogcal-report";
  report::ReproduceOptions options;
  bool force = false;
};

void run(const ReproduceArgs& a) {
  a.options.validate();
  // Check every output before the long computation: nothing half-written, nothing overwritten.
  std::filesystem::create_directories(a.out);
  for (const auto& p : report::reproduction_outputs(a.out)) check_output_path(p, a.force);
  const auto t0 = std::chrono::steady_clock::now();
  std::string last;
  const report::ReproduceResult r =
      report::run_reproduction(a.options, [&](const std::string& stage, double f) {
        const double el =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (stage != last) {
          if (!last.empty()) fmt::print(stderr, "\n");
          last = stage;
        }
        fmt::print(stderr, "\r[{:6.1f} s] {:<40} {:3.0f} %", el, stage, 100.0 * f);
        std::fflush(stderr);
      });
  fmt::print(stderr, "\n");
  report::write_reproduction(r, a.out, a.force);
  fmt::print("fogcal reproduce: {} Monte Carlo runs, seed {}, {:.1f} s\n", r.table3.runs,
             r.options.seed, r.wall_s);
  fmt::print("Table 5 (24 h static, nmi):");
  for (std::size_t i = 0; i < r.sets.size(); ++i) {
    fmt::print(" {} {:.3f}", r.sets[i].name, r.static24h.runs[i].errors.final_m / 1852.0);
  }
  fmt::print("\nTable 6 (lake, North/East m):");
  for (std::size_t i = 0; i < r.sets.size(); ++i) {
    fmt::print(" {} {:+.1f}/{:+.1f}", r.sets[i].name, r.lake.runs[i].errors.final_north_m,
               r.lake.runs[i].errors.final_east_m);
  }
  fmt::print("\nreport: {}/report.md\n", a.out);
}

}  // namespace

void register_reproduce(CLI::App& app) {
  auto args = std::make_shared<ReproduceArgs>();
  CLI::App* sub = app.add_subcommand(
      "reproduce",
      "The paper's whole study on built-in defaults: Table 3 with the CRLB, Figs. 1-4, "
      "the 24 h static (Table 5, Fig. 6) and lake (Table 6, Fig. 7) experiments, one report");
  sub->add_option("--out", args->out, "Output folder (report.md, results.json, figures)")
      ->capture_default_str();
  sub->add_option("--runs", args->options.runs, "Monte Carlo runs for Table 3")
      ->capture_default_str()
      ->check(CLI::Range(2, 100000));
  sub->add_option("--seed", args->options.seed, "Master seed")->capture_default_str();
  sub->add_option("--threads", args->options.threads, "Threads (0 = all cores)")
      ->capture_default_str()
      ->check(CLI::Range(0, 1024));
  sub->add_flag("--quick", args->options.quick, "20 runs and a 20 Hz static run (tests, demos)");
  sub->add_option("--static-hours", args->options.static_hours,
                  "Length of the static navigation run, h (the paper: 24)")
      ->capture_default_str();
  sub->add_flag("--force", args->force, "Overwrite existing outputs");
  sub->callback([args] { run(*args); });
}

}  // namespace fogcal::cli
