#include "fogcal/report/nav_report.hpp"

#include <fmt/format.h>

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
  j["gaps_bridged"] = {{"count", r.gaps},
                       {"missing_samples", r.missing_samples},
                       {"first_after_t_s", r.gaps > 0 ? nlohmann::ordered_json(r.first_gap_t_s)
                                                      : nlohmann::ordered_json(nullptr)},
                       {"longest_s", r.longest_gap_s}};
  j["warnings"] = nlohmann::ordered_json::array();
  if (r.gaps > 0) j["warnings"].push_back(r.gap_warning());
  j["wall_s"] = r.wall_s;
  return j;
}

nlohmann::ordered_json sensitivity_json(const nav::ErrorSensitivity& s, const std::string& note) {
  auto h = nlohmann::ordered_json::object();
  for (int i = 0; i < kNumCoefficients; ++i) {
    h[std::string(kCoefficientNames[static_cast<std::size_t>(i)])] = {s.h(0, i), s.h(1, i)};
  }
  return {
      {"note", note}, {"at", s.at}, {"steps", coefficient_object(s.steps)}, {"H_m_per_unit", h}};
}

nlohmann::ordered_json navigate_sets_json(const judge::LogVerdict& v,
                                          const std::vector<judge::CoefficientSet>& sets,
                                          const NavigateInputs& inputs) {
  nlohmann::ordered_json j = navigate_json(v.runs.front());
  auto arr = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < v.runs.size(); ++i) {
    nlohmann::ordered_json s;
    s["name"] = i < sets.size() ? sets[i].name : "identity";
    s["source"] = i < sets.size() ? sets[i].source : "";
    s["covariance_from"] = i < sets.size() ? sets[i].covariance_from : "";
    const nlohmann::ordered_json summary = navigate_json(v.runs[i]);
    for (auto it = summary.begin(); it != summary.end(); ++it) s[it.key()] = *it;
    if (i < v.predicted.size()) {
      s["predicted_final_error_m"] = {{"mean", v.predicted[i].mean_m},
                                      {"std", v.predicted[i].std_m}};
    }
    arr.push_back(s);
  }
  j["sets"] = arr;
  if (v.sensitivity) {
    j["linear_model"] =
        sensitivity_json(*v.sensitivity,
                         "final (North, East) error per unit of each coefficient, measured on "
                         "this log at the first set by forward differences");
  }
  j["imu"] = inputs.imu;
  j["coefficients"] = inputs.coefficients;
  j["reference"] = inputs.reference;
  return j;
}

std::string navigate_sets_text(const judge::LogVerdict& v,
                               const std::vector<judge::CoefficientSet>& sets) {
  std::string s;
  for (std::size_t i = 0; i < v.runs.size(); ++i) {
    const nav::PositionErrors& e = v.runs[i].errors;
    s += fmt::format("  {:<16} final {:.2f} m (N {:+.2f}, E {:+.2f}), max {:.2f} m",
                     i < sets.size() ? sets[i].name : "identity", e.final_m, e.final_north_m,
                     e.final_east_m, e.max_m);
    if (i < v.predicted.size()) {
      s += fmt::format(
          "; linear model {:.2f} ± {:.2f} m{}", v.predicted[i].mean_m, v.predicted[i].std_m,
          i < sets.size() && !sets[i].covariance ? " (no covariance in the file)" : "");
    }
    s += "\n";
  }
  return s;
}

}  // namespace fogcal::report
