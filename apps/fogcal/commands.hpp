// The fogcal CLI: one file per sub-command, each registering itself on the CLI11 app. The CLI
// is thin: it parses options, calls the library and prints; the library never prints.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace fogcal::cli {

/// The command line as typed (program name and arguments), for report stamps.
const std::string& invocation();

void register_simulate_static(CLI::App& simulate);
void register_simulate_trajectory(CLI::App& simulate);
void register_inspect(CLI::App& app);
void register_optimise(CLI::App& app);
void register_recalibrate(CLI::App& app);
void register_calibrate(CLI::App& app);
void register_mcs(CLI::App& app);
void register_navigate(CLI::App& app);
void register_judge(CLI::App& app);
void register_reproduce(CLI::App& app);
void register_allan(CLI::App& app);
void register_plan(CLI::App& app);

}  // namespace fogcal::cli
