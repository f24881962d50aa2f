// libFuzzer harness: a coefficient set with its uncertainty (judge/coefficient_set.hpp), as
// `fogcal navigate --coefficients` and `fogcal judge` read it.
#include <cstddef>
#include <cstdint>
#include <filesystem>

#include "fogcal/judge/coefficient_set.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return fogcal::fuzz::run_reader(data, size, ".json", [](const std::filesystem::path& p) {
    (void)fogcal::judge::read_coefficient_set(p);
  });
}
