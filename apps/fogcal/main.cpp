// fogcal: FOG triad recalibration without a turntable, judged by navigation.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "cli_options.hpp"
#include "commands.hpp"
#include "fogcal/core/error.hpp"
#include "fogcal/core/input_file.hpp"
#include "fogcal/core/output_file.hpp"
#include "fogcal/report/build_info.hpp"

namespace {

constexpr const char* kExitCodes =
    "Exit codes: 0 done; 1 internal error (a bug, please report it); 2 usage (unknown command or "
    "flag); 3 done with warnings under --strict; 4 bad input file or data; 5 option out of range.";

/// `fogcal foo`: CLI11 would say "A subcommand is required"; name the unknown command instead.
bool unknown_command(const CLI::App& app, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') return false;
  for (const CLI::App* sub : app.get_subcommands({})) {
    if (sub->get_name() == argv[1]) return false;
  }
  std::string names;
  for (const CLI::App* sub : app.get_subcommands({})) {
    names += (names.empty() ? "" : ", ") + sub->get_name();
  }
  fmt::print(stderr, "error: unknown command '{}'; the commands are {} (run with --help)\n",
             argv[1], names);
  return true;
}

/// Every --seed is a non-negative integer: CLI11 would wrap "-1" into 2^64 - 1.
void check_seeds(CLI::App& app) {
  static const CLI::Validator kSeed(
      [](std::string& text) {
        const bool digits =
            !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
        return digits ? std::string() : "'" + text + "' is not a seed (an integer 0 .. 2^64-1)";
      },
      "UINT");
  if (CLI::Option* seed = app.get_option_no_throw("--seed")) seed->check(kSeed);
  for (CLI::App* sub : app.get_subcommands({})) check_seeds(*sub);
}

/// An output named "" (`--out ""`) would silently write nothing: refused, naming the flag.
void check_output_names(CLI::App& app) {
  static const CLI::Validator kName(
      [](std::string& text) {
        return text.empty() ? std::string("an empty name; give a file or folder name")
                            : std::string();
      },
      "NAME");
  for (const char* flag : {"--out", "--json", "--table", "--plot", "--plots", "--csv", "--truth"}) {
    CLI::Option* o = app.get_option_no_throw(flag);
    if (o != nullptr && o->get_type_size() > 0) o->check(kName);
  }
  for (CLI::App* sub : app.get_subcommands({})) check_output_names(*sub);
}

std::string g_invocation;

/// The sub-command that ran (the deepest one parsed: `simulate static`, not `simulate`).
const CLI::App* active_command(const CLI::App& app) {
  for (const CLI::App* sub : app.get_subcommands()) return active_command(*sub);
  return &app;
}

/// Library fields whose flag is not their name with '-' for '_' and the unit suffix dropped.
constexpr std::pair<std::string_view, std::string_view> kFieldFlags[] = {
    {"site.h_m", "--height"},
    {"site.lat_deg", "--lat"},
    {"site", "--lat"},
    {"attitudes", "--positions"},
    {"coefficients", "--coefficients"},
    {"initial_position.lat_deg", "--position"},
    {"initial_position.lon_deg", "--position"},
    {"initial_position.h_m", "--position"},
    {"max_evaluations", "--max-evals"},
    {"noise.arw_deg_rth", "--arw"},
    {"noise.rrw_dph_rth", "--rrw"},
    {"accel.vrw_ug_rthz", "--vrw"},
    {"static.window_s", "--static-window"},
    {"static.threshold_sigma", "--static-threshold"},
    {"report.fit_tau_min_s", "--fit-tau-min"},
    {"nafsa.visual_floor", "--visual-floor"},
};

/// The flag a library field came from, when the user typed it on this command line; empty
/// otherwise (the value came from a file or a default, and the field's own name is the right one).
std::string flag_of_field(const CLI::App& cmd, std::string_view field) {
  std::vector<std::string> candidates;
  for (const auto& [f, flag] : kFieldFlags) {
    if (f == field) candidates.emplace_back(flag);
  }
  const std::size_t listed = candidates.size();
  std::string last(
      field.substr(field.rfind('.') == std::string_view::npos ? 0 : field.rfind('.') + 1));
  auto dashed = [](std::string s) {
    std::replace(s.begin(), s.end(), '_', '-');
    return "--" + s;
  };
  candidates.push_back(dashed(last));
  // The unit suffixes the library's field names carry and the flags do not.
  for (std::string_view unit : {"_deg_rth", "_dph_rth", "_ug_rthz", "_s", "_m", "_hz", "_deg",
                                "_dph", "_ppm", "_ug", "_arcsec", "_mps2", "_dps", "_h"}) {
    if (last.size() > unit.size() && last.ends_with(unit)) {
      candidates.push_back(dashed(last.substr(0, last.size() - unit.size())));
    }
  }
  // A listed field names its flag whenever the command has it (a required value not given);
  // a guessed one only when the user typed the flag (else the value came from a file).
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const CLI::Option* opt = cmd.get_option_no_throw(candidates[i]);
    if (opt != nullptr && (opt->count() > 0 || i < listed)) return candidates[i];
  }
  return {};
}

/// "option 'dwell_s': ..." -> "option '--dwell': ..." when the user typed --dwell.
std::string as_typed(const CLI::App& app, const std::string& message) {
  constexpr std::string_view kHead = "option '";
  if (!message.starts_with(kHead)) return message;
  const std::size_t end = message.find('\'', kHead.size());
  if (end == std::string::npos) return message;
  const std::string field = message.substr(kHead.size(), end - kHead.size());
  const std::string flag = flag_of_field(*active_command(app), field);
  return flag.empty() ? message : std::string(kHead) + flag + message.substr(end);
}

}  // namespace

const std::string& fogcal::cli::invocation() {
  return g_invocation;
}

int main(int argc, char** argv) {
  // Before any thread: an interrupt removes what the command staged and leaves nothing half-done.
  fogcal::remove_outputs_on_signals();
  for (int i = 0; i < argc; ++i) {
    const std::string arg = i == 0 ? std::string("fogcal") : std::string(argv[i]);
    const bool plain = arg.find_first_of(" \t'\"$") == std::string::npos && !arg.empty();
    g_invocation += (i ? " " : "") + (plain ? arg : "'" + arg + "'");
  }
  CLI::App app{
      "fogcal - recalibrate the 12 static error coefficients of a FOG triad from multi-position "
      "static data (MCS-NAFSA, swarms, least squares), and judge them by navigating."};
  app.require_subcommand(1);
  app.fallthrough();
  app.footer(kExitCodes);
  double max_input_gib = static_cast<double>(fogcal::kDefaultMaxInputBytes >> 30);
  app.add_option("--max-input-gib", max_input_gib,
                 "Largest input file read, GiB (a guard against reading devices or wrong files)")
      ->check(CLI::Range(1e-6, 1e6))
      ->capture_default_str();
  app.parse_complete_callback([&max_input_gib] {
    fogcal::set_max_input_bytes(static_cast<std::uintmax_t>(max_input_gib * (1u << 30)));
  });
  app.set_version_flag("--version", fogcal::report::version_line());
  CLI::App* simulate =
      app.add_subcommand("simulate", "Simulate static multi-position data or a trajectory");
  simulate->require_subcommand(1);
  fogcal::cli::register_simulate_static(*simulate);
  fogcal::cli::register_simulate_trajectory(*simulate);
  fogcal::cli::register_inspect(app);
  fogcal::cli::register_optimise(app);
  fogcal::cli::register_recalibrate(app);
  fogcal::cli::register_calibrate(app);
  fogcal::cli::register_mcs(app);
  fogcal::cli::register_navigate(app);
  fogcal::cli::register_judge(app);
  fogcal::cli::register_reproduce(app);
  fogcal::cli::register_allan(app);
  fogcal::cli::register_plan(app);
  check_seeds(app);
  check_output_names(app);
  if (unknown_command(app, argc, argv)) return fogcal::exit_codes::usage;
  try {
    // Every output of the command is staged and renamed into place only when it succeeded.
    fogcal::OutputTransaction outputs;
    app.parse(argc, argv);
    outputs.commit();
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // Bad options: one `error:` line naming the option as typed. A named input file that does
    // not exist (CLI::ExistingFile) is an input that cannot be used: exit 4, not an option.
    const std::string what = e.what();
    const bool bad_value = dynamic_cast<const CLI::ValidationError*>(&e) != nullptr ||
                           dynamic_cast<const CLI::ConversionError*>(&e) != nullptr;
    const bool missing_file =
        bad_value && (what.find("File does not exist") != std::string::npos ||
                      what.find("is actually a directory") != std::string::npos);
    fmt::print(stderr, "error: {}{}\n", what,
               missing_file ? "" : " (run with --help for the options)");
    if (missing_file) return fogcal::exit_codes::input;
    return bad_value ? fogcal::exit_codes::option : fogcal::exit_codes::usage;
  } catch (const fogcal::InputError& e) {
    std::fflush(stdout);
    fmt::print(stderr, "error: {}\n", e.what());
    return fogcal::exit_codes::input;
  } catch (const fogcal::OptionError& e) {
    std::fflush(stdout);
    fmt::print(stderr, "error: {}\n", as_typed(app, e.what()));
    return fogcal::exit_codes::option;
  } catch (const std::exception& e) {
    std::fflush(stdout);
    fmt::print(stderr, "error: internal: {}\n", e.what());
    return fogcal::exit_codes::internal;
  }
  return fogcal::cli::exit_code();
}
