// libFuzzer harness: the PSINS binary logs, float32 and float64 records (io/imu_reader.hpp).
#include <cstddef>
#include <cstdint>
#include <filesystem>

#include "fogcal/io/imu_reader.hpp"
#include "fogcal/io/imu_samples.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // The same bytes as float32 and as float64 records (each read on its own).
  fogcal::fuzz::run_reader(data, size, ".bin32", [](const std::filesystem::path& p) {
    (void)fogcal::read_imu_log(p, fogcal::ImuFormat::psins_bin32);
  });
  return fogcal::fuzz::run_reader(data, size, ".bin", [](const std::filesystem::path& p) {
    fogcal::ImuSamplesOptions options;
    options.format = fogcal::LogFormat::psins_bin64;
    (void)fogcal::load_imu_samples(p, options);
  });
}
