#include "fogcal/report/nav_report.hpp"

#include "fogcal/geo/units.hpp"

namespace fogcal::report {

nlohmann::ordered_json navigate_json(const nav::NavigateResult& r) {
  nlohmann::ordered_json j;
  j["alignment"] = {{"method", std::string(to_string(r.alignment.method))},
                    {"roll_deg", r.alignment.attitude.roll_deg},
                    {"pitch_deg", r.alignment.attitude.pitch_deg},
                    {"yaw_deg", r.alignment.attitude.yaw_deg},
                    {"lat_est_deg", r.alignment.lat_est_deg},
                    {"samples", r.alignment.samples}};
  j["initial_position"] = {{"lat_deg", r.initial_position.lat_deg()},
                           {"lon_deg", r.initial_position.lon_deg()},
                           {"h_m", r.initial_position.h_m}};
  j["duration_s"] = r.duration_s;
  j["samples"] = r.samples;
  j["final_position_error_m"] = r.errors.final_m;
  j["final_position_error_nmi"] = r.errors.final_m / units::kNauticalMile;
  j["max_position_error_m"] = r.errors.max_m;
  j["rms_position_error_m"] = r.errors.rms_m;
  j["final_north_error_m"] = r.errors.final_north_m;
  j["final_east_error_m"] = r.errors.final_east_m;
  j["error_reference"] = r.error_reference;
  j["wall_s"] = r.wall_s;
  return j;
}

}  // namespace fogcal::report
