/// @file
/// Is the log static? The Allan deviation of a log that moves measures the motion, not the
/// sensor, so `fogcal allan` refuses a log in which a gyro moves.
///
/// Method [choice]: the series is cut into windows of w samples (window_s, shortened so that
/// there are at least `min_windows`; the last window takes the remainder). Per gyro axis, each
/// window gives its mean; the log's reference is the median m of the window means and its
/// robust spread s = max(1.4826 MAD(window means), 1e-9 |m|) (the second term only keeps an
/// exactly constant series from failing on rounding). A window *departs* when
/// |mean - m| > threshold_sigma * s on any checked gyro axis; the log is static when no window
/// departs. A departure is a level change that lasts a window (a rotation, a tilt, a turn-on
/// transient). Not seen: a quick motion that returns to the same attitude within one window
/// (its mean changes little), and a log that moves during more than half of its windows (the
/// median then follows the motion). A slow wander that is part of the sensor noise (bias
/// instability, rate random walk) widens the spread with it; a rate random walk that dominates
/// the window means over a long log can still exceed 8 spreads now and then: raise
/// threshold_sigma (`--static-threshold`) after looking at the plot.
///
/// Checked axes: the analysed gyro axes, or all three when only accelerometers are analysed
/// (an accelerometer on a moving mount measures the motion too). Why not the static-segment
/// detector of io/static_segments.hpp: it wants an n x 3 matrix (a second copy of the gyro
/// data) and judges window-to-window steps, built for multi-position logs; here one segment is
/// expected and a slow drift between windows is part of the noise being measured.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "fogcal/io/allan_input.hpp"

namespace fogcal::report {

struct StaticCheckOptions {
  double window_s = 10.0;  ///< window length, s (shortened for short logs)
  int min_windows = 10;    ///< at least this many windows
  int min_window_samples = 10;
  double threshold_sigma = 8.0;  ///< departure threshold in robust spreads

  /// OptionError naming the field ("static.window_s", ...).
  void validate() const;
  /// The fewest samples a log may have: min_windows * min_window_samples.
  std::size_t min_samples() const;
};

/// A run of consecutive departing windows.
struct StaticDeparture {
  double t_begin_s = 0.0, t_end_s = 0.0;  ///< log time of the first window's start / last's end
  std::size_t windows = 0;
  std::string axes;                ///< departing axes, e.g. "gx,gy"
  double largest_departure = 0.0;  ///< the largest |mean - median| in it, gyro unit
  std::string largest_axis;
};

struct StaticCheckResult {
  double window_s = 0.0;
  std::size_t window_samples = 0;
  std::size_t windows = 0;
  std::array<bool, 3> checked{};  ///< gx, gy, gz
  std::array<double, 3> median{}, spread{}, threshold{};
  std::vector<StaticDeparture> departures;
  std::size_t departing_windows = 0;
  std::string unit;  ///< gyro unit of median, spread, threshold

  bool is_static() const { return departures.empty(); }
  /// "static: 184 windows of 10 s, thresholds gx 0.41, ... deg/h" or where it moves.
  std::string summary() const;
};

/// The check on an input (its rate series of the checked axes must have been read).
/// InputError when the input is shorter than options.min_samples().
StaticCheckResult check_static(const AllanInput& input, const StaticCheckOptions& options = {});

}  // namespace fogcal::report
