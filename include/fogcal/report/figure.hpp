/// @file
/// Figures as PNG through gnuplot, each written beside the CSV behind it. A `Figure` holds
/// named series (x, y columns); `write_figure` writes `<stem>.csv`, `<stem>.gp` and runs
/// gnuplot to make `<stem>.png`. Throws InputError when gnuplot is missing or fails.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace fogcal::report {

struct Series {
  std::string name;
  std::vector<double> x;
  std::vector<double> y;
  std::string style = "lines";  ///< gnuplot style: lines, points, linespoints
};

struct Figure {
  std::string title;
  std::string xlabel;
  std::string ylabel;
  bool log_y = false;
  bool equal_axes = false;  ///< same scale on both axes (trajectories)
  int width_px = 900;
  int height_px = 600;
  std::vector<Series> series;
  std::vector<std::string> extra_commands;  ///< raw gnuplot lines (e.g. arrows), optional
};

/// Writes stem.csv (columns series:x,series:y per series), stem.gp and stem.png.
/// Refuses to overwrite existing files unless `force`.
void write_figure(const Figure& fig, const std::filesystem::path& stem, bool force);

/// True when a usable `gnuplot` is on PATH.
bool gnuplot_available();

}  // namespace fogcal::report
