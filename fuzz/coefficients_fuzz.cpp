// libFuzzer harness: the coefficients JSON files (model/coefficients.hpp,
// model/imu_coefficients.hpp).
#include <cstddef>
#include <cstdint>
#include <filesystem>

#include "fogcal/model/coefficients.hpp"
#include "fogcal/model/imu_coefficients.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // One file, both readers: the gyro coefficients and the full-IMU coefficients.
  fogcal::fuzz::run_reader(data, size, ".json", [](const std::filesystem::path& p) {
    (void)fogcal::read_coefficients(p);
  });
  return fogcal::fuzz::run_reader(data, size, ".json", [](const std::filesystem::path& p) {
    (void)fogcal::read_imu_coefficients(p);
  });
}
