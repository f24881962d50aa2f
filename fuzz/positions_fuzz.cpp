// libFuzzer harness: the positions CSV (io/positions_csv.hpp).
#include <cstddef>
#include <cstdint>
#include <filesystem>

#include "fogcal/io/positions_csv.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return fogcal::fuzz::run_reader(data, size, ".csv", [](const std::filesystem::path& p) {
    (void)fogcal::read_positions_csv(p);
  });
}
