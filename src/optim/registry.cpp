// The optimiser registry (registry.hpp): one entry per method, with the adapter from the common
// MethodOptions to the method's own options. Method-specific parameters not in MethodOptions
// keep their defaults (the paper's where it gives them).
#include "fogcal/optim/registry.hpp"

#include <fmt/format.h>

#include "fogcal/core/error.hpp"
#include "fogcal/optim/levenberg_marquardt.hpp"
#include "fogcal/optim/nafsa.hpp"
#include "fogcal/optim/oafsa.hpp"
#include "fogcal/optim/pagmo_peers.hpp"
#include "fogcal/optim/safsa.hpp"

namespace fogcal::optim {

namespace {

/// The method's options with the budget and the seed of `m`.
template <typename Options>
Options common_options(const MethodOptions& m) {
  Options o;
  o.stop = m.stop;
  o.seed = m.seed;
  return o;
}

OptimResult run_nafsa(const Problem& problem, const MethodOptions& m) {
  auto o = common_options<NafsaOptions>(m);
  o.fish = m.population;
  o.visual = m.visual;
  o.visual_min = m.visual_min;
  o.cf_min = m.cf_min;
  o.cf_max = m.cf_max;
  o.try_number = m.try_number;
  return nafsa(problem, o);
}

OptimResult run_oafsa(const Problem& problem, const MethodOptions& m) {
  auto o = common_options<OafsaOptions>(m);
  o.fish = m.population;
  return oafsa(problem, o);
}

OptimResult run_safsa(const Problem& problem, const MethodOptions& m) {
  auto o = common_options<SafsaOptions>(m);
  o.fish = m.population;
  return safsa(problem, o);
}

OptimResult run_pagmo(const Problem& problem, const MethodOptions& m) {
  auto o = common_options<PagmoOptions>(m);
  o.algorithm = m.method;
  o.population = m.population;
  return pagmo_peer(problem, o);
}

OptimResult run_lm(const Problem& problem, const MethodOptions& m) {
  return levenberg_marquardt(problem, common_options<LevenbergMarquardtOptions>(m));
}

constexpr auto kSwarm = MethodFamily::fish_swarm;
constexpr auto kPagmo = MethodFamily::pagmo;

}  // namespace

const std::vector<MethodInfo>& optimiser_registry() {
  // pagmo's own minimum populations: DE, CMA-ES and xNES need 5 individuals, SADE 7.
  static const std::vector<MethodInfo> registry{
      {"nafsa", "novel fish swarm (paper §2.3): contraction factor, greedy individual, group",
       kSwarm, false, 2, run_nafsa},
      {"oafsa", "optimal fish swarm (paper eqs. 1-3): attenuated Visual/Step, restarts", kSwarm,
       false, 2, run_oafsa},
      {"safsa", "standard fish swarm (Li 2002): prey, swarm, follow", kSwarm, false, 2, run_safsa},
      {"pso", "pagmo2 particle swarm (lbest, constriction)", kPagmo, false, 2, run_pagmo},
      {"de", "pagmo2 differential evolution (rand/1/exp)", kPagmo, false, 5, run_pagmo},
      {"sade", "pagmo2 self-adaptive differential evolution (jDE)", kPagmo, false, 7, run_pagmo},
      {"cmaes", "pagmo2 CMA-ES (force_bounds)", kPagmo, false, 5, run_pagmo},
      {"abc", "pagmo2 artificial bee colony", kPagmo, false, 2, run_pagmo},
      {"gwo", "pagmo2 grey wolf optimiser", kPagmo, false, 2, run_pagmo},
      {"xnes", "pagmo2 exponential natural evolution strategies (force_bounds)", kPagmo, false, 5,
       run_pagmo},
      {"lm", "Ceres Levenberg-Marquardt on the residuals (numeric Jacobian)", MethodFamily::ceres,
       true, 1, run_lm},
  };
  return registry;
}

const MethodInfo& find_method(std::string_view name, std::string_view field) {
  for (const MethodInfo& m : optimiser_registry()) {
    if (m.name == name) return m;
  }
  throw_unknown_name(field, name, method_choices());
}

void require_population(const MethodInfo& method, int population, std::string_view field) {
  if (population < method.min_population) {
    throw_option_error(field, fmt::format("{} needs at least {} individuals, got {}", method.name,
                                          method.min_population, population));
  }
}

std::string method_choices() {
  std::string s;
  for (const MethodInfo& m : optimiser_registry()) {
    if (!s.empty()) s += " | ";
    s += m.name;
  }
  return s;
}

}  // namespace fogcal::optim
