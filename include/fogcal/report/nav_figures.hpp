/// @file
/// Figures of navigation runs: horizontal positioning error against time, and trajectories
/// East/North relative to an origin.
#pragma once

#include <string>
#include <vector>

#include "fogcal/geo/geodetic.hpp"
#include "fogcal/io/trajectory_log.hpp"
#include "fogcal/nav/metrics.hpp"
#include "fogcal/report/figure.hpp"

namespace fogcal::report {

/// Horizontal positioning error (nmi) over time (h), one series per named run.
Figure position_error_figure(const std::vector<std::string>& names,
                             const std::vector<const nav::PositionErrors*>& errors);
/// Trajectories East/North in m relative to `origin`; the reference first when given.
Figure trajectory_figure(const std::vector<std::string>& names,
                         const std::vector<const TrajectoryLog*>& runs,
                         const TrajectoryLog* reference, const Geodetic& origin);

}  // namespace fogcal::report
