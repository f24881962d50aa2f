// libFuzzer harness: the samples CSV (io/samples_csv.hpp) and its conversion to calibration
// samples.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <utility>

#include "fogcal/io/imu_samples.hpp"
#include "fogcal/io/samples_csv.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return fogcal::fuzz::run_reader(data, size, ".csv", [](const std::filesystem::path& p) {
    fogcal::SampleLog log = fogcal::read_samples_csv(p);
    // What calibrate makes of it: units, the nominal interval, labels.
    (void)fogcal::imu_samples_from_log(std::move(log), fogcal::ImuSamplesOptions{});
  });
}
