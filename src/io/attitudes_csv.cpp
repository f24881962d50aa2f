#include "fogcal/io/attitudes_csv.hpp"

#include "io/detail/csv_reader.hpp"

namespace fogcal {

std::vector<Attitude> read_attitudes_csv(const std::filesystem::path& path) {
  io::detail::CsvReader t(path, {"roll_deg", "pitch_deg", "yaw_deg"}, {"position"});
  const int c[3] = {t.column("roll_deg"), t.column("pitch_deg"), t.column("yaw_deg")};
  std::vector<Attitude> out;
  while (t.next()) out.push_back({t.number(c[0]), t.number(c[1]), t.number(c[2])});
  if (out.empty()) t.fail("header but no data rows");
  return out;
}

}  // namespace fogcal
