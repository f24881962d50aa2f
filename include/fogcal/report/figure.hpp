/// @file
/// Figures through gnuplot, each written beside the CSV behind it. A `Figure` holds named
/// series (x, y columns; a band holds x, y_low, y_high), text labels and axis settings; a
/// `FigurePage` stacks several figures as panels of one image (gnuplot multiplot).
/// `write_figure` writes `<stem>.csv`, `<stem>.gp` and runs gnuplot to make the image: the
/// path itself, which must end in `.png` or `.svg` (the terminal follows the extension:
/// pngcairo or svg; any other name is refused with InputError, never renamed). Throws
/// InputError when gnuplot is missing or fails, naming the cause: gnuplot not on PATH, its exit
/// status and stderr, or an image it left cut short (gnuplot exits 0 when its writes fail; a
/// PNG must end in IEND, an SVG in </svg>) with the disk full or the file size limit reached.
/// gnuplot runs without a shell (run_output_program), stopped if fogcal is interrupted. Every
/// text (titles, labels, legend entries, file names) goes into the script as a single-quoted
/// gnuplot string (gnuplot_string), so a backquote or a double quote in a title or file name is
/// text, never a shell command.
///
/// Series kinds:
///   lines / points / linespoints   y(x); `color`, `dash`, `line_width`, `point_type`,
///                                  `point_size` as gnuplot lc/dt/lw/pt/ps
///   band                           y_low..y_high filled (gnuplot filledcurves, transparent
///                                  fill of `fill_opacity`); y is not used
///   box plot                       one box per x (`boxes`, Tukey: box q1..q3 with the median,
///                                  whiskers to the furthest value within 1.5 IQR), gnuplot
///                                  candlesticks of width `box_width` (x units); y is not used
/// Non-finite values are written as empty CSV fields (gnuplot skips them).
/// Categorical x axes: `xtics` replaces the numbered tics by labels at given positions.
#pragma once

#include <array>
#include <filesystem>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace fogcal::report {

/// The Okabe-Ito colour-blind-safe palette: black, orange, sky blue, bluish green, yellow,
/// blue, vermillion, reddish purple.
inline constexpr std::array<std::string_view, 8> kOkabeIto = {
    "#000000", "#E69F00", "#56B4E9", "#009E73", "#F0E442", "#0072B2", "#D55E00", "#CC79A7"};

/// Tukey box-plot statistics of one group of values.
struct BoxSummary {
  double q1 = 0.0, median = 0.0, q3 = 0.0;
  double whisker_low = 0.0, whisker_high = 0.0;  ///< furthest values within 1.5 IQR of the box
  std::vector<double> outliers;                  ///< values beyond the whiskers
};
/// The summary of `values` (quartiles of core/quantile.hpp); all zero for no values.
BoxSummary box_summary(std::vector<double> values);

struct Series {
  std::string name;
  std::vector<double> x;
  std::vector<double> y;
  std::string style = "lines";  ///< gnuplot style: lines, points, linespoints
  /// A band when both are given (each as long as x): the area between them, filled.
  std::vector<double> y_low, y_high;
  std::string color;  ///< "#RRGGBB"; empty: gnuplot's own sequence
  int dash = 0;       ///< gnuplot dashtype; 0 = solid
  double line_width = 1.5;
  int point_type = 0;          ///< gnuplot pointtype of points / linespoints; 0: gnuplot's choice
  double point_size = 0.0;     ///< 0: gnuplot's default
  double fill_opacity = 0.25;  ///< band fill, 0..1
  bool in_key = true;          ///< false: drawn without a legend entry
  /// A box plot when given (each at the x of the same index; y, y_low, y_high unused).
  std::vector<BoxSummary> boxes;
  double box_width = 0.5;  ///< x units

  bool is_band() const { return !y_low.empty() || !y_high.empty(); }
  bool is_box() const { return !boxes.empty(); }
};

/// A straight line from (x1, y1) to (x2, y2) in the axes' coordinates (box edges, bounds).
struct LineSegment {
  double x1 = 0.0, y1 = 0.0, x2 = 0.0, y2 = 0.0;
  std::string color;  ///< "#RRGGBB"; empty: grey
  int dash = 0;       ///< gnuplot dashtype; 0 = solid
  double width = 1.0;
};

/// A labelled tic on a categorical axis.
struct Tic {
  double at = 0.0;
  std::string label;
};

/// Text placed at (x, y): in the axes' coordinates, or with `graph` in fractions of the plot
/// area (0..1, gnuplot's graph coordinates).
struct Label {
  std::string text;
  double x = 0.0;
  double y = 0.0;
  std::string color;           ///< "#RRGGBB"; empty: black
  std::string align = "left";  ///< left, center, right
  double dx_char = 0.0;        ///< offset in character widths / heights
  double dy_char = 0.0;
  bool graph = false;
  double font_size = 0.0;  ///< points; 0: the figure's font
};

struct Figure {
  std::string title;
  std::string xlabel;
  std::string ylabel;
  bool log_x = false;
  bool log_y = false;
  bool equal_axes = false;  ///< same scale on both axes (trajectories)
  /// Axis ranges; NaN = chosen by gnuplot.
  double x_min = std::numeric_limits<double>::quiet_NaN();
  double x_max = std::numeric_limits<double>::quiet_NaN();
  double y_min = std::numeric_limits<double>::quiet_NaN();
  double y_max = std::numeric_limits<double>::quiet_NaN();
  std::string key = "outside right top";  ///< gnuplot `set key` arguments
  int width_px = 900;
  int height_px = 600;
  std::vector<Series> series;
  std::vector<Label> labels;
  std::vector<LineSegment> lines;
  std::vector<Tic> xtics;  ///< non-empty: only these labelled tics on x
};

/// Several figures on one image, `columns` per row (gnuplot multiplot). The image size is
/// width_px x height_px; 0 takes the first panel's width and the sum of the rows' heights.
struct FigurePage {
  std::string title;
  std::vector<Figure> panels;
  int columns = 1;
  int width_px = 0;
  int height_px = 0;
};

/// `s` shown as it is in gnuplot's enhanced text: _ ^ { } @ & ~ and \ escaped (names that come
/// from users, such as file stems, so that "stale_preset" is not set as "stale" + subscript).
/// Figure texts are enhanced text otherwise (σ_{min} is a subscript).
std::string gnuplot_literal(std::string_view s);

/// `s` as a single-quoted gnuplot string literal ('' for a quote; line breaks as spaces).
std::string gnuplot_string(std::string_view s);

/// The three files of a figure written for `path` (see the file comment); all empty for an
/// empty path, InputError for a path not ending in .png or .svg.
struct FigureFiles {
  std::filesystem::path csv, script, image;
  /// "wrote IMAGE (data CSV, script GP)" and a newline, for a command's output.
  std::string written() const;
};
FigureFiles figure_files(const std::filesystem::path& path);

/// Writes stem.csv (columns series:x,series:y per series; a band series:x,series:y_low,
/// series:y_high; panels prefixed "p<i>."), stem.gp and the image (figure_files). Refuses to
/// overwrite existing files unless `force`.
void write_figure(const Figure& fig, const std::filesystem::path& path, bool force);
void write_figure(const FigurePage& page, const std::filesystem::path& path, bool force);

/// True when a usable `gnuplot` is on PATH.
bool gnuplot_available();

}  // namespace fogcal::report
