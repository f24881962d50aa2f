// Noise module throughput.
//
// BM_AllanFast6Axes:  allan_deviation (default: overlapping, fast mode, 8 per decade) of
//                     1e8 samples, six times (one IMU's six axes; the same series is reused so
//                     the benchmark needs 0.8 GB, not 4.8 GB: the pass is streamed, so the
//                     content does not change the cost). Counter extra_MB = growth of the
//                     peak resident set during the six calls (the estimator's extra memory).
// BM_AllanFull:       the exact fully overlapping mode on 1e7 samples, for comparison.
// BM_Generator24h:    a 24 h log at 100 Hz x 3 axes (2.6e7 samples), the paper's gyro noise
//                     (ARW 0.0005 deg/sqrt(h), B 0.005 deg/h) plus rate random walk;
//                     items_per_second = samples/s.
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "fogcal/noise/allan.hpp"
#include "fogcal/noise/noise_generator.hpp"

namespace {

using namespace fogcal::noise;

// Peak resident set (VmHWM) in MB, from /proc/self/status.
double peak_rss_mb() {
  std::FILE* f = std::fopen("/proc/self/status", "r");
  if (!f) return 0.0;
  char line[256];
  double kb = 0.0;
  while (std::fgets(line, sizeof line, f)) {
    if (std::strncmp(line, "VmHWM:", 6) == 0) kb = std::strtod(line + 6, nullptr);
  }
  std::fclose(f);
  return kb / 1024.0;
}

NoiseTerms paper_gyro() {
  NoiseTerms t;
  t.white = 0.03;  // 60 * 0.0005 deg/sqrt(h)
  t.flicker = 0.005;
  return t;
}

const std::vector<double>& series_1e8() {
  static const std::vector<double> y = [] {
    NoiseGenerator g(paper_gyro(), 0.01, 1);
    return g.generate(100'000'000);
  }();
  return y;
}

void BM_AllanFast6Axes(benchmark::State& state) {
  const std::vector<double>& y = series_1e8();
  const double before = peak_rss_mb();
  std::size_t taus = 0;
  for (auto _ : state) {
    for (int axis = 0; axis < 6; ++axis) {
      const AllanCurve c = allan_deviation(y, 0.01);
      taus = c.size();
      benchmark::DoNotOptimize(c.adev.data());
    }
  }
  state.counters["taus"] = static_cast<double>(taus);
  state.counters["extra_MB"] = peak_rss_mb() - before;
}
BENCHMARK(BM_AllanFast6Axes)->Unit(benchmark::kSecond)->Iterations(2);

void BM_AllanFull(benchmark::State& state) {
  const std::vector<double>& y = series_1e8();
  AllanOptions o;
  o.overlap = AllanOverlap::full;
  for (auto _ : state) {
    const AllanCurve c = allan_deviation(y.data(), 10'000'000, 0.01, o);
    benchmark::DoNotOptimize(c.adev.data());
  }
}
BENCHMARK(BM_AllanFull)->Unit(benchmark::kSecond)->Iterations(1);

void BM_Generator24h(benchmark::State& state) {
  NoiseTerms t = paper_gyro();
  t.random_walk = 1e-4;
  const std::size_t n = 8'640'000;  // 24 h at 100 Hz
  std::vector<double> out(n);
  for (auto _ : state) {
    for (int axis = 0; axis < 3; ++axis) {
      NoiseGenerator g(t, 0.01, 100 + axis);
      g.fill(out.data(), n);
      benchmark::DoNotOptimize(out.data());
    }
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * 3 *
                          static_cast<std::int64_t>(n));
}
BENCHMARK(BM_Generator24h)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
