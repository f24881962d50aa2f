#include "fogcal/optim/optimiser.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "fogcal/core/error.hpp"
#include "fogcal/optim/levenberg_marquardt.hpp"
#include "fogcal/optim/nafsa.hpp"
#include "fogcal/optim/oafsa.hpp"
#include "fogcal/optim/pagmo_peers.hpp"
#include "fogcal/optim/safsa.hpp"

namespace fogcal::optim {

std::vector<std::string> available_methods() {
  std::vector<std::string> m{"nafsa", "oafsa", "safsa"};
  for (auto& a : pagmo_algorithms()) m.push_back(a);
  m.emplace_back("lm");
  return m;
}

std::vector<std::string> available_methods(const Problem& problem) {
  auto m = available_methods();
  if (!problem.has_residuals()) m.pop_back();
  return m;
}

void MethodOptions::validate() const {
  const auto names = available_methods();
  if (std::find(names.begin(), names.end(), method) == names.end()) {
    throw_option_error(
        "method", fmt::format("unknown method '{}'; known: {}", method, fmt::join(names, ", ")));
  }
  if (population < 2)
    throw_option_error("population", fmt::format("{} must be at least 2", population));
  stop.validate();
}

OptimResult optimise(const Problem& problem, const MethodOptions& options) {
  options.validate();
  if (options.method == "nafsa") {
    NafsaOptions o;
    o.fish = options.population;
    o.visual = options.visual;
    o.cf_min = options.cf_min;
    o.cf_max = options.cf_max;
    o.visual_min = options.visual_min;
    o.try_number = options.try_number;
    o.stop = options.stop;
    o.seed = options.seed;
    return nafsa(problem, o);
  }
  if (options.method == "oafsa") {
    OafsaOptions o;
    o.fish = options.population;
    o.stop = options.stop;
    o.seed = options.seed;
    return oafsa(problem, o);
  }
  if (options.method == "safsa") {
    SafsaOptions o;
    o.fish = options.population;
    o.stop = options.stop;
    o.seed = options.seed;
    return safsa(problem, o);
  }
  if (options.method == "lm") {
    LevenbergMarquardtOptions o;
    o.stop = options.stop;
    o.seed = options.seed;
    return levenberg_marquardt(problem, o);
  }
  PagmoOptions o;
  o.algorithm = options.method;
  o.population = options.population;
  o.stop = options.stop;
  o.seed = options.seed;
  return pagmo_peer(problem, o);
}

}  // namespace fogcal::optim
