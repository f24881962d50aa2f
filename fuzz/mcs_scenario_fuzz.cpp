// libFuzzer harness: the Monte Carlo study scenario JSON (calib/mcs_study.hpp, read_mcs_scenario).
#include <cstddef>
#include <cstdint>
#include <filesystem>

#include "fogcal/calib/mcs_study.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return fogcal::fuzz::run_reader(data, size, ".json", [](const std::filesystem::path& p) {
    (void)fogcal::calib::read_mcs_scenario(p);
  });
}
