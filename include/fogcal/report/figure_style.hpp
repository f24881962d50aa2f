/// @file
/// One colour and one marker per method or coefficient set, the same in every figure
/// (Okabe-Ito colours, colour-blind safe; a marker shape too, so that grey-scale prints and
/// colour-blind readers can tell them apart). Names match case-insensitively; the turntable
/// method and the navigation set "conventional" (the paper's turntable calibration) share one
/// style.
#pragma once

#include <string>
#include <string_view>

#include "fogcal/report/figure.hpp"

namespace fogcal::report {

struct MethodStyle {
  std::string label;        ///< as shown in legends
  std::string short_label;  ///< axis tics (e.g. "turntable")
  std::string color;        ///< "#RRGGBB"
  int point_type = 7;       ///< gnuplot filled marker
  int open_point_type = 6;  ///< the same shape, open (estimates held by a search box)
  int dash = 0;             ///< line dash type (0 solid)
};

/// The style of `name` (an unknown name, e.g. a user's file stem, gets a palette colour and a
/// marker of its own, and its labels are the name escaped for gnuplot's enhanced text).
MethodStyle method_style(std::string_view name);

/// Applies the style to a series (colour, marker, dash; `open` for the open marker).
void apply_style(Series& s, std::string_view name, bool open = false);

}  // namespace fogcal::report
