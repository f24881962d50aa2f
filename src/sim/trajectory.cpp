#include "fogcal/sim/trajectory.hpp"

#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "fogcal/core/error.hpp"
#include "fogcal/core/json_file.hpp"
#include "fogcal/core/memory_budget.hpp"
#include "fogcal/core/output_file.hpp"
#include "fogcal/geo/earth.hpp"
#include "fogcal/geo/units.hpp"

namespace fogcal {

using units::kDeg;
using units::kPi;

namespace {

Geodetic geodetic(const Eigen::Vector3d& p) {
  return {p.x(), p.y(), p.z()};
}

// Fade window w(tau) of an oscillation over a segment of length d and its derivative.
void fade(double tau, double d, double ramp, double& w, double& dw) {
  if (ramp <= 0.0) {
    w = 1.0;
    dw = 0.0;
  } else if (tau < ramp) {
    w = 0.5 * (1.0 - std::cos(kPi * tau / ramp));
    dw = 0.5 * kPi / ramp * std::sin(kPi * tau / ramp);
  } else if (tau > d - ramp) {
    const double u = d - tau;
    w = 0.5 * (1.0 - std::cos(kPi * u / ramp));
    dw = -0.5 * kPi / ramp * std::sin(kPi * u / ramp);
  } else {
    w = 1.0;
    dw = 0.0;
  }
}

// amp * w(tau) * sin(2 pi tau / period) and its rate (rad, rad/s).
void oscillate(double amp_deg, double period_s, double tau, double w, double dw, double& a,
               double& da) {
  if (amp_deg == 0.0) {
    a = da = 0.0;
    return;
  }
  const double om = 2.0 * kPi / period_s;
  const double amp = amp_deg * kDeg;
  a = amp * w * std::sin(om * tau);
  da = amp * (dw * std::sin(om * tau) + w * om * std::cos(om * tau));
}

}  // namespace

double TrajectorySpec::duration_s() const {
  double d = 0.0;
  for (const auto& s : segments) d += s.duration_s;
  return d;
}

std::size_t TrajectorySpec::samples() const {
  std::size_t n = 0;
  for (const auto& s : segments)
    n += static_cast<std::size_t>(std::llround(s.duration_s * rate_hz));
  return n;
}

namespace {
constexpr double kMaxSegmentS = 1e7;  // 116 days
}  // namespace

void TrajectorySpec::validate() const {
  require_in_range("trajectory.lat_deg", origin.lat_deg(), -89.0, 89.0);
  require_in_range("trajectory.lon_deg", origin.lon_deg(), -360.0, 360.0);
  require_in_range("trajectory.h_m", origin.h_m, -1000.0, 20000.0);
  require_in_range("trajectory.roll_deg", initial.roll_deg, -180.0, 180.0);
  require_in_range("trajectory.pitch_deg", initial.pitch_deg, -80.0, 80.0);
  require_in_range("trajectory.yaw_deg", initial.yaw_deg, -360.0, 360.0);
  require_in_range("trajectory.speed_mps", initial_speed_mps, 0.0, 1000.0);
  require_in_range("trajectory.rate_hz", rate_hz, 1.0, 10000.0);
  if (segments.empty()) throw_option_error("trajectory.segments", "at least one segment needed");
  double speed = initial_speed_mps;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const Segment& s = segments[i];
    const std::string f = fmt::format("trajectory.segments[{}]", i);
    require_positive(f + ".duration_s", s.duration_s);
    require_in_range(f + ".duration_s", s.duration_s, 0.0, kMaxSegmentS);
    const double n = s.duration_s * rate_hz;
    if (std::abs(n - std::round(n)) > 1e-6) {
      throw_option_error(
          f + ".duration_s",
          fmt::format("{} s is not a whole number of samples at {} Hz", s.duration_s, rate_hz));
    }
    if (s.kind == SegmentKind::static_ && speed != 0.0) {
      throw_option_error(f + ".type", fmt::format("static needs speed 0, the speed is {} m/s "
                                                  "(decelerate first)",
                                                  speed));
    }
    if (s.kind == SegmentKind::sway && !s.oscillation.active()) {
      throw_option_error(f + ".oscillation", "a sway segment needs a non-zero amplitude");
    }
    if (s.oscillation.active()) {
      const Oscillation& o = s.oscillation;
      require_positive(f + ".oscillation.roll_period_s", o.roll_period_s);
      require_positive(f + ".oscillation.pitch_period_s", o.pitch_period_s);
      require_positive(f + ".oscillation.yaw_period_s", o.yaw_period_s);
      require_in_range(f + ".oscillation.roll_amp_deg", o.roll_amp_deg, -30.0, 30.0);
      require_in_range(f + ".oscillation.pitch_amp_deg", o.pitch_amp_deg, -30.0, 30.0);
      require_in_range(f + ".oscillation.yaw_amp_deg", o.yaw_amp_deg, -30.0, 30.0);
      require_positive(f + ".oscillation.ramp_s", o.ramp_s);
      if (2.0 * o.ramp_s > s.duration_s) {
        throw_option_error(f + ".oscillation.ramp_s", "two ramps do not fit into the segment");
      }
    }
    require_in_range(f + ".turn_rate_dps", s.turn_rate_dps, -90.0, 90.0);
    require_in_range(f + ".accel_mps2", s.accel_mps2, -50.0, 50.0);
    if (s.kind == SegmentKind::accelerate) speed += s.accel_mps2 * s.duration_s;
    if (speed < -1e-9) {
      throw_option_error(f + ".accel_mps2",
                         fmt::format("the speed becomes negative ({} m/s)", speed));
    }
    if (std::abs(speed) < 1e-9) speed = 0.0;
  }
  // The simulated log is held whole: seven doubles per sample.
  require_fits_in_memory("trajectory", duration_s() * rate_hz, 7 * sizeof(double),
                         "shorten the segments or lower rate_hz");
}

std::vector<std::string> trajectory_preset_names() {
  return {"static24h", "lake"};
}

TrajectorySpec trajectory_preset(std::string_view name) {
  TrajectorySpec t;
  t.name = std::string(name);
  if (name == "static24h") {
    // Marble bench at the HEU laboratory (navigation.md), 24 h at 100 Hz.
    t.origin = Geodetic::from_degrees(45.7, 126.6, 150.0);
    t.initial = Attitude{0.3, -0.2, 30.0};
    t.rate_hz = 100.0;
    t.segments.push_back(Segment{SegmentKind::static_, 86400.0, 0.0, 0.0, {}});
    return t;
  }
  if (name == "lake") {
    // A ship on a lake (paper §5.2): moored and swaying, then speed and heading changes,
    // a zig-zag manoeuvre and a swaying stop. ~1.3 h at 100 Hz.
    t.origin = Geodetic::from_degrees(29.6, 118.95, 108.0);
    t.initial = Attitude{0.0, 0.0, 60.0};
    t.rate_hz = 100.0;
    Oscillation moored{1.5, 9.0, 0.8, 6.0, 0.5, 20.0, 10.0};
    Oscillation waves{1.0, 10.0, 0.5, 7.0, 0.3, 15.0, 5.0};
    auto seg = [&](SegmentKind k, double d, double a, double r, const Oscillation& o) {
      t.segments.push_back(Segment{k, d, a, r, o});
    };
    seg(SegmentKind::sway, 600.0, 0.0, 0.0, moored);
    seg(SegmentKind::accelerate, 60.0, 0.1, 0.0, waves);  // -> 6 m/s
    seg(SegmentKind::cruise, 900.0, 0.0, 0.0, waves);
    seg(SegmentKind::turn, 90.0, 0.0, -1.0, {});  // 90 deg to starboard
    seg(SegmentKind::cruise, 600.0, 0.0, 0.0, waves);
    seg(SegmentKind::accelerate, 40.0, -0.05, 0.0, {});  // -> 4 m/s
    seg(SegmentKind::turn, 60.0, 0.0, 1.5, {});          // 90 deg to port
    seg(SegmentKind::cruise, 300.0, 0.0, 0.0, waves);
    seg(SegmentKind::turn, 20.0, 0.0, 1.5, {});  // zig-zag
    seg(SegmentKind::turn, 40.0, 0.0, -1.5, {});
    seg(SegmentKind::turn, 20.0, 0.0, 1.5, {});
    seg(SegmentKind::accelerate, 50.0, 0.08, 0.0, {});  // -> 8 m/s
    seg(SegmentKind::cruise, 900.0, 0.0, 0.0, waves);
    seg(SegmentKind::turn, 120.0, 0.0, 1.5, {});  // 180 deg
    seg(SegmentKind::cruise, 600.0, 0.0, 0.0, waves);
    seg(SegmentKind::accelerate, 80.0, -0.1, 0.0, {});  // -> 0
    seg(SegmentKind::sway, 120.0, 0.0, 0.0, moored);
    return t;
  }
  throw_option_error("preset",
                     fmt::format("unknown trajectory preset '{}' (static24h, lake)", name));
}

TrajectorySpec trajectory_from_json(const nlohmann::json& j, std::string_view source) {
  const std::string src(source);
  if (!j.is_object()) throw_input_error(src, 0, "expected a JSON object");
  TrajectorySpec t;
  auto num = [&](const nlohmann::json& o, const std::string& key, double& out,
                 const std::string& where) {
    if (!o.contains(key)) return;
    if (!o.at(key).is_number()) {
      throw_input_error(src, 0, fmt::format("{}{} must be a number", where, key));
    }
    out = o.at(key).get<double>();
  };
  for (const auto& [key, v] : j.items()) {
    static const char* known[] = {"name",      "lat_deg", "lon_deg",   "h_m",     "roll_deg",
                                  "pitch_deg", "yaw_deg", "speed_mps", "rate_hz", "segments"};
    bool ok = false;
    for (const char* k : known) ok = ok || key == k;
    if (!ok) throw_input_error(src, 0, fmt::format("unknown key '{}'", key));
    (void)v;
  }
  if (j.contains("name")) t.name = json_string(j.at("name"), src, "name");
  double lat_deg = t.origin.lat_deg(), lon_deg = t.origin.lon_deg(), h_m = t.origin.h_m;
  num(j, "lat_deg", lat_deg, "");
  num(j, "lon_deg", lon_deg, "");
  num(j, "h_m", h_m, "");
  if (j.contains("lat_deg") || j.contains("lon_deg") || j.contains("h_m")) {
    t.origin = Geodetic::from_degrees(lat_deg, lon_deg, h_m);
  }
  num(j, "roll_deg", t.initial.roll_deg, "");
  num(j, "pitch_deg", t.initial.pitch_deg, "");
  num(j, "yaw_deg", t.initial.yaw_deg, "");
  num(j, "speed_mps", t.initial_speed_mps, "");
  num(j, "rate_hz", t.rate_hz, "");
  if (!j.contains("segments") || !j.at("segments").is_array()) {
    throw_input_error(src, 0, "'segments' must be an array");
  }
  int i = 0;
  for (const auto& s : j.at("segments")) {
    const std::string where = fmt::format("segments[{}].", i++);
    if (!s.is_object()) throw_input_error(src, 0, where + " must be an object");
    Segment seg;
    for (const auto& [key, v] : s.items()) {
      if (key != "type" && key != "duration_s" && key != "accel_mps2" && key != "turn_rate_dps" &&
          key != "oscillation") {
        throw_input_error(src, 0, fmt::format("{}: unknown key '{}'", where, key));
      }
      (void)v;
    }
    if (!s.contains("type") || !s.at("type").is_string()) {
      throw_input_error(src, 0, where + "type missing (static|accelerate|turn|cruise|sway)");
    }
    const std::string type = s.at("type").get<std::string>();
    if (type == "static")
      seg.kind = SegmentKind::static_;
    else if (type == "accelerate")
      seg.kind = SegmentKind::accelerate;
    else if (type == "turn")
      seg.kind = SegmentKind::turn;
    else if (type == "cruise")
      seg.kind = SegmentKind::cruise;
    else if (type == "sway")
      seg.kind = SegmentKind::sway;
    else
      throw_input_error(src, 0, fmt::format("{}type '{}' unknown", where, type));
    num(s, "duration_s", seg.duration_s, where);
    num(s, "accel_mps2", seg.accel_mps2, where);
    num(s, "turn_rate_dps", seg.turn_rate_dps, where);
    if (s.contains("oscillation")) {
      const auto& o = s.at("oscillation");
      if (!o.is_object()) throw_input_error(src, 0, where + "oscillation must be an object");
      for (const auto& [key, v] : o.items()) {
        static const char* known[] = {"roll_amp_deg",   "roll_period_s", "pitch_amp_deg",
                                      "pitch_period_s", "yaw_amp_deg",   "yaw_period_s",
                                      "ramp_s"};
        bool ok = false;
        for (const char* k : known) ok = ok || key == k;
        if (!ok)
          throw_input_error(src, 0, fmt::format("{}oscillation: unknown key '{}'", where, key));
        (void)v;
      }
      const std::string w = where + "oscillation.";
      num(o, "roll_amp_deg", seg.oscillation.roll_amp_deg, w);
      num(o, "roll_period_s", seg.oscillation.roll_period_s, w);
      num(o, "pitch_amp_deg", seg.oscillation.pitch_amp_deg, w);
      num(o, "pitch_period_s", seg.oscillation.pitch_period_s, w);
      num(o, "yaw_amp_deg", seg.oscillation.yaw_amp_deg, w);
      num(o, "yaw_period_s", seg.oscillation.yaw_period_s, w);
      num(o, "ramp_s", seg.oscillation.ramp_s, w);
    }
    t.segments.push_back(seg);
  }
  try {
    t.validate();
  } catch (const OptionError& e) {
    throw_input_error(src, 0, e.what());
  }
  return t;
}

TrajectorySpec read_trajectory(const std::filesystem::path& path) {
  return with_json_errors(
      path.string(), [&] { return trajectory_from_json(read_json_file(path), path.string()); });
}

// ---------------------------------------------------------------------------------------------

struct TrajectoryGenerator::Kin {
  double roll = 0, pitch = 0, yaw = 0;     // rad
  double droll = 0, dpitch = 0, dyaw = 0;  // rad/s
  Eigen::Vector3d vel = Eigen::Vector3d::Zero();
  Eigen::Vector3d acc = Eigen::Vector3d::Zero();  // dv^n/dt
};

TrajectoryGenerator::TrajectoryGenerator(const TrajectorySpec& spec) : spec_(spec) {
  spec_.validate();
  dt_ = 1.0 / spec_.rate_hz;
  total_ = spec_.samples();
  pos_ = Eigen::Vector3d(spec_.origin.lat_rad, spec_.origin.lon_rad, spec_.origin.h_m);
  seg_ = 0;
  seg_t0_ = 0.0;
  seg_yaw0_rad_ = spec_.initial.yaw_deg * kDeg;
  seg_speed0_ = spec_.initial_speed_mps;
  seg_end_k_ = 0;
  start_segment();
}

void TrajectoryGenerator::start_segment() {
  const Segment& s = spec_.segments[seg_];
  seg_end_k_ += static_cast<std::size_t>(std::llround(s.duration_s * spec_.rate_hz));
  seg_constant_ = s.kind == SegmentKind::static_ && !s.oscillation.active();
  if (seg_constant_) {
    // Closed form: the body senses only Earth rate and gravity.
    const Eigen::Matrix3d c_nb =
        dcm_from_attitude(
            Attitude{spec_.initial.roll_deg, spec_.initial.pitch_deg, seg_yaw0_rad_ / kDeg})
            .transpose();
    const EarthPoint e = earth_point(geodetic(pos_), Eigen::Vector3d::Zero());
    const_dtheta_ = c_nb * e.w_ie_n * dt_;
    const_dv_ = c_nb * Eigen::Vector3d(0.0, 0.0, e.g_mps2) * dt_;
  }
}

TrajectoryGenerator::Kin TrajectoryGenerator::kinematics(double t_abs) const {
  const Segment& s = spec_.segments[seg_];
  const double tau = t_abs - seg_t0_;
  Kin k;
  const double turn = s.kind == SegmentKind::turn ? s.turn_rate_dps * kDeg : 0.0;
  const double accel = s.kind == SegmentKind::accelerate ? s.accel_mps2 : 0.0;
  const double yaw_b = seg_yaw0_rad_ + turn * tau;
  const double speed = seg_speed0_ + accel * tau;
  k.roll = spec_.initial.roll_deg * kDeg;
  k.pitch = spec_.initial.pitch_deg * kDeg;
  k.yaw = yaw_b;
  k.dyaw = turn;
  if (s.oscillation.active()) {
    const Oscillation& o = s.oscillation;
    double w = 0, dw = 0, a = 0, da = 0;
    fade(tau, s.duration_s, o.ramp_s, w, dw);
    oscillate(o.roll_amp_deg, o.roll_period_s, tau, w, dw, a, da);
    k.roll += a;
    k.droll += da;
    oscillate(o.pitch_amp_deg, o.pitch_period_s, tau, w, dw, a, da);
    k.pitch += a;
    k.dpitch += da;
    oscillate(o.yaw_amp_deg, o.yaw_period_s, tau, w, dw, a, da);
    k.yaw += a;
    k.dyaw += da;
  }
  const double sy = std::sin(yaw_b);
  const double cy = std::cos(yaw_b);
  k.vel = Eigen::Vector3d(-speed * sy, speed * cy, 0.0);
  k.acc = Eigen::Vector3d(-accel * sy - speed * turn * cy, accel * cy - speed * turn * sy, 0.0);
  return k;
}

void TrajectoryGenerator::next(Eigen::Vector3d& dtheta, Eigen::Vector3d& dv) {
  if (k_ >= total_) {
    dtheta.setZero();
    dv.setZero();
    return;
  }
  const double t0 = static_cast<double>(k_) * dt_;
  if (seg_constant_) {
    dtheta = const_dtheta_;
    dv = const_dv_;
  } else {
    // Position rate through the shared Earth model.
    auto prate = [](const Eigen::Vector3d& p, const Eigen::Vector3d& v) {
      return earth_point(geodetic(p), v).position_rate(v);
    };
    const double h = 0.5 * dt_;
    Eigen::Vector3d w_sum = Eigen::Vector3d::Zero();
    Eigen::Vector3d f_sum = Eigen::Vector3d::Zero();
    Eigen::Vector3d p = pos_;
    Kin ka = kinematics(t0);
    for (int node = 0; node < 3; ++node) {
      const double weight = node == 1 ? 4.0 : 1.0;  // Simpson 1-4-1
      if (node > 0) {
        // RK4 from the previous node to this one.
        const double ta = t0 + (node - 1) * h;
        const Kin km = kinematics(ta + 0.5 * h);
        const Kin kb = kinematics(ta + h);
        const Eigen::Vector3d k1 = prate(p, ka.vel);
        const Eigen::Vector3d k2 = prate(p + 0.5 * h * k1, km.vel);
        const Eigen::Vector3d k3 = prate(p + 0.5 * h * k2, km.vel);
        const Eigen::Vector3d k4 = prate(p + h * k3, kb.vel);
        p += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
        ka = kb;
      }
      const EarthPoint e = earth_point(geodetic(p), ka.vel);
      const Eigen::Matrix3d c_bn =
          dcm_from_attitude(Attitude{ka.roll / kDeg, ka.pitch / kDeg, ka.yaw / kDeg});
      // Body rate from Euler rates, C_b^n = Rz(yaw) Rx(pitch) Ry(roll).
      const double sr = std::sin(ka.roll), cr = std::cos(ka.roll);
      const double sp = std::sin(ka.pitch), cp = std::cos(ka.pitch);
      // Ry(roll)^T (Rx(pitch)^T (0,0,dyaw) + (dpitch,0,0)) + (0,droll,0)
      const Eigen::Vector3d u(ka.dpitch, sp * ka.dyaw, cp * ka.dyaw);  // Rx^T e3 dyaw + e1 dpitch
      const Eigen::Vector3d w_nb(cr * u.x() - sr * u.z(), u.y() + ka.droll,
                                 sr * u.x() + cr * u.z());
      const Eigen::Vector3d w_ib = w_nb + c_bn.transpose() * e.w_in_n();
      const Eigen::Vector3d f_b = c_bn.transpose() * (ka.acc - e.gravity_coriolis(ka.vel));
      w_sum += weight * w_ib;
      f_sum += weight * f_b;
    }
    dtheta = w_sum * (dt_ / 6.0);
    dv = f_sum * (dt_ / 6.0);
    pos_ = p;
  }
  ++k_;
  if (k_ >= seg_end_k_ && k_ < total_) {
    // Hand the end state of this segment to the next one.
    const Segment& s = spec_.segments[seg_];
    if (s.kind == SegmentKind::turn) seg_yaw0_rad_ += s.turn_rate_dps * kDeg * s.duration_s;
    if (s.kind == SegmentKind::accelerate) {
      seg_speed0_ += s.accel_mps2 * s.duration_s;
      if (std::abs(seg_speed0_) < 1e-9) seg_speed0_ = 0.0;
    }
    seg_t0_ = static_cast<double>(k_) * dt_;
    ++seg_;
    start_segment();
  }
}

TruthSample TrajectoryGenerator::truth() const {
  TruthSample s;
  s.t_s = static_cast<double>(k_) * dt_;
  // At the very end the last segment still applies (tau = its duration).
  const Kin k = kinematics(s.t_s);
  s.attitude = Attitude{k.roll / kDeg, k.pitch / kDeg, k.yaw / kDeg};
  s.attitude.yaw_deg -= 360.0 * std::round(s.attitude.yaw_deg / 360.0);
  s.c_bn = dcm_from_attitude(Attitude{k.roll / kDeg, k.pitch / kDeg, k.yaw / kDeg});
  s.vel_enu_mps = k.vel;
  s.pos = geodetic(pos_);
  return s;
}

}  // namespace fogcal
