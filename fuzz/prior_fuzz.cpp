// libFuzzer harness: the prior JSON (calib/prior.hpp).
#include <cstddef>
#include <cstdint>
#include <filesystem>

#include "fogcal/calib/prior.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return fogcal::fuzz::run_reader(data, size, ".json", [](const std::filesystem::path& p) {
    (void)fogcal::calib::read_prior(p);
  });
}
