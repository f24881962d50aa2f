// libFuzzer harness: the Allan input reader (io/allan_input.hpp) — every log format `fogcal
// allan` reads, the first byte picking the format and the axes.
#include <cstddef>
#include <cstdint>
#include <filesystem>

#include "fogcal/io/allan_input.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::uint8_t pick = data[0];
  constexpr fogcal::LogFormat kFormats[] = {
      fogcal::LogFormat::automatic, fogcal::LogFormat::samples_csv, fogcal::LogFormat::imu_csv,
      fogcal::LogFormat::psins, fogcal::LogFormat::csv};
  fogcal::AllanInputOptions o;
  o.format = kFormats[pick % 5];
  if (pick & 0x10) o.axes = fogcal::parse_allan_axes("gx,az");
  return fogcal::fuzz::run_reader(data + 1, size - 1, ".csv", [&](const std::filesystem::path& p) {
    (void)fogcal::read_allan_input(p, o);
  });
}
