// The swarm estimators' flags, shared by `recalibrate` and `mcs`: indicator, phases, search box
// and its prior, the cycle cap and (optionally) NAFSA's knobs, bound into ThreePhaseOptions.
#pragma once

#include <CLI/CLI.hpp>

#include "fogcal/calib/three_phase.hpp"

namespace fogcal::cli {

/// Registers --indicator, --phases, --box, --prior FILE (read when parsed), --max-cycles and,
/// with `nafsa_knobs`, --cf-min, --cf-max, --visual-floor, --try-number, all bound into `tp`.
void add_swarm_flags(CLI::App& app, calib::ThreePhaseOptions& tp, bool nafsa_knobs);

/// After a file (an mcs scenario) has set `to`: each of these flags given on the command line
/// wins, its value taken from `given` (the options the flags were bound into).
void apply_given_swarm_flags(const CLI::App& app, const calib::ThreePhaseOptions& given,
                             calib::ThreePhaseOptions& to);

}  // namespace fogcal::cli
