// Every pagmo include of fogcal lives in this file (pagmo headers are slow to compile).
#include "fogcal/optim/pagmo_peers.hpp"

#include <algorithm>
#include <limits>
#include <memory>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>
#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/bee_colony.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/algorithms/de.hpp>
#include <pagmo/algorithms/gwo.hpp>
#include <pagmo/algorithms/pso.hpp>
#include <pagmo/algorithms/sade.hpp>
#include <pagmo/algorithms/xnes.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/problems/cec2014.hpp>

#include "fogcal/core/error.hpp"
#include "fogcal/core/seed.hpp"
#include "fogcal/optim/benchmark_functions.hpp"
#include "fogcal/optim/registry.hpp"
#include "optim/detail/run_tracker.hpp"

namespace fogcal::optim {

namespace {

/// pagmo abandons evolve when the shared recorder asks to stop (target, stagnation, iterations).
struct StopRequested {};

/// Shared by all copies of the UDP (pagmo copies problems freely).
struct Recorder {
  detail::RunTracker* tracker = nullptr;
  std::int64_t per_generation = 1;
  std::int64_t in_block = 0;
  std::int64_t blocks = 0;
  double block_best = std::numeric_limits<double>::infinity();
  Eigen::VectorXd x;  // reused buffer

  double evaluate(const pagmo::vector_double& v) {
    for (Eigen::Index k = 0; k < x.size(); ++k) x[k] = v[static_cast<std::size_t>(k)];
    tracker->problem().bounds().clip(x);    // the bounds policy, whatever the peer does
    const double f = tracker->evaluate(x);  // throws BudgetExhausted at the cap
    block_best = std::min(block_best, f);
    if (++in_block == per_generation) {
      if (blocks > 0) tracker->begin_iteration();
      tracker->log_row(block_best);
      ++blocks;
      in_block = 0;
      block_best = std::numeric_limits<double>::infinity();
      if (tracker->should_stop()) throw StopRequested{};
    }
    return f;
  }
};

/// The pagmo user-defined problem around a fogcal Problem.
struct Udp {
  Recorder* recorder = nullptr;
  pagmo::vector_double lower, upper;

  pagmo::vector_double fitness(const pagmo::vector_double& v) const {
    return {recorder->evaluate(v)};
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {lower, upper};
  }
  std::string get_name() const { return "fogcal problem"; }
};

pagmo::algorithm make_algorithm(const std::string& name, unsigned gen, unsigned seed) {
  // ftol = xtol = 0: pagmo's own convergence stops never fire; fogcal's criteria decide.
  if (name == "pso")
    return pagmo::algorithm{pagmo::pso(gen, 0.7298, 2.05, 2.05, 0.5, 5u, 2u, 4u, false, seed)};
  if (name == "de") return pagmo::algorithm{pagmo::de(gen, 0.8, 0.9, 2u, 0.0, 0.0, seed)};
  if (name == "sade") return pagmo::algorithm{pagmo::sade(gen, 2u, 1u, 0.0, 0.0, false, seed)};
  if (name == "cmaes") {
    return pagmo::algorithm{pagmo::cmaes(gen, -1, -1, -1, -1, 0.5, 0.0, 0.0, false, true, seed)};
  }
  if (name == "abc") return pagmo::algorithm{pagmo::bee_colony(gen, 20u, seed)};
  if (name == "gwo") return pagmo::algorithm{pagmo::gwo(gen, seed)};
  if (name == "xnes") {
    return pagmo::algorithm{pagmo::xnes(gen, -1, -1, -1, -1, 0.0, 0.0, false, true, seed)};
  }
  throw_option_error("algorithm", fmt::format("unknown pagmo algorithm '{}'", name));
}

}  // namespace

std::vector<std::string> pagmo_algorithms() {
  std::vector<std::string> names;
  for (const MethodInfo& m : optimiser_registry()) {
    if (m.family == MethodFamily::pagmo) names.emplace_back(m.name);
  }
  return names;
}

void PagmoOptions::validate() const {
  const auto names = pagmo_algorithms();
  if (std::find(names.begin(), names.end(), algorithm) == names.end()) {
    throw_unknown_name("algorithm", algorithm, fmt::format("{}", fmt::join(names, " | ")));
  }
  require_population(find_method(algorithm, "algorithm"), population);
  stop.validate();
}

OptimResult pagmo_peer(const Problem& problem, const PagmoOptions& options) {
  options.validate();
  detail::RunTracker tracker(problem, options.stop);
  Recorder recorder;
  recorder.tracker = &tracker;
  recorder.per_generation =
      options.algorithm == "abc" ? 2 * options.population : options.population;
  recorder.x.resize(problem.dim());
  Udp udp;
  udp.recorder = &recorder;
  const auto& b = problem.bounds();
  udp.lower.assign(b.lower.data(), b.lower.data() + b.dim());
  udp.upper.assign(b.upper.data(), b.upper.data() + b.dim());

  std::int64_t gen = options.stop.max_iterations;
  if (gen <= 0) gen = options.stop.max_evaluations / recorder.per_generation + 1;
  gen = std::min<std::int64_t>(gen, std::numeric_limits<unsigned>::max() / 2);
  const auto pop_seed = static_cast<unsigned>(derive_seed(options.seed, 0) >> 32);
  const auto algo_seed = static_cast<unsigned>(derive_seed(options.seed, 1) >> 32);

  bool exhausted = false;
  try {
    pagmo::problem prob{udp};
    pagmo::population pop{prob, static_cast<pagmo::population::size_type>(options.population),
                          pop_seed};
    // The initial population is iteration 0: log it even when it is not a full block (ABC).
    if (recorder.blocks == 0) {
      tracker.log_row(recorder.block_best);
      recorder.blocks = 1;
      recorder.in_block = 0;
      recorder.block_best = std::numeric_limits<double>::infinity();
      if (tracker.should_stop()) throw StopRequested{};
    }
    auto algo = make_algorithm(options.algorithm, static_cast<unsigned>(gen), algo_seed);
    pop = algo.evolve(pop);
    tracker.log_partial(recorder.block_best);
    tracker.should_stop();  // sets the reason (iterations)
  } catch (const detail::BudgetExhausted&) {
    exhausted = true;
    tracker.log_partial(recorder.block_best);
  } catch (const StopRequested&) {
  } catch (const OptionError&) {
    throw;
  } catch (const std::invalid_argument& e) {  // pagmo's own parameter checks
    throw_option_error("population",
                       fmt::format("pagmo {} refused: {}", options.algorithm, e.what()));
  }
  return tracker.finish(options.algorithm, exhausted);
}

namespace {
void check_cec2014(int id, int dim) {
  if (id < 1 || id > 30)
    throw_option_error("function", fmt::format("cec2014-{}: N must be 1..30", id));
  constexpr int kDims[] = {2, 10, 20, 30, 50, 100};
  if (std::find(std::begin(kDims), std::end(kDims), dim) == std::end(kDims)) {
    throw_option_error("dim", fmt::format("cec2014 functions exist for D = 2, 10, 20, 30, 50, 100 "
                                          "only, not {}",
                                          dim));
  }
  if (dim == 2 &&
      (id == 17 || id == 18 || id == 19 || id == 20 || id == 21 || id == 22 || id >= 29)) {
    throw_option_error("dim", fmt::format("cec2014-{} is not defined for D = 2", id));
  }
}
}  // namespace

Eigen::VectorXd cec2014_optimum(int id, int dim) {
  check_cec2014(id, dim);
  const pagmo::cec2014 cec(static_cast<unsigned>(id), static_cast<unsigned>(dim));
  const auto& o = cec.get_origin_shift();
  Eigen::VectorXd x(dim);
  for (int k = 0; k < dim; ++k) x[k] = o[static_cast<std::size_t>(k)];
  return x;
}

Problem make_cec2014_problem(int id, int dim) {
  check_cec2014(id, dim);
  auto cec =
      std::make_shared<pagmo::cec2014>(static_cast<unsigned>(id), static_cast<unsigned>(dim));
  auto buffer = std::make_shared<pagmo::vector_double>(static_cast<std::size_t>(dim));
  Problem p(
      Bounds::uniform(dim, -100.0, 100.0),
      [cec, buffer](const Eigen::VectorXd& x) {
        std::copy(x.data(), x.data() + x.size(), buffer->begin());
        return cec->fitness(*buffer)[0];
      },
      fmt::format("cec2014-{}", id));
  p.known_minimum = 100.0 * id;
  return p;
}

}  // namespace fogcal::optim
