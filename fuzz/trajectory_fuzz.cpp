// libFuzzer harness: the trajectory segments JSON (sim/trajectory.hpp).
#include <cstddef>
#include <cstdint>
#include <filesystem>

#include "fogcal/sim/trajectory.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return fogcal::fuzz::run_reader(data, size, ".json", [](const std::filesystem::path& p) {
    (void)fogcal::read_trajectory(p);
  });
}
