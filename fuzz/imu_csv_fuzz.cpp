// libFuzzer harness: the fogcal IMU CSV, `# fogcal-imu` (io/imu_csv.hpp).
#include <cstddef>
#include <cstdint>
#include <filesystem>

#include "fogcal/io/imu_csv.hpp"
#include "fogcal/io/imu_samples.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return fogcal::fuzz::run_reader(data, size, ".csv", [](const std::filesystem::path& p) {
    const fogcal::RawImuLog log = fogcal::read_imu_csv(p);
    // What calibrate makes of it: units and the nominal interval.
    (void)fogcal::imu_samples_from_log(log);
  });
}
