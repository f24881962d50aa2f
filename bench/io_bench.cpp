// Reading speed of the IMU text formats through the reader core (io/imu_reader.hpp): bytes of
// text parsed per second, the whole pipeline of a stream consumer (open, scan lines, split,
// parse numbers, check time steps, fill chunks), without navigation. The samples CSV reader
// (whole file into memory) against the delimited CSV reader on the very same file (its header
// t,Ngx,... maps by name), streamed and read whole.
#include <filesystem>
#include <random>

#include <benchmark/benchmark.h>

#include "fogcal/io/delimited_csv.hpp"
#include "fogcal/io/imu_csv.hpp"
#include "fogcal/io/imu_reader.hpp"
#include "fogcal/io/samples_csv.hpp"

namespace {

const std::filesystem::path& sample_csv() {
  static const std::filesystem::path path = [] {
    const auto p = std::filesystem::temp_directory_path() / "fogcal_io_bench.csv";
    fogcal::RawImuLog log;
    log.dt_s = 0.01;
    log.source = "bench";
    const int n = 400000;  // ~39 MB of text, like a 1.1 h log at 100 Hz
    std::mt19937_64 rng(1);
    std::normal_distribution<double> g(0.0, 1.0);
    log.gyro.resize(3, n);
    log.accel.resize(3, n);
    for (int k = 0; k < n; ++k) {
      log.t_s.push_back(0.01 * (k + 1));
      for (int i = 0; i < 3; ++i) {
        log.gyro(i, k) = 9700.0 + 5.0 * g(rng);
        log.accel(i, k) = (i == 2 ? 9.8 : 0.0) + 1e-3 * g(rng);
      }
    }
    fogcal::write_imu_csv(p, log, true);
    return p;
  }();
  return path;
}

void BM_ReadImuCsv(benchmark::State& state) {
  const auto& path = sample_csv();
  const auto bytes = static_cast<std::int64_t>(std::filesystem::file_size(path));
  fogcal::ImuChunk chunk;
  for (auto _ : state) {
    const auto reader = fogcal::open_imu_reader(path, fogcal::ImuFormat::imu_csv);
    std::size_t n = 0;
    while (reader->read(chunk, fogcal::kImuChunkSamples)) n += chunk.size();
    benchmark::DoNotOptimize(n);
  }
  state.SetBytesProcessed(state.iterations() * bytes);
}
BENCHMARK(BM_ReadImuCsv)->Unit(benchmark::kMillisecond);

// The same samples as a samples CSV (t,Ngx,Ngy,Ngz,ax,ay,az, ~39 MB).
const std::filesystem::path& samples_file() {
  static const std::filesystem::path path = [] {
    const auto p = std::filesystem::temp_directory_path() / "fogcal_io_bench_samples.csv";
    const fogcal::RawImuLog raw = fogcal::read_imu_csv(sample_csv());
    fogcal::SampleLog log;
    log.t_s = raw.t_s;
    log.N = raw.gyro.transpose();
    log.accel = Eigen::Matrix<double, Eigen::Dynamic, 3>(raw.accel.transpose());
    fogcal::write_samples_csv(p, log, true);
    return p;
  }();
  return path;
}

void BM_ReadSamplesCsv(benchmark::State& state) {
  const auto& path = samples_file();
  for (auto _ : state) {
    const fogcal::SampleLog log = fogcal::read_samples_csv(path);
    benchmark::DoNotOptimize(log.t_s.data());
  }
  state.SetBytesProcessed(state.iterations() *
                          static_cast<std::int64_t>(std::filesystem::file_size(path)));
}
BENCHMARK(BM_ReadSamplesCsv)->Unit(benchmark::kMillisecond);

void BM_StreamDelimitedCsv(benchmark::State& state) {
  const auto& path = samples_file();
  fogcal::ImuChunk chunk;
  for (auto _ : state) {
    const auto reader = fogcal::open_delimited_csv(path, {});
    std::size_t n = 0;
    while (reader->read(chunk, fogcal::kImuChunkSamples)) n += chunk.size();
    benchmark::DoNotOptimize(n);
  }
  state.SetBytesProcessed(state.iterations() *
                          static_cast<std::int64_t>(std::filesystem::file_size(path)));
}
BENCHMARK(BM_StreamDelimitedCsv)->Unit(benchmark::kMillisecond);

void BM_ReadDelimitedCsv(benchmark::State& state) {
  const auto& path = samples_file();
  for (auto _ : state) {
    const fogcal::DelimitedLog log = fogcal::read_delimited_csv(path, {});
    benchmark::DoNotOptimize(log.log.t_s.data());
  }
  state.SetBytesProcessed(state.iterations() *
                          static_cast<std::int64_t>(std::filesystem::file_size(path)));
}
BENCHMARK(BM_ReadDelimitedCsv)->Unit(benchmark::kMillisecond);

}  // namespace
