#include "fogcal/report/full_imu_section.hpp"

#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "fogcal/calib/imu_calibration.hpp"
#include "fogcal/core/json_file.hpp"
#include "fogcal/sim/rotation_simulator.hpp"

namespace fogcal::report {

namespace {

// Value, std of coefficient `i` (< 12 gyro canonical, else 12 + accelerometer index).
double value_of(const ImuCoefficients& c, int i) {
  return i < kNumCoefficients ? c.gyro[i] : (*c.accel)[i - kNumCoefficients];
}
double std_of(const calib::CoefficientSpread& s, int i) {
  return i < kNumCoefficients ? s.gyro[static_cast<std::size_t>(i)]
                              : s.accel[static_cast<std::size_t>(i - kNumCoefficients)];
}
std::string name_of(int i) {
  return std::string(i < kNumCoefficients
                         ? kCoefficientNames[static_cast<std::size_t>(i)]
                         : kAccelCoefficientNames[static_cast<std::size_t>(i - kNumCoefficients)]);
}
std::string cell(double v) {
  return std::isfinite(v) ? fmt::format("{:.3g}", v) : std::string("—");
}

}  // namespace

FullImuSection full_imu_section(std::uint64_t seed, bool quick) {
  const auto t0 = std::chrono::steady_clock::now();
  RotationSimOptions sim;
  sim.means_only = true;
  sim.seed = sim.schedule.seed = seed;
  sim.schedule.dwell_s = quick ? 120.0 : 300.0;
  const RotationSimResult data = simulate_rotation_schedule(sim);
  ImuCoefficients truth;
  truth.gyro = sim.gyro_truth;
  truth.accel = sim.accel_truth;

  calib::ImuCalibrationOptions o;
  o.site = sim.schedule.site;
  o.ladder = false;
  o.sources = calib::SourceSet::only_norm();
  const calib::ImuCalibrationReport norm = calib::calibrate_imu(data.means, o);
  o.sources = calib::SourceSet::all();
  const calib::ImuCalibrationReport full = calib::calibrate_imu(data.means, o);

  FullImuSection s;
  s.heading =
      "Full-IMU calibration: the Earth-rate norm alone against norm, vertical and rotations";
  s.intro = fmt::format(
      "One simulated hand-rotated experiment (seed {}): the 24 cube attitudes visited by 90 deg "
      "turns about body axes, {:.0f} s dwells at {:.1f} deg N, the paper's gyro and a "
      "navigation-grade accelerometer; both calibrations start from ideal triads and run on the "
      "same data (`fogcal calibrate --sources norm` and the default sources). Errors are "
      "estimate − truth; std from (JᵀC⁻¹J)⁻¹; — : held (not determined by the norm).",
      seed, sim.schedule.dwell_s, sim.schedule.site.lat_deg());
  s.table.header = {"coef", "unit", "norm error", "norm std", "full error", "full std"};
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (int i = 0; i < calib::kNumImuParameters; ++i) {
    const double t = value_of(truth, i);
    const double en = value_of(norm.estimate, i) - t, ef = value_of(full.estimate, i) - t;
    const double sn = std_of(norm.std, i), sf = std_of(full.std, i);
    const bool held_norm = !std::isfinite(sn);
    // Scale factors in ppm of the truth, the others in their unit column.
    auto shown = [&](double v) { return calib::display_value(i, v, t); };
    s.table.rows.push_back({name_of(i), std::string(calib::display_unit(i)),
                            cell(held_norm ? std::nan("") : shown(en)), cell(shown(sn)),
                            cell(shown(ef)), cell(shown(sf))});
    rows.push_back({{"coefficient", name_of(i)},
                    {"unit", std::string(calib::display_unit(i))},
                    {"truth", t},
                    {"norm_error", finite_or_null(held_norm ? std::nan("") : shown(en))},
                    {"norm_std", finite_or_null(shown(sn))},
                    {"full_error", finite_or_null(shown(ef))},
                    {"full_std", finite_or_null(shown(sf))}});
  }
  auto worst = [&](const calib::CoefficientSpread& sp, int from, int to) {
    double w = 0.0;
    for (int i = from; i <= to; ++i) {
      const double v = std_of(sp, i);
      if (!std::isfinite(v)) return std::nan("");
      w = std::max(w, calib::display_value(i, v, value_of(truth, i)));
    }
    return w;
  };
  s.reading = fmt::format(
      "The norm alone: gyro scale factors to {:.3g} ppm (worst std), the individual gyro "
      "misalignments not at all (only their sums); with the vertical and the rotations: {:.3g} "
      "ppm and {:.3g} arcsec. {} and {} iterations, {:.2f} s for both.",
      worst(norm.std, Kgx, Kgz), worst(full.std, Kgx, Kgz), worst(full.std, Egxy, Egzy),
      norm.solution.iterations, full.solution.iterations,
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  s.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  s.json = {{"seed", seed},
            {"dwell_s", sim.schedule.dwell_s},
            {"dwells", data.means.size()},
            {"units", "scale factors ppm of the truth; others in their unit column"},
            {"coefficients", rows},
            {"norm_reduced_chi2", norm.solution.reduced_chi2},
            {"full_reduced_chi2", full.solution.reduced_chi2},
            {"wall_s", s.wall_s}};
  return s;
}

void FullImuSection::add_to(Document& doc) const {
  doc.heading(2, heading);
  doc.paragraph(intro);
  doc.table(table);
  doc.paragraph(reading);
}

}  // namespace fogcal::report
