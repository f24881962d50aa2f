// fogcal: FOG triad recalibration without a turntable, judged by navigation.
#include <cstdio>
#include <exception>

#include <fmt/format.h>

#include "cli_options.hpp"
#include "commands.hpp"
#include "fogcal/core/error.hpp"
#include "fogcal/report/build_info.hpp"

namespace {
std::string g_invocation;
}

const std::string& fogcal::cli::invocation() {
  return g_invocation;
}

int main(int argc, char** argv) {
  for (int i = 0; i < argc; ++i) {
    const std::string arg = i == 0 ? std::string("fogcal") : std::string(argv[i]);
    const bool plain = arg.find_first_of(" \t'\"$") == std::string::npos && !arg.empty();
    g_invocation += (i ? " " : "") + (plain ? arg : "'" + arg + "'");
  }
  CLI::App app{
      "fogcal - recalibrate the 12 static error coefficients of a FOG triad from multi-position "
      "static data (MCS-NAFSA, swarms, least squares), and judge them by navigating."};
  app.require_subcommand(1);
  app.set_version_flag("--version", fogcal::report::version_line());
  CLI::App* simulate =
      app.add_subcommand("simulate", "Simulate static multi-position data or a trajectory");
  simulate->require_subcommand(1);
  fogcal::cli::register_simulate_static(*simulate);
  fogcal::cli::register_simulate_trajectory(*simulate);
  fogcal::cli::register_inspect(app);
  fogcal::cli::register_optimise(app);
  fogcal::cli::register_recalibrate(app);
  fogcal::cli::register_mcs(app);
  fogcal::cli::register_navigate(app);
  fogcal::cli::register_judge(app);
  fogcal::cli::register_reproduce(app);
  fogcal::cli::register_allan(app);
  fogcal::cli::register_plan(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // Bad options: one `error:` line naming the option, then a pointer to --help.
    fmt::print(stderr, "error: {}\nrun with --help for the options\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fflush(stdout);
    fmt::print(stderr, "error: {}\n", e.what());
    return 1;
  }
  return fogcal::cli::exit_code();
}
