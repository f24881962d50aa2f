// libFuzzer harness: the FRD increments text log (io/increments_text.hpp).
#include <cstddef>
#include <cstdint>
#include <filesystem>

#include "fogcal/io/increments_text.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return fogcal::fuzz::run_reader(data, size, ".txt", [](const std::filesystem::path& p) {
    (void)fogcal::read_increments_text(p);
  });
}
