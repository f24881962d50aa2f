/// @file
/// IMU logs in memory, whatever file they came from. Body frame Right-Forward-Up (readers of
/// other conventions convert at the edge), time stamps at the end of each sample interval.
///
/// - `ImuHeader`: what a log states about itself: the kind of sample (a mean rate over the
///   interval, or its integral), the units of both sensors, the nominal interval, and the
///   site, initial attitude and velocity when the format carries them.
/// - `RawImuLog`: the samples as stored, in the header's units, so that the same log can be
///   re-compensated with any coefficient set. The streaming readers (io/imu_reader.hpp) deliver
///   the same samples chunk by chunk.
/// - `ImuLog`: SI increments (angle rad, velocity m/s) after compensation, what the alignment
///   and the mechanisation consume.
///
/// Units (the `*_unit` fields): gyro `counts` = the raw FOG output N of the model
/// N = K (E w + w0) (a rate in output units, or per interval for increments; needs
/// coefficients), `deg/h`, `deg/s`, `rad/s` (rates) or `rad` (increments); accelerometer
/// `m/s^2`, `g` (9.80665 m/s^2; rates) or `m/s` (increments).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "fogcal/core/enum_names.hpp"
#include "fogcal/geo/attitude.hpp"
#include "fogcal/geo/geodetic.hpp"

namespace fogcal {

enum class ImuKind { rate, increment };
enum class GyroUnit { counts, dph, dps, rad_s, rad };
enum class AccelUnit { mps2, g, mps };

inline constexpr EnumTable<ImuKind, 2> kImuKindNames{
    {{ImuKind::rate, "rate"}, {ImuKind::increment, "increment"}}};
inline constexpr EnumTable<GyroUnit, 5> kGyroUnitNames{{{GyroUnit::counts, "counts"},
                                                        {GyroUnit::dph, "deg/h"},
                                                        {GyroUnit::dps, "deg/s"},
                                                        {GyroUnit::rad_s, "rad/s"},
                                                        {GyroUnit::rad, "rad"}}};
inline constexpr EnumTable<AccelUnit, 3> kAccelUnitNames{
    {{AccelUnit::mps2, "m/s^2"}, {AccelUnit::g, "g"}, {AccelUnit::mps, "m/s"}}};

inline std::string_view to_string(ImuKind k) {
  return enum_name(kImuKindNames, k);
}
inline std::string_view to_string(GyroUnit u) {
  return enum_name(kGyroUnitNames, u);
}
inline std::string_view to_string(AccelUnit u) {
  return enum_name(kAccelUnitNames, u);
}

/// Gyro unit of a rate unit name for static data ("counts", "deg/h", "deg/s", "rad/s").
GyroUnit parse_gyro_rate_unit(std::string_view text, std::string_view field);

struct ImuHeader {
  std::string source;  ///< file name, for messages
  ImuKind kind = ImuKind::rate;
  GyroUnit gyro_unit = GyroUnit::counts;
  AccelUnit accel_unit = AccelUnit::mps2;
  double dt_s = 0.0;                        ///< nominal sample interval, s
  bool has_accel = true;                    ///< false: the accelerometer columns are absent (zeros)
  std::optional<Geodetic> pos0;             ///< initial position
  std::optional<Attitude> att0;             ///< initial attitude
  std::optional<Eigen::Vector3d> vel0_enu;  ///< initial ENU velocity, m/s
  std::optional<double> gravity_mps2;       ///< local g stated by the file (PSINS)

  /// InputError (naming `source`) for a kind/unit pair that does not go together or dt_s <= 0.
  void validate() const;
};

/// Samples in the header's units; column k = sample k. Invariant: t_s, gyro and accel have
/// the same number of samples (validate()).
struct RawImuLog : ImuHeader {
  std::vector<double> t_s;  ///< end of each sample interval, s
  Eigen::Matrix3Xd gyro;
  Eigen::Matrix3Xd accel;

  std::size_t size() const { return t_s.size(); }
  /// The header checks and equal sample counts.
  void validate() const;
};

/// SI increments (after compensation).
struct ImuLog {
  std::vector<double> t_s;      ///< time stamp at the end of each sample interval, s
  Eigen::Matrix3Xd dtheta_rad;  ///< angle increments, rad (column k = sample k)
  Eigen::Matrix3Xd
      dv_mps;          ///< velocity increments, m/s (no columns when there is no accelerometer)
  double dt_s = 0.0;   ///< nominal sample interval, s
  std::string source;  ///< file name, for messages
  std::optional<Attitude> att0;
  std::optional<Eigen::Vector3d> vel0_enu;
  std::optional<Geodetic> pos0;
  std::optional<double> gravity_mps2;

  std::size_t size() const { return t_s.size(); }
  bool has_accel() const { return dv_mps.cols() == dtheta_rad.cols() && dv_mps.cols() > 0; }
};

/// An ImuLog without samples carrying the header's metadata (source, dt, initial position,
/// attitude, velocity, gravity): the start of every conversion to SI increments.
ImuLog imu_log_like(const ImuHeader& h);

/// The gyro sample `g` as a rate in the FOG model's input units (algorithms.md §1): output
/// units for `counts`, deg/h for physical units (an identity coefficient set then leaves it
/// unchanged). `interval_s` is the sample's own interval.
Eigen::Vector3d gyro_model_rate(const ImuHeader& h, const Eigen::Vector3d& g, double interval_s);
/// The accelerometer sample as a velocity increment over the interval, m/s.
Eigen::Vector3d accel_increment_mps(const ImuHeader& h, const Eigen::Vector3d& a,
                                    double interval_s);

}  // namespace fogcal
