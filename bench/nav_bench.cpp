// Navigation speed: the strapdown mechanisation per sample (target >= 5 million samples/s on
// one core, i.e. 24 h at 100 Hz in under 2 s) and the whole pipeline on a raw log
// (compensation + alignment + mechanisation).
#include <benchmark/benchmark.h>

#include "fogcal/geo/units.hpp"
#include "fogcal/model/coefficients.hpp"
#include "fogcal/nav/mechanisation.hpp"
#include "fogcal/nav/navigate.hpp"
#include "fogcal/sim/attitudes.hpp"
#include "fogcal/sim/imu_simulator.hpp"
#include "fogcal/sim/trajectory.hpp"

namespace {

using namespace fogcal;

// 100 s of the lake run's swaying start at 100 Hz (non-trivial increments).
const ImuLog& bench_log() {
  static const ImuLog log = [] {
    TrajectorySpec spec = trajectory_preset("lake");
    spec.segments.resize(2);
    spec.segments[0].duration_s = 60.0;
    spec.segments[1].duration_s = 40.0;
    return simulate_ideal_increments(spec);
  }();
  return log;
}

void BM_Mechanisation(benchmark::State& state) {
  const ImuLog& log = bench_log();
  nav::NavState s;
  s.q_bn = Eigen::Quaterniond(dcm_from_attitude(Attitude{0, 0, 60}));
  s.pos = Geodetic::from_degrees(29.6, 118.95, 108.0);
  nav::Mechanisation mech(s);
  const auto n = static_cast<Eigen::Index>(log.size());
  Eigen::Index k = 0;
  for (auto _ : state) {
    mech.update(log.dtheta_rad.col(k), log.dv_mps.col(k), 0.01);
    if (++k == n) k = 0;
    benchmark::DoNotOptimize(mech.state().pos);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Mechanisation);

void BM_NavigatePipelineRawLog(benchmark::State& state) {
  TrajectorySpec spec = trajectory_preset("static24h");
  spec.segments[0].duration_s = 3600.0;  // 1 h at 100 Hz = 360,000 samples
  const ImuSimResult sim =
      simulate_imu(spec, ImuSimOptions::noise_free(Coefficients::paper_preset()));
  const Coefficients c = Coefficients::paper_preset();
  nav::NavigateOptions o;
  o.alignment.align_s = 300.0;
  for (auto _ : state) {
    const nav::NavigateResult r = nav::navigate(sim.imu, &c, o);
    benchmark::DoNotOptimize(r.errors.final_m);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(sim.imu.size()));
}
BENCHMARK(BM_NavigatePipelineRawLog)->Unit(benchmark::kMillisecond);

}  // namespace
