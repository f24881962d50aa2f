/// @file
/// IMU logs as streams of samples, read chunk by chunk so that memory does not grow with the
/// log (a 24 h, 100 Hz log is 8.6 M samples). Every IMU format fogcal reads is a reader here:
///
///   imu-csv          fogcal's IMU CSV (io/imu_csv.hpp)
///   psins            the PSINS text log (io/psins_imu.hpp)
///   psins-bin32/64   PSINS binary logs: records of 7 little-endian float32 / float64,
///                    gyro increments (rad) x3, accelerometer increments (m/s) x3, time (s)
///   increments       FRD text increments (io/increments_text.hpp)
///   csv              delimited text with a column map (io/delimited_csv.hpp)
///
/// `open_imu_reader` picks the format by io/log_format.hpp's `detect_format` unless one is
/// given (a delimited layout given in `csv` implies `csv`).
/// Readers check what they read as they go (time steps, field counts, finite values) and throw
/// InputError naming file:line (binary: the record) at the first fault. A time step longer than
/// 1.5 sample intervals (missing rows) is no fault of the file's: it is passed on, and each
/// consumer judges it (calibrate reports it, navigate refuses or bridges it, allan refuses it).
#pragma once

#include <cstddef>
#include <filesystem>
#include <memory>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "fogcal/core/enum_names.hpp"
#include "fogcal/io/imu_log.hpp"
#include "fogcal/io/log_format.hpp"

namespace fogcal {

/// The stream formats are those of the format table whose content is `stream`.
using ImuFormat = LogFormat;

struct DelimitedCsvOptions;
struct AxesMap;

/// A block of consecutive samples in the header's units (column k = sample k of the block).
struct ImuChunk {
  std::vector<double> t_s;
  Eigen::Matrix3Xd gyro;
  Eigen::Matrix3Xd accel;
  std::size_t size() const { return t_s.size(); }
  /// Empties the block and reserves room for `n` samples (no allocation when already there).
  void reset(std::size_t n);
  void push(double t, const Eigen::Vector3d& g, const Eigen::Vector3d& a);
};

class ImuReader {
 public:
  virtual ~ImuReader() = default;
  const ImuHeader& header() const { return header_; }
  /// Replaces `chunk` by the next up to `max_samples` samples; false when none are left.
  virtual bool read(ImuChunk& chunk, std::size_t max_samples) = 0;
  /// Samples delivered so far.
  std::size_t samples_read() const { return samples_; }
  /// How much of the log has been read, 0..1 (for progress reports).
  virtual double fraction_read() const = 0;

 protected:
  ImuHeader header_;
  std::size_t samples_ = 0;
};

/// The format of an IMU log: detect_format (io/log_format.hpp), InputError naming the file
/// when that is not a stream format (a positions or samples CSV).
ImuFormat detect_imu_format(const std::filesystem::path& path);
/// Opens a reader (format `automatic`: `csv` when `csv` gives a layout, else
/// detect_imu_format); `csv` is the layout and units of a delimited log (default: from its
/// header, rates in counts and m/s^2).
std::unique_ptr<ImuReader> open_imu_reader(const std::filesystem::path& path,
                                           ImuFormat format = ImuFormat::automatic);
std::unique_ptr<ImuReader> open_imu_reader(const std::filesystem::path& path, ImuFormat format,
                                           const DelimitedCsvOptions& csv);
/// `reader` seen in fogcal's body frame: every chunk's gyro and accelerometer triads taken from
/// the file's body axes onto fogcal's by `map` (io/axes_map.hpp, v_fogcal = M v_file), and the
/// header's initial attitude with them (C_b^n of fogcal's body = C_b^n of the file's times M^T).
/// The reader itself for the identity.
std::unique_ptr<ImuReader> map_axes(std::unique_ptr<ImuReader> reader, const AxesMap& map);
/// A reader over a log in memory (not owned: `log` must outlive the reader).
std::unique_ptr<ImuReader> memory_imu_reader(const RawImuLog& log);
/// Reads a whole log.
RawImuLog read_imu_log(const std::filesystem::path& path, ImuFormat format = ImuFormat::automatic);
RawImuLog read_imu_log(const std::filesystem::path& path, ImuFormat format,
                       const DelimitedCsvOptions& csv);
/// Drains a reader into memory; `expected_samples` (e.g. from the file size) is reserved up
/// front so that the arrays of a long log are not grown and copied.
RawImuLog read_all(ImuReader& reader, std::size_t expected_samples = 0);

/// The number of samples per chunk the library's stream consumers use.
inline constexpr std::size_t kImuChunkSamples = 1u << 14;

}  // namespace fogcal
