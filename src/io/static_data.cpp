#include "fogcal/io/static_data.hpp"

#include <fstream>
#include <string>

#include <fmt/format.h>

#include "fogcal/core/error.hpp"
#include "fogcal/geo/units.hpp"
#include "fogcal/io/positions_csv.hpp"
#include "fogcal/io/psins_imu.hpp"
#include "fogcal/io/samples_csv.hpp"

namespace fogcal {

StaticDataKind detect_static_data_kind(const std::filesystem::path& path) {
  if (path.extension() == ".imu") return StaticDataKind::psins_imu;
  std::ifstream in(path);
  if (!in) throw_input_error(path.string(), 0, "no such file or not readable");
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line == "\r") continue;
    if (line.rfind("position,", 0) == 0 || line.find(",dwell_s") != std::string::npos) {
      return StaticDataKind::positions_csv;
    }
    if (line.rfind("t,", 0) == 0) return StaticDataKind::samples_csv;
    if (line[0] == '%') return StaticDataKind::psins_imu;
    break;
  }
  throw_input_error(path.string(), 1,
                    "unrecognised format: expected a positions CSV (header position,dwell_s,Ngx,"
                    "Ngy,Ngz), a samples CSV (header t,Ngx,Ngy,Ngz) or a PSINS .imu log");
}

StaticPositions load_static_data(const std::filesystem::path& path, const StaticDataOptions& o) {
  StaticPositions p;
  switch (detect_static_data_kind(path)) {
    case StaticDataKind::positions_csv:
      p = read_positions_csv(path);
      break;
    case StaticDataKind::samples_csv:
      p = positions_from_samples(read_samples_csv(path), o.segments);
      break;
    case StaticDataKind::psins_imu: {
      const ImuLog imu = read_psins_imu(path);
      SampleLog s;
      s.source = imu.source;
      s.t_s = imu.t_s;
      s.N = (imu.dtheta_rad.transpose() / (imu.dt_s * units::kDph));  // deg/h
      p = positions_from_samples(s, o.segments);
      p.site = imu.pos0;
      break;
    }
  }
  if (p.size() < o.min_positions) {
    throw_input_error(path.string(), 0,
                      fmt::format("{} static position(s) found; at least {} are needed", p.size(),
                                  o.min_positions));
  }
  return p;
}

}  // namespace fogcal
