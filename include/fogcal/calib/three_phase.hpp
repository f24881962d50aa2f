/// @file
/// MCS-NAFSA's three-phase cyclic identification (paper §3.3, algorithms.md §7), for any
/// optimiser of the library (optim::optimise by name; NAFSA by default).
///
/// A cycle runs three phases in the paper's order: K (3), then w0 (3), then E (6). Each phase
/// minimises the indicator (sigma, paper eq. 14, or rms) over its own category inside the box
/// preset +- half-width (calib/prior.hpp: the paper's Table 1, or a stated prior), with the
/// other two categories held at their current values; fish start uniform in the box and
/// NAFSA's initial Visual is the box half-width. Cycles repeat until the indicator falls below
/// `target` (paper: 1e-8), the cycle cap, or a cycle that improves the indicator by less than
/// `cycle_tolerance` (relative; the paper's "successive results stop changing").
///
/// A phase result replaces the current values only when it does not raise the indicator
/// [choice]: later cycles start their swarms afresh in the box, and a worse draw must not undo
/// an earlier phase.
///
/// Joint variant [choice]: one swarm over the 9 observable combinations at once
/// (calib/gauge.hpp: K, w0 and the sums Egij + Egji; the antisymmetric parts held at the
/// preset), box preset +- the same half-widths (sums: +- (h_ij + h_ji)).
///
/// After the run, every estimated coefficient within 1 % of its box edge is flagged
/// (`at_bound`): the box, not the data, decided it.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "fogcal/calib/prior.hpp"
#include "fogcal/core/enum_names.hpp"
#include "fogcal/model/coefficients.hpp"
#include "fogcal/model/indicator.hpp"
#include "fogcal/model/static_positions.hpp"
#include "fogcal/optim/optimiser.hpp"

namespace fogcal::calib {

enum class PhaseMode { paper, joint };
inline constexpr EnumTable<PhaseMode, 2> kPhaseModeNames{
    {{PhaseMode::paper, "paper"}, {PhaseMode::joint, "joint"}}};
inline std::string_view to_string(PhaseMode m) {
  return enum_name(kPhaseModeNames, m);
}

/// Settings of one phase (one category): the paper's 50 fish and 60 iterations.
struct PhaseSettings {
  int fish = 50;
  int iterations = 60;
};

/// NAFSA's knobs (paper §2.3, algorithms.md §5): the paper's CF in [1e-6, 0.999999] shrinks
/// Visual by ~e per iteration; a Visual floor (as a fraction of the box half-width, 0 = the
/// paper) keeps the individual behaviour exploring at the price of the final precision.
struct NafsaKnobs {
  double cf_min = 1e-6;       ///< the paper's
  double cf_max = 0.999999;   ///< the paper's
  double visual_floor = 0.0;  ///< fraction of the box half-width, [0, 1)
  int try_number = 3;         ///< individual-behaviour attempts [choice: the paper gives none]
  void validate() const;      ///< OptionError naming the field
};

struct ThreePhaseOptions {
  std::string method = "nafsa";  ///< any name optim::optimise accepts (not "lm")
  IndicatorKind indicator = IndicatorKind::sigma;
  PhaseMode mode = PhaseMode::paper;
  /// The search box: the paper's Table 1 by default (this struct reproduces the paper), or the
  /// stated prior.
  BoxKind box = BoxKind::paper;
  Prior prior;
  std::array<PhaseSettings, 3> phases{};  ///< K, w0, E
  int joint_iterations = 180;  ///< joint mode: iterations per cycle (= one paper cycle's 3 x 60)
  int joint_fish = 50;
  NafsaKnobs nafsa;
  int max_cycles = 3;
  double target = 1e-8;           ///< paper §3.3.2: stop when the indicator < 1e-8
  double cycle_tolerance = 1e-6;  ///< relative improvement per cycle below which cycles stop
  std::uint64_t seed = 1;         ///< phase seeds derive from it (cycle, phase)
  bool keep_logs = true;          ///< keep every phase's convergence log (Fig. 4)
  void validate() const;          ///< OptionError naming the field
};

/// One phase as run.
struct PhaseRecord {
  int cycle = 0;                               ///< 0-based
  Category category = Category::scale_factor;  ///< joint mode: scale_factor (all)
  bool joint = false;
  bool accepted = false;  ///< the result replaced the current values
  double indicator_before = 0.0;
  double indicator_after = 0.0;  ///< the optimiser's best
  optim::OptimResult result;     ///< best x, evaluations, stop reason, log (if kept)
};

struct ThreePhaseResult {
  Coefficients coefficients;
  std::string method;
  IndicatorKind indicator = IndicatorKind::sigma;
  PhaseMode mode = PhaseMode::paper;
  double indicator_value = 0.0;   ///< at `coefficients`
  double indicator_preset = 0.0;  ///< at the preset
  int cycles = 0;
  std::int64_t evaluations = 0;
  std::string stop;  ///< "target" | "max_cycles" | "cycle_tolerance"
  std::vector<PhaseRecord> phases;
  /// Box half-width per coefficient (canonical order) and the coefficients the box held: within
  /// 1 % of the half-width from an edge (joint mode: a misalignment whose sum is).
  std::array<double, kNumCoefficients> half_widths{};
  std::array<bool, kNumCoefficients> at_bound{};
  std::string summary() const;
};

/// The search box of a category: preset +- half-width (calib/prior.hpp).
optim::Bounds phase_bounds(const Coefficients& preset, Category c,
                           const ThreePhaseOptions& options);

/// Runs the cyclic identification on `data` from `preset`. InputError for unusable data.
ThreePhaseResult recalibrate_three_phase(const StaticPositions& data, const Coefficients& preset,
                                         const ThreePhaseOptions& options = {});

}  // namespace fogcal::calib
