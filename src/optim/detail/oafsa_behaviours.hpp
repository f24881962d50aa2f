/// @file
/// OAFSA's own parts (oafsa.hpp has the maths; implemented in oafsa.cpp), internal: the
/// attenuation schedule and the secondary initialisation, on top of SAFSA's behaviours.
#pragma once

#include "optim/detail/safsa_behaviours.hpp"

namespace fogcal::optim::detail::oafsa {

/// eq. 1: lambda = exp(-30 t^s), t = G / Gmax in [0, 1].
double attenuation(double t, int s);
/// eqs. 2-3: value0 * lambda + floor.
double attenuated(double value0, double lambda, double floor);
/// Secondary initialisation: fish 0 at the stored best (tracker.best_x, its known value, not
/// re-evaluated), the others uniform within visual0 (scaled) around it, clipped and evaluated.
void secondary_initialisation(safsa::Context& ctx, safsa::FishSwarm& s, double visual0);

}  // namespace fogcal::optim::detail::oafsa
