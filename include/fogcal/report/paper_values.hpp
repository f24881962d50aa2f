/// @file
/// The numbers printed in the source paper (Sensors 2015, 15(5):10547; shared/spec/
/// reproduction.md), to set beside fogcal's measurements. Never used as inputs or targets,
/// except the Table 3 preset column, which is the paper's truth for the simulated study.
#pragma once

#include <array>
#include <string_view>

#include "fogcal/model/coefficients.hpp"

namespace fogcal::report::paper {

/// Table 3, MCS-NAFSA means, canonical order (Kgx..Kgz, wxo..wzo, Egxy..Egzy).
inline constexpr std::array<double, kNumCoefficients> kTable3Mean = {
    643.50374138, 645.62855074, 645.17586147, 0.01565329, 0.03217083, 0.02790215,
    0.00099161,   0.00010730,   -0.00037021,  0.00014061, 0.00010533, -0.00041614};
/// Table 3, MCS-NAFSA standard deviations, canonical order.
inline constexpr std::array<double, kNumCoefficients> kTable3Std = {
    0.01464,  0.01458,  0.01422,  0.001632, 0.001369, 0.001780,
    2.792e-5, 3.155e-5, 3.069e-5, 2.924e-5, 3.026e-5, 3.176e-5};

/// Figure 4: SAFSA's final indicator identifying K, (deg/h)^2.
inline constexpr double kFigure4SafsaFinal = 0.002584;

/// Table 3: the number of Monte Carlo runs behind the paper's means and spreads.
inline constexpr int kTable3Runs = 100;

/// Tables 5 and 6 per coefficient set, keyed by the set's name in fogcal's reports
/// ("conventional" is the paper's turntable calibration).
struct NavigationRow {
  std::string_view set;
  double table5_nmi;      ///< 24 h static positioning error, nmi
  double table6_north_m;  ///< lake run end-point North error, m
  double table6_east_m;   ///< lake run end-point East error, m
};
inline constexpr std::array<NavigationRow, 3> kNavigation = {{
    {"conventional", 4.4895, 5.1154, 20.0253},
    {"OAFSA", 4.4988, 5.2131, 20.3580},
    {"NAFSA", 4.2550, 5.0134, 8.1689},
}};

/// The paper's row for a set, nullptr when the paper has none (LM, stale preset, truth).
constexpr const NavigationRow* navigation_row(std::string_view set) {
  for (const auto& r : kNavigation) {
    if (r.set == set) return &r;
  }
  return nullptr;
}

}  // namespace fogcal::report::paper
