// libFuzzer harness: the IMU noise model JSON (noise/noise_model_file.hpp).
#include <cstddef>
#include <cstdint>
#include <filesystem>

#include "fogcal/noise/noise_model_file.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return fogcal::fuzz::run_reader(data, size, ".json", [](const std::filesystem::path& p) {
    (void)fogcal::noise::read_noise_model(p);
  });
}
