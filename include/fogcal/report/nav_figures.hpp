/// @file
/// Figures of navigation runs (`fogcal navigate --plot`): the North, East and horizontal
/// positioning errors against time, one line per coefficient set, and the trajectories
/// East/North relative to the start beside the reference.
///
/// The trajectory panel keeps one scale on both axes but a square window around the track
/// (the shorter extent padded), so a long thin track is not squashed into a strip; axes in m,
/// or km beyond 5 km.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "fogcal/geo/geodetic.hpp"
#include "fogcal/io/trajectory_log.hpp"
#include "fogcal/judge/log_verdict.hpp"
#include "fogcal/nav/metrics.hpp"
#include "fogcal/report/figure.hpp"

namespace fogcal::report {

/// North, East and horizontal error (m; nmi for runs longer than 3 h) against time (min; h
/// beyond 3 h), one series per named run, three panels.
FigurePage position_error_figure(const std::vector<std::string>& names,
                                 const std::vector<const nav::PositionErrors*>& errors);
/// Trajectories East/North relative to `origin`; the reference first when given.
Figure trajectory_figure(const std::vector<std::string>& names,
                         const std::vector<const TrajectoryLog*>& runs,
                         const TrajectoryLog* reference, const Geodetic& origin);

/// The images `navigate --plot PATH` writes: the errors at PATH (PATH.png unless it ends in
/// .png or .svg) and, with a reference, the trajectories at <stem>_trajectory.<same ext>.
struct NavigatePlotPaths {
  std::filesystem::path errors, trajectory;
  /// The images of both figures (each also writes its .csv and .gp beside it).
  std::vector<std::string> images(bool with_trajectory) const;
};
NavigatePlotPaths navigate_plot_paths(const std::filesystem::path& plot);

/// `navigate --plot`: the error figure of every run of `v` (named after `sets`, the identity
/// run "identity") and, with a reference, the trajectory figure; returns the images written.
std::vector<std::filesystem::path> write_navigate_figures(
    const judge::LogVerdict& v, const std::vector<judge::CoefficientSet>& sets,
    const TrajectoryLog* reference, const NavigatePlotPaths& paths, bool force);

}  // namespace fogcal::report
