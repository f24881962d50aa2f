#include "fogcal/optim/optimiser.hpp"

#include "fogcal/optim/registry.hpp"

namespace fogcal::optim {

std::vector<std::string> available_methods() {
  std::vector<std::string> names;
  for (const MethodInfo& m : optimiser_registry()) names.emplace_back(m.name);
  return names;
}

std::vector<std::string> available_methods(const Problem& problem) {
  std::vector<std::string> names;
  for (const MethodInfo& m : optimiser_registry()) {
    if (!m.needs_residuals || problem.has_residuals()) names.emplace_back(m.name);
  }
  return names;
}

void MethodOptions::validate() const {
  require_population(find_method(method, "method"), population);
  stop.validate();
}

OptimResult optimise(const Problem& problem, const MethodOptions& options) {
  options.validate();
  return find_method(options.method).run(problem, options);
}

}  // namespace fogcal::optim
