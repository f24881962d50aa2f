#include "fogcal/io/imu_log.hpp"

#include <cmath>

#include <fmt/format.h>

#include "fogcal/core/error.hpp"
#include "fogcal/geo/units.hpp"

namespace fogcal {

namespace {

bool kind_unit_ok(ImuKind k, GyroUnit g, AccelUnit a) {
  if (k == ImuKind::rate) return g != GyroUnit::rad && a != AccelUnit::mps;
  return (g == GyroUnit::counts || g == GyroUnit::rad) && a == AccelUnit::mps;
}

}  // namespace

GyroUnit parse_gyro_rate_unit(std::string_view text, std::string_view field) {
  const GyroUnit u = parse_enum(kGyroUnitNames, text, field);
  if (u == GyroUnit::rad) {
    throw_option_error(field,
                       "'rad' is an increment unit; static data are rates: counts | deg/h "
                       "| deg/s | rad/s");
  }
  return u;
}

void ImuHeader::validate() const {
  if (!kind_unit_ok(kind, gyro_unit, accel_unit)) {
    throw_input_error(source, 0,
                      fmt::format("kind={} does not go with gyro_unit={} accel_unit={} (rate: "
                                  "counts|deg/h|deg/s|rad/s and m/s^2|g; increment: counts|rad "
                                  "and m/s)",
                                  to_string(kind), to_string(gyro_unit), to_string(accel_unit)));
  }
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) {
    throw_input_error(source, 0, fmt::format("dt_s must be > 0, found {}", dt_s));
  }
}

ImuLog imu_log_like(const ImuHeader& h) {
  ImuLog out;
  out.source = h.source;
  out.dt_s = h.dt_s;
  out.pos0 = h.pos0;
  out.att0 = h.att0;
  out.vel0_enu = h.vel0_enu;
  out.gravity_mps2 = h.gravity_mps2;
  return out;
}

void RawImuLog::validate() const {
  ImuHeader::validate();
  const auto n = static_cast<Eigen::Index>(t_s.size());
  if (gyro.cols() != n || accel.cols() != n) {
    throw_input_error(source, 0,
                      fmt::format("{} time stamps but {} gyro and {} accelerometer samples",
                                  t_s.size(), gyro.cols(), accel.cols()));
  }
}

Eigen::Vector3d gyro_model_rate(const ImuHeader& h, const Eigen::Vector3d& g, double T) {
  const bool inc = h.kind == ImuKind::increment;
  switch (h.gyro_unit) {
    case GyroUnit::counts:
      return inc ? Eigen::Vector3d(g / T) : g;
    case GyroUnit::dph:
      return g;
    case GyroUnit::dps:
      return g * units::kHour;
    case GyroUnit::rad_s:
      return g / units::kDph;
    case GyroUnit::rad:
      return g / (T * units::kDph);
  }
  return g;
}

Eigen::Vector3d accel_increment_mps(const ImuHeader& h, const Eigen::Vector3d& a, double T) {
  switch (h.accel_unit) {
    case AccelUnit::mps2:
      return a * T;
    case AccelUnit::g:
      return a * (units::kStandardGravity * T);
    case AccelUnit::mps:
      return a;
  }
  return a;
}

}  // namespace fogcal
