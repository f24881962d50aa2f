#include "fogcal/nav/navigate.hpp"

#include <chrono>
#include <cmath>

#include <fmt/format.h>
#include <tbb/parallel_for.h>
#include <nlohmann/json.hpp>

#include "fogcal/core/error.hpp"
#include "fogcal/geo/units.hpp"
#include "fogcal/model/fog_model.hpp"

namespace fogcal::nav {

void NavigateOptions::validate() const {
  alignment.validate();
  mechanisation.validate();
  require_positive("output_interval_s", output_interval_s);
  require_in_range("max_duration_s", max_duration_s, 0.0, 1e9);
  if (initial_position) {
    require_in_range("initial_position.lat_deg", initial_position->lat_deg(), -89.9, 89.9);
    require_in_range("initial_position.lon_deg", initial_position->lon_deg(), -360.0, 360.0);
    require_in_range("initial_position.h_m", initial_position->h_m, -1e4, 1e5);
  }
}

std::string NavigateResult::summary() const {
  return fmt::format(
      "navigated {:.1f} h ({} samples) after {} alignment: final error {:.2f} m "
      "({:.4f} nmi; N {:.2f} m, E {:.2f} m), max {:.2f} m, vs {}",
      duration_s / units::kHour, samples, to_string(alignment.method), errors.final_m,
      errors.final_m / units::kNauticalMile, errors.final_north_m, errors.final_east_m,
      errors.max_m, error_reference);
}

nlohmann::json summary_json(const NavigateResult& r) {
  nlohmann::json j;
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

namespace {

// Per-sample increments of a raw log with one coefficient set; no allocation.
class RawSource {
 public:
  RawSource(const RawImuLog& log, const Coefficients* gyro) : log_(log) {
    log.validate();
    if (log.gyro_unit == GyroUnit::output && gyro == nullptr) {
      throw_option_error("coefficients", fmt::format("'{}' holds raw gyro outputs: a coefficient "
                                                     "set is needed to compensate them",
                                                     log.source));
    }
    if (gyro != nullptr) {
      gyro->validate("coefficients");
      map_ = make_compensation_map(gyro->data());
      have_map_ = true;
    }
  }
  std::size_t size() const { return log_.size(); }
  const std::vector<double>& t_s() const { return log_.t_s; }
  double dt_s() const { return log_.dt_s; }
  double interval(std::size_t k) const { return k > 0 ? log_.t_s[k] - log_.t_s[k - 1] : log_.dt_s; }
  void get(std::size_t k, Eigen::Vector3d& dtheta, Eigen::Vector3d& dv) const {
    const double T = interval(k);
    const auto c = static_cast<Eigen::Index>(k);
    const Eigen::Vector3d g = log_.gyro.col(c);
    Eigen::Vector3d n;  // output rate or deg/h
    const bool inc = log_.kind == ImuKind::increment;
    switch (log_.gyro_unit) {
      case GyroUnit::output:
        n = inc ? Eigen::Vector3d(g / T) : g;
        break;
      case GyroUnit::dph:
        n = g;
        break;
      case GyroUnit::rad_s:
        n = g / units::kDph;
        break;
      case GyroUnit::rad:
        n = g / (T * units::kDph);
        break;
    }
    Eigen::Vector3d w = n;
    if (have_map_) map_.apply(n.data(), w.data());
    dtheta = w * (units::kDph * T);
    const Eigen::Vector3d a = log_.accel.col(c);
    dv = log_.accel_unit == AccelUnit::mps2 ? Eigen::Vector3d(a * T) : a;
  }

 private:
  const RawImuLog& log_;
  CompensationMap<double> map_{};
  bool have_map_ = false;
};

class SiSource {
 public:
  explicit SiSource(const ImuLog& log) : log_(log) {
    if (!log.has_accel()) throw_input_error(log.source, 0, "navigation needs accelerometer data");
  }
  std::size_t size() const { return log_.size(); }
  const std::vector<double>& t_s() const { return log_.t_s; }
  double dt_s() const { return log_.dt_s; }
  void get(std::size_t k, Eigen::Vector3d& dtheta, Eigen::Vector3d& dv) const {
    const auto c = static_cast<Eigen::Index>(k);
    dtheta = log_.dtheta_rad.col(c);
    dv = log_.dv_mps.col(c);
  }
  double interval(std::size_t k) const { return k > 0 ? log_.t_s[k] - log_.t_s[k - 1] : log_.dt_s; }

 private:
  const ImuLog& log_;
};

template <typename Source>
NavigateResult run(const Source& src, const std::string& source_name,
                   const std::optional<Geodetic>& header_pos,
                   const std::optional<Attitude>& header_att,
                   const std::optional<Eigen::Vector3d>& header_vel, const NavigateOptions& opt,
                   const TrajectoryLog* ref) {
  const auto wall0 = std::chrono::steady_clock::now();
  opt.validate();
  if (src.size() < 2) throw_input_error(source_name, 0, "too few samples to navigate");
  const double t_first = src.t_s().front() - src.dt_s();  // start of the first interval
  NavigateResult res;
  // Initial position.
  if (opt.initial_position) {
    res.initial_position = *opt.initial_position;
  } else if (header_pos) {
    res.initial_position = *header_pos;
  } else if (ref != nullptr && !ref->empty()) {
    res.initial_position = ref->position_at(t_first);
  } else {
    throw_option_error("initial_position", fmt::format("'{}' states no position: give one "
                                                       "(--position LAT LON H) or a reference",
                                                       source_name));
  }
  const Geodetic& pos0 = res.initial_position;

  // Alignment on the compensated window.
  // The alignment window (for the reference method only the latitude-from-sensors estimate
  // uses it), compensated like the rest of the log.
  const std::size_t window = std::min<std::size_t>(
      src.size(), static_cast<std::size_t>(std::llround(opt.alignment.align_s / src.dt_s())));
  ImuLog win;
  win.source = source_name;
  win.dt_s = src.dt_s();
  win.t_s.assign(src.t_s().begin(), src.t_s().begin() + static_cast<std::ptrdiff_t>(window));
  win.dtheta_rad.resize(3, static_cast<Eigen::Index>(window));
  win.dv_mps.resize(3, static_cast<Eigen::Index>(window));
  for (std::size_t k = 0; k < window; ++k) {
    Eigen::Vector3d a, b;
    src.get(k, a, b);
    win.dtheta_rad.col(static_cast<Eigen::Index>(k)) = a;
    win.dv_mps.col(static_cast<Eigen::Index>(k)) = b;
  }
  std::optional<Attitude> ref_att = opt.reference_attitude;
  if (!ref_att && ref != nullptr && ref->has_attitude()) ref_att = ref->attitude_at(t_first);
  if (!ref_att) ref_att = header_att;
  res.alignment = align(win, pos0, opt.alignment, ref_att);

  // Navigation from the end of the window.
  NavState s;
  s.t_s = res.alignment.samples > 0 ? src.t_s()[res.alignment.samples - 1] : t_first;
  s.q_bn = res.alignment.q_bn;
  s.pos = pos0;
  if (opt.alignment.method == AlignmentMethod::reference) {
    if (ref != nullptr && ref->has_velocity() && ref->size() > 1) {
      s.vel_enu_mps = ref->velocity_at(t_first);  // the reference at the start
    } else if (header_vel) {
      s.vel_enu_mps = *header_vel;
    }
  }
  Mechanisation mech(s, opt.mechanisation);
  res.trajectory = TrajectoryLog(source_name, true, true);
  auto record = [&](const NavState& st) {
    res.trajectory.append({st.t_s, st.pos, st.vel_enu_mps, attitude_from_quaternion(st.q_bn)});
  };
  record(mech.state());
  const std::size_t begin = res.alignment.samples;
  std::size_t end = src.size();
  if (opt.max_duration_s > 0.0) {
    end = std::min(end,
                   begin + static_cast<std::size_t>(std::llround(opt.max_duration_s / src.dt_s())));
  }
  const auto every = std::max<std::size_t>(
      1, static_cast<std::size_t>(std::llround(opt.output_interval_s / src.dt_s())));
  Eigen::Vector3d dth;
  Eigen::Vector3d dv;
  for (std::size_t k = begin; k < end; ++k) {
    src.get(k, dth, dv);
    mech.update(dth, dv, src.interval(k));
    if ((k + 1 - begin) % every == 0 || k + 1 == end) record(mech.state());
  }
  res.samples = end - begin;
  res.duration_s = mech.state().t_s - s.t_s;
  if (ref != nullptr && !ref->empty()) {
    res.errors = position_errors(res.trajectory, *ref);
    res.error_reference = ref->source().empty() ? "reference" : ref->source();
  } else {
    res.errors = position_errors(res.trajectory, res.initial_position);
    res.error_reference = "start position";
  }
  res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return res;
}

}  // namespace

ImuLog compensate_log(const RawImuLog& log, const Coefficients* gyro, std::size_t begin,
                      std::size_t end) {
  const RawSource src(log, gyro);
  end = std::min(end, log.size());
  begin = std::min(begin, end);
  ImuLog out;
  out.source = log.source;
  out.dt_s = log.dt_s;
  out.pos0 = log.pos0;
  out.att0 = log.att0;
  out.vel0_enu = log.vel0_enu;
  const auto n = static_cast<Eigen::Index>(end - begin);
  out.t_s.assign(log.t_s.begin() + static_cast<std::ptrdiff_t>(begin),
                 log.t_s.begin() + static_cast<std::ptrdiff_t>(end));
  out.dtheta_rad.resize(3, n);
  out.dv_mps.resize(3, n);
  for (std::size_t k = begin; k < end; ++k) {
    Eigen::Vector3d a, b;
    src.get(k, a, b);
    out.dtheta_rad.col(static_cast<Eigen::Index>(k - begin)) = a;
    out.dv_mps.col(static_cast<Eigen::Index>(k - begin)) = b;
  }
  return out;
}

NavigateResult navigate(const RawImuLog& log, const Coefficients* gyro,
                        const NavigateOptions& options, const TrajectoryLog* reference) {
  const RawSource src(log, gyro);
  return run(src, log.source, log.pos0, log.att0, log.vel0_enu, options, reference);
}

NavigateResult navigate(const ImuLog& log, const NavigateOptions& options,
                        const TrajectoryLog* reference) {
  const SiSource src(log);
  return run(src, log.source, log.pos0, log.att0, log.vel0_enu, options, reference);
}

std::vector<NavigateResult> navigate_each(const RawImuLog& log,
                                          const std::vector<Coefficients>& sets,
                                          const NavigateOptions& options,
                                          const TrajectoryLog* reference) {
  options.validate();
  std::vector<NavigateResult> out(sets.size());
  tbb::parallel_for(std::size_t{0}, sets.size(),
                    [&](std::size_t i) { out[i] = navigate(log, &sets[i], options, reference); });
  return out;
}

}  // namespace fogcal::nav
