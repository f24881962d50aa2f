/// @file
/// Optimal artificial fish swarm algorithm, "OAFSA" (paper eqs. 1-3; algorithms.md §4): SAFSA's
/// behaviours (safsa.hpp) with Visual and Step attenuated from their initial values, evaluated
/// from the initial values (not recursively):
///
///   lambda(G) = exp(-30 (G / Gmax)^s)        (eq. 1, s integer > 1, default 5)
///   Visual(G) = Visual0 lambda(G) + Visual_min (eq. 2)
///   Step(G)   = Step0   lambda(G) + Step_min   (eq. 3)
///
/// G / Gmax is the progress through the budget **[choice]**: iteration / max_iterations, or
/// evaluations / max_evaluations when only an evaluation budget is set (the larger when both).
///
/// Secondary initialisation (paper §2.2, done by hand in its Figure 4), automated **[choice]**:
/// when the current swarm's best has not improved on the stored best for `reinit_patience`
/// iterations (automatic mode, at most `max_reinits` times) or at iteration `reinit_iteration`
/// (fixed mode, once): keep the best point, multiply Visual0 and Step0 by `reinit_scale`, draw a
/// new swarm uniformly within the new Visual0 around the stored best (one fish *at* it), and
/// restart the schedule over the remaining budget: G / Gmax -> (p - p0) / (1 - p0).
///
/// The schedule and the secondary initialisation are in oafsa.cpp (declared in
/// src/optim/detail/oafsa_behaviours.hpp), on top of SAFSA's behaviours (safsa.cpp).
#pragma once

#include <cstdint>
#include <string_view>

#include "fogcal/core/enum_names.hpp"
#include "fogcal/optim/problem.hpp"

namespace fogcal::optim {

enum class SecondaryInit { off, automatic, at_iteration };
inline constexpr EnumTable<SecondaryInit, 3> kSecondaryInitNames{
    {{SecondaryInit::off, "off"},
     {SecondaryInit::automatic, "auto"},
     {SecondaryInit::at_iteration, "fixed"}}};
inline std::string_view to_string(SecondaryInit m) {
  return enum_name(kSecondaryInitNames, m);
}
/// "off" | "auto" | "fixed"; OptionError naming `field` otherwise.
inline SecondaryInit parse_secondary_init(std::string_view text,
                                          std::string_view field = "secondary_init") {
  return parse_enum(kSecondaryInitNames, text, field);
}

struct OafsaOptions {
  int fish = 50;
  /// Visual0 and Step0, scaled units (1 = the box half-width).
  double visual0 = 1.0;
  double step0 = 0.5;
  /// Floors added after attenuation (eqs. 2-3), scaled units.
  double visual_min = 1e-6;
  double step_min = 1e-7;
  /// Exponent s of the attenuation (eq. 1), integer > 1.
  int attenuation_exponent = 5;
  double crowd_factor = 0.618;
  int try_number = 5;

  SecondaryInit secondary_init = SecondaryInit::automatic;
  int reinit_patience = 5;    ///< automatic: iterations without improvement (k)
  int max_reinits = 1;        ///< automatic: at most R re-initialisations
  int reinit_iteration = 30;  ///< at_iteration: the iteration after which to re-initialise
  double reinit_scale = 0.1;  ///< Visual0, Step0 multiplied by this at each re-initialisation

  StopCriteria stop{.max_evaluations = 0, .max_iterations = 60};
  std::uint64_t seed = 1;

  void validate() const;  ///< OptionError naming the field
};

/// Runs OAFSA. Deterministic for a given seed.
OptimResult oafsa(const Problem& problem, const OafsaOptions& options);

}  // namespace fogcal::optim
