// Speed of the calibration hot paths (Google Benchmark):
// - the indicator on 24 positions (target >= 1e7 evaluations/s per core),
// - one Levenberg-Marquardt recalibration of a 24-position set (target <= 1 ms),
// - one three-phase NAFSA recalibration (50 fish, 60 iterations per phase),
// - the turntable least squares and the observability report.
// The 100-run Monte Carlo study is timed end to end by bench/mcs.timed.sh.
#include <benchmark/benchmark.h>

#include "fogcal/calib/least_squares.hpp"
#include "fogcal/calib/observability.hpp"
#include "fogcal/calib/residual_noise.hpp"
#include "fogcal/calib/three_phase.hpp"
#include "fogcal/calib/turntable.hpp"
#include "fogcal/model/indicator.hpp"
#include "fogcal/sim/static_simulator.hpp"

namespace {

const fogcal::StaticPositions& data24() {
  static const fogcal::StaticPositions d = [] {
    fogcal::StaticSimOptions o;
    o.seed = 3;
    return fogcal::simulate_static(o).positions;
  }();
  return d;
}

void BM_IndicatorSigma24(benchmark::State& state) {
  const auto& d = data24();
  fogcal::Coefficients c = fogcal::Coefficients::paper_preset();
  double acc = 0.0;
  for (auto _ : state) {
    c[fogcal::Kgx] += 1e-9;  // defeat hoisting
    acc += fogcal::indicator_sigma(c.data(), d.N);
  }
  benchmark::DoNotOptimize(acc);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_IndicatorSigma24);

void BM_IndicatorRms24(benchmark::State& state) {
  const auto& d = data24();
  fogcal::Coefficients c = fogcal::Coefficients::paper_preset();
  double acc = 0.0;
  for (auto _ : state) {
    c[fogcal::Kgx] += 1e-9;
    acc += fogcal::indicator_rms(c.data(), d.N);
  }
  benchmark::DoNotOptimize(acc);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_IndicatorRms24);

void BM_LeastSquares24(benchmark::State& state) {
  const auto& d = data24();
  fogcal::calib::LeastSquaresOptions o;
  o.check_observability = state.range(0) != 0;
  for (auto _ : state) {
    auto r = fogcal::calib::recalibrate_least_squares(d, fogcal::Coefficients::paper_preset(), o);
    benchmark::DoNotOptimize(r.final_cost);
  }
}
BENCHMARK(BM_LeastSquares24)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// The residual covariance alone (flicker bias instability correlating the 24 dwells): the part
// of the generalised least squares that the noise model adds.
void BM_ResidualCovariance24(benchmark::State& state) {
  const auto& d = data24();
  const fogcal::GyroNoiseOptions noise;
  for (auto _ : state) {
    auto rn = fogcal::calib::residual_noise(d, fogcal::Coefficients::paper_preset(), noise);
    benchmark::DoNotOptimize(rn.cholesky(0, 0));
  }
}
BENCHMARK(BM_ResidualCovariance24)->Unit(benchmark::kMicrosecond);

void BM_ThreePhaseNafsa24(benchmark::State& state) {
  const auto& d = data24();
  fogcal::calib::ThreePhaseOptions o;
  o.keep_logs = false;
  std::int64_t evals = 0;
  for (auto _ : state) {
    auto r = fogcal::calib::recalibrate_three_phase(d, fogcal::Coefficients::paper_preset(), o);
    evals += r.evaluations;
    benchmark::DoNotOptimize(r.indicator_value);
  }
  state.SetItemsProcessed(evals);
}
BENCHMARK(BM_ThreePhaseNafsa24)->Unit(benchmark::kMillisecond);

void BM_Turntable24(benchmark::State& state) {
  const auto& d = data24();
  for (auto _ : state) {
    auto r = fogcal::calib::calibrate_turntable(d);
    benchmark::DoNotOptimize(r.residual_rms);
  }
}
BENCHMARK(BM_Turntable24)->Unit(benchmark::kMicrosecond);

void BM_Observability24(benchmark::State& state) {
  const auto& d = data24();
  for (auto _ : state) {
    auto r = fogcal::calib::analyse_observability(d, fogcal::Coefficients::paper_preset());
    benchmark::DoNotOptimize(r.rank);
  }
}
BENCHMARK(BM_Observability24)->Unit(benchmark::kMicrosecond);

}  // namespace
