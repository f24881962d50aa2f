// The progress flag every long command shares: --quiet, else the reporter of
// report/progress.hpp on stderr (a bar on a terminal, plain periodic lines otherwise).
#pragma once

#include <cstdio>

#include <CLI/CLI.hpp>

#include "fogcal/report/progress.hpp"

namespace fogcal::cli {

struct ProgressFlags {
  bool quiet = false;
  void add(CLI::App& app) {
    app.add_flag("--quiet", quiet,
                 "No progress on stderr (default: a bar with ETA on a terminal, a plain line "
                 "every 10 s otherwise)");
  }
  report::ProgressOptions options() const {
    report::ProgressOptions o;
    if (quiet) o.mode = report::ProgressMode::quiet;
    return o;
  }
};

}  // namespace fogcal::cli
