// libFuzzer harness: static-data detection and loading (io/static_data.hpp):
// detect_static_data_kind, load_static_data (positions CSV, samples CSV split into positions, PSINS
// text or binary).
#include <cstddef>
#include <cstdint>
#include <filesystem>

#include "fogcal/io/static_data.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // The first byte picks the file name extension, which detect_static_data_kind looks at
  // first (a positions or samples CSV by the header, PSINS text, or PSINS binary), and with
  // its bit 2 the samples CSV's --increments.
  static const char* const kSuffixes[] = {".csv", ".imu", ".bin", ".bin32"};
  if (size == 0) return 0;
  const char* suffix = kSuffixes[data[0] % 4];
  const bool increments = (data[0] & 4) != 0;
  return fogcal::fuzz::run_reader(data + 1, size - 1, suffix, [&](const std::filesystem::path& p) {
    fogcal::StaticDataOptions options;
    options.increments = increments;
    options.min_positions = 1;  // go on to the positions whatever their number
    (void)fogcal::detect_static_data_kind(p);
    (void)fogcal::load_static_data(p, options);
  });
}
