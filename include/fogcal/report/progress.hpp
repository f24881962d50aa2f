/// @file
/// The one progress reporter of fogcal's long jobs (Monte Carlo studies, the reproduction,
/// navigation, simulation, Allan analyses, calibration). The library's pipelines report
/// progress through callbacks (a fraction of a stage, or runs done of a total); a reporter turns
/// them into text on a stream the caller owns (the CLI passes stderr).
///
/// Modes:
///   bar     on a terminal: one line redrawn in place, "label [#####.....]  45 %  12 s, ETA 15 s",
///           at most every `redraw_s`; finished with a newline when the stage ends.
///   lines   not a terminal (a log file, CI): a plain line "label: 45 % after 12 s, ETA 15 s"
///           at most every `line_interval_s`, and "label: done in 27 s" at the end; no carriage
///           returns.
///   quiet   nothing (`--quiet`).
///   automatic  bar when the stream is a terminal (isatty), else lines.
/// Nothing is written for a stage that ends within `delay_s` (quick jobs stay silent).
///
/// ETA: elapsed * (1 - f) / f for the stage's fraction f, once f > 0.
/// Thread-safe: the callbacks may be called from worker threads (a mutex serialises them).
#pragma once

#include <chrono>
#include <cstdio>
#include <functional>
#include <mutex>
#include <string>
#include <string_view>

#include "fogcal/core/enum_names.hpp"

namespace fogcal::report {

enum class ProgressMode { automatic, bar, lines, quiet };
inline constexpr EnumTable<ProgressMode, 4> kProgressModeNames{{{ProgressMode::automatic, "auto"},
                                                                {ProgressMode::bar, "bar"},
                                                                {ProgressMode::lines, "lines"},
                                                                {ProgressMode::quiet, "quiet"}}};

struct ProgressOptions {
  ProgressMode mode = ProgressMode::automatic;
  double delay_s = 1.0;           ///< silent for stages shorter than this
  double redraw_s = 0.1;          ///< bar: least time between redraws
  double line_interval_s = 10.0;  ///< lines: least time between lines
  int width = 30;                 ///< bar: characters between the brackets
};

/// "12 s", "3 min 05 s", "1 h 02 min" (for ETAs and elapsed times).
std::string format_duration(double seconds);

class ProgressReporter {
 public:
  /// Writes to `out` (nullptr: nothing). The mode `automatic` is resolved here.
  explicit ProgressReporter(std::FILE* out, ProgressOptions options = {});
  ~ProgressReporter();
  ProgressReporter(const ProgressReporter&) = delete;
  ProgressReporter& operator=(const ProgressReporter&) = delete;

  /// The resolved mode (never automatic).
  ProgressMode mode() const { return mode_; }

  /// Starts a stage (ends the previous one). Stages of the same name continue.
  void stage(std::string_view label);
  /// The current stage's fraction, 0..1 (clamped).
  void update(double fraction);
  /// Starts or continues stage `label` and sets its fraction.
  void update(std::string_view label, double fraction);
  /// Ends the current stage ("done in ..." in lines mode, the newline of a bar).
  void finish();

  /// Callbacks for the library's progress signatures, bound to this reporter.
  std::function<void(double)> fraction(std::string label);
  std::function<void(int, int)> counter(std::string label);
  std::function<void(const std::string&, double)> staged();
  std::function<void(const std::string&, int, int)> staged_counter();

 private:
  void begin_locked(std::string_view label);
  void draw_locked(bool force);
  void end_locked();
  double elapsed_s() const;

  std::FILE* out_;
  ProgressOptions options_;
  ProgressMode mode_;
  std::mutex mutex_;
  std::string label_;
  bool active_ = false;
  bool shown_ = false;
  double fraction_ = 0.0;
  std::chrono::steady_clock::time_point start_;
  double last_draw_s_ = -1e300;
};

}  // namespace fogcal::report
