// libFuzzer harness: the attitudes CSV (io/attitudes_csv.hpp).
#include <cstddef>
#include <cstdint>
#include <filesystem>

#include "fogcal/io/attitudes_csv.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return fogcal::fuzz::run_reader(data, size, ".csv", [](const std::filesystem::path& p) {
    (void)fogcal::read_attitudes_csv(p);
  });
}
