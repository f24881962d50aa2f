// Optimiser overhead per evaluation vs the cost of one FOG indicator evaluation (24 positions).
//
// BM_Indicator24:  indicator_sigma on a 24 x 3 output matrix (Earth rate, 24 attitudes).
// BM_Overhead/<m>: a whole run of method m (12 dimensions, the FOG problem's size, 50 fish /
//                  individuals, 20000 evaluations) on a trivial objective (the sphere |x|^2, an
//                  interior optimum so that the swarm geometry is realistic); the counter
//                  ns_per_eval is the optimiser's own book-keeping per evaluation.
// The optimisers' overhead must stay below the indicator's cost.
#include <cmath>
#include <string>

#include <benchmark/benchmark.h>

#include "fogcal/geo/earth.hpp"
#include "fogcal/geo/units.hpp"
#include "fogcal/model/coefficients.hpp"
#include "fogcal/model/fog_model.hpp"
#include "fogcal/model/indicator.hpp"
#include "fogcal/optim/optimiser.hpp"
#include "fogcal/optim/registry.hpp"

namespace {

fogcal::OutputMatrix fog_outputs_24() {
  const fogcal::Coefficients c = fogcal::Coefficients::paper_preset();
  fogcal::OutputMatrix N(24, 3);
  for (int k = 0; k < 24; ++k) {
    // 24 directions spread over the sphere (golden-angle spiral), norm = Earth rate
    const double z = 1.0 - (2.0 * k + 1.0) / 24.0;
    const double r = std::sqrt(1.0 - z * z);
    const double phi = 2.399963229728653 * k;
    const Eigen::Vector3d w =
        fogcal::wgs84::kEarthRateDph * Eigen::Vector3d(r * std::cos(phi), r * std::sin(phi), z);
    N.row(k) = fogcal::fog_output(c, w).transpose();
  }
  return N;
}

void BM_Indicator24(benchmark::State& state) {
  const fogcal::OutputMatrix N = fog_outputs_24();
  fogcal::Coefficients c = fogcal::Coefficients::paper_preset();
  double acc = 0.0;
  for (auto _ : state) {
    c[fogcal::Kgx] += 1e-12;  // defeat hoisting
    acc += fogcal::indicator_sigma(c.data(), N);
    benchmark::DoNotOptimize(acc);
  }
  state.counters["ns_per_eval"] =
      benchmark::Counter(static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_Indicator24);

void BM_Overhead(benchmark::State& state, const std::string& method) {
  using namespace fogcal::optim;
  const Problem problem(
      Bounds::uniform(12, -1.0, 1.0), [](const Eigen::VectorXd& x) { return x.squaredNorm(); },
      "sphere");
  MethodOptions o;
  o.method = method;
  o.population = 50;
  o.stop = StopCriteria{};
  o.stop.max_evaluations = 20000;
  std::int64_t evaluations = 0;
  for (auto _ : state) {
    const OptimResult r = optimise(problem, o);
    evaluations += r.evaluations;
    benchmark::DoNotOptimize(r.best_f);
    ++o.seed;
  }
  state.counters["evals"] = static_cast<double>(evaluations);
  state.counters["ns_per_eval"] = benchmark::Counter(
      static_cast<double>(evaluations), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

const bool registered = [] {
  // every method of the registry that runs on a plain objective (not lm)
  for (const auto& m : fogcal::optim::optimiser_registry()) {
    if (m.needs_residuals) continue;
    const std::string name(m.name);
    benchmark::RegisterBenchmark(("BM_Overhead/" + name).c_str(), BM_Overhead, name)
        ->Unit(benchmark::kMillisecond);
  }
  return true;
}();

}  // namespace
