// libFuzzer harness: delimited text with a column map or header names (io/delimited_csv.hpp).
// The first byte picks the options (a column map or the header, the delimiter, a time unit or a
// rate, rates or increments, skipped rows); the rest is the file. The format detector and what
// calibrate makes of the samples (units, the nominal interval) run on it too.
#include <cstddef>
#include <cstdint>
#include <filesystem>

#include "fogcal/io/delimited_csv.hpp"
#include "fogcal/io/imu_samples.hpp"
#include "fogcal/io/log_format.hpp"
#include "fuzz_input.hpp"

namespace {

constexpr const char* kMaps[] = {"", "t,gx,gy,gz,ax,ay,az", "gx,gy,gz,t,-,ax,ay,az,position",
                                 "t,gx,gy,gz,temp,position", "gx,gy,gz"};

fogcal::DelimitedCsvOptions options_of(std::uint8_t b) {
  fogcal::DelimitedCsvOptions o;
  o.columns = kMaps[b % 5];
  if (o.columns == "gx,gy,gz") o.rate_hz = 100.0;
  o.delimiter = static_cast<fogcal::CsvDelimiter>((b / 5) % 5);
  if ((b / 25) % 2 == 1) o.time_unit = fogcal::TimeUnit::ms;
  if ((b / 50) % 2 == 1) {
    o.increments = true;
    o.gyro_unit = fogcal::GyroUnit::rad;
    o.accel_unit = fogcal::AccelUnit::mps;
  } else {
    o.gyro_unit = fogcal::GyroUnit::dph;
  }
  o.skip_rows = (b / 100) % 3;
  return o;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const fogcal::DelimitedCsvOptions o = options_of(data[0]);
  return fogcal::fuzz::run_reader(data + 1, size - 1, ".csv", [&o](const std::filesystem::path& p) {
    try {
      (void)fogcal::detect_format(p);
    } catch (const fogcal::InputError&) {
    }
    const fogcal::DelimitedLog d = fogcal::read_delimited_csv(p, o);
    if (d.labels && d.labels->size() != d.log.size()) __builtin_trap();
    (void)fogcal::imu_samples_from_log(d.log);
  });
}
