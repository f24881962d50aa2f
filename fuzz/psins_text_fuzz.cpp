// libFuzzer harness: the PSINS text log, .imu (io/psins_imu.hpp).
#include <cstddef>
#include <cstdint>
#include <filesystem>

#include "fogcal/io/imu_reader.hpp"
#include "fogcal/io/psins_imu.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return fogcal::fuzz::run_reader(
      data, size, ".imu", [](const std::filesystem::path& p) { (void)fogcal::read_psins_imu(p); });
}
