/// @file
/// The concrete IMU readers behind open_imu_reader (internal to module io), and the checks
/// they share: time stamps strictly increasing by the nominal interval (+-50 %).
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "fogcal/io/imu_reader.hpp"

namespace fogcal::io::detail {

std::unique_ptr<ImuReader> make_imu_csv_reader(const std::filesystem::path& path);
std::unique_ptr<ImuReader> make_psins_text_reader(const std::filesystem::path& path);
/// `value_bytes` 4 (float32) or 8 (float64).
std::unique_ptr<ImuReader> make_psins_binary_reader(const std::filesystem::path& path,
                                                    int value_bytes);
std::unique_ptr<ImuReader> make_increments_reader(const std::filesystem::path& path);

/// Checks each new time stamp against the previous one: it must increase, by at least half the
/// nominal interval dt_s. A step longer than 1.5 dt_s is a gap (missing rows): counted, not
/// refused — calibration reports it, navigation refuses it unless told to bridge it.
/// Returns an empty string when the stamp is fine, else what is wrong with it.
class TimeStepCheck {
 public:
  explicit TimeStepCheck(double dt_s = 0.0) : dt_s_(dt_s) {}
  std::string check(double t);
  double dt_s() const { return dt_s_; }  ///< 0 until known (learnt from the first step)
  std::size_t count() const { return count_; }
  std::size_t gaps() const { return gaps_; }  ///< steps longer than 1.5 dt_s so far

 private:
  double dt_s_;
  double prev_ = 0.0;
  std::size_t count_ = 0;
  std::size_t gaps_ = 0;
};

}  // namespace fogcal::io::detail
