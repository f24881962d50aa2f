/// @file
/// IMU logs as streams of samples, read chunk by chunk so that memory does not grow with the
/// log (a 24 h, 100 Hz log is 8.6 M samples). Every IMU format fogcal reads is a reader here:
///
///   imu-csv          fogcal's IMU CSV (io/imu_csv.hpp)
///   psins            the PSINS text log (io/psins_imu.hpp)
///   psins-bin32/64   PSINS binary logs: records of 7 little-endian float32 / float64,
///                    gyro increments (rad) x3, accelerometer increments (m/s) x3, time (s)
///   increments       FRD text increments (io/increments_text.hpp)
///
/// `open_imu_reader` picks the format from the name and the first line unless one is given.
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

namespace fogcal {

enum class ImuFormat { automatic, imu_csv, psins, psins_bin32, psins_bin64, increments };
inline constexpr EnumTable<ImuFormat, 6> kImuFormatNames{{{ImuFormat::automatic, "auto"},
                                                          {ImuFormat::imu_csv, "imu-csv"},
                                                          {ImuFormat::psins, "psins"},
                                                          {ImuFormat::psins_bin32, "psins-bin32"},
                                                          {ImuFormat::psins_bin64, "psins-bin64"},
                                                          {ImuFormat::increments, "increments"}}};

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

/// The format of a file: by extension (.imu psins, .bin/.bin64 psins-bin64, .bin32
/// psins-bin32), else by content (the `# fogcal-imu` line: imu-csv; otherwise increments).
ImuFormat detect_imu_format(const std::filesystem::path& path);
/// Opens a reader (format `automatic`: detect_imu_format).
std::unique_ptr<ImuReader> open_imu_reader(const std::filesystem::path& path,
                                           ImuFormat format = ImuFormat::automatic);
/// A reader over a log in memory (not owned: `log` must outlive the reader).
std::unique_ptr<ImuReader> memory_imu_reader(const RawImuLog& log);
/// Reads a whole log.
RawImuLog read_imu_log(const std::filesystem::path& path, ImuFormat format = ImuFormat::automatic);
/// Drains a reader into memory.
RawImuLog read_all(ImuReader& reader);

/// The number of samples per chunk the library's stream consumers use.
inline constexpr std::size_t kImuChunkSamples = 1u << 14;

}  // namespace fogcal
