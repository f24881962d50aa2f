// fogcal inspect: per-position mean rates and norms of a static data set and, given
// coefficients, the indicators sigma and rms.
#include <memory>
#include <optional>

#include <fmt/format.h>

#include "cli_options.hpp"
#include "commands.hpp"
#include "fogcal/core/output_file.hpp"
#include "fogcal/io/static_data.hpp"
#include "fogcal/report/inspect_report.hpp"
#include "input_flags.hpp"

namespace fogcal::cli {

namespace {

struct InspectArgs {
  std::string file;
  std::string coefficients;
  std::string json;
  bool force = false;
  StaticDataOptions data;
  InputFlags input;
};

void run(InspectArgs& a) {
  declare_outputs({a.json}, {}, a.force);
  a.input.apply(a.data);
  const StaticData data = load_static_data(a.file, a.data);
  std::optional<Coefficients> c;
  if (!a.coefficients.empty()) c = read_coefficients(a.coefficients);
  const report::InspectReport r = report::inspect_report(data.positions, a.file, c, a.coefficients);
  fmt::print("{}", r.text);
  print_warnings(data.positions.warnings);
  if (!a.json.empty()) {
    write_text_file(a.json, r.json.dump(2) + "\n", a.force);
    fmt::print("wrote {}\n", a.json);
  }
}

}  // namespace

void register_inspect(CLI::App& app) {
  auto args = std::make_shared<InspectArgs>();
  CLI::App* sub = app.add_subcommand(
      "inspect",
      "Per-position mean rates and norms of a positions CSV, samples CSV or PSINS log; "
      "with --coefficients also the indicators sigma and rms");
  sub->add_option("FILE", args->file, "Positions CSV, samples CSV, delimited CSV or an IMU log")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--coefficients", args->coefficients, "Coefficients JSON to compensate with")
      ->check(CLI::ExistingFile);
  args->input.add(*sub);
  args->input.add_max_gap(*sub);
  args->input.add_axes_map(*sub);
  sub->add_option("--json", args->json, "Write the summary as JSON");
  sub->add_flag("--force", args->force, "Overwrite an existing output");
  sub->callback([args] { run(*args); });
}

}  // namespace fogcal::cli
