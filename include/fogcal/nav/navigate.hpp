/// @file
/// The navigation pipeline: raw IMU log -> gyro compensation with a coefficient set
/// (fog_model.hpp, w_hat = E^-1 (K^-1 N - w0)) -> alignment -> mechanisation -> errors.
/// This is how fogcal judges a coefficient set (paper §5, Tables 5 and 6): re-navigate the same
/// stored log with each set. The log is only read, so one in-memory log can be navigated with
/// several sets at once (`navigate_each`, in parallel).
///
/// Gyro compensation per sample k with interval T_k:
///   N_k = the output rate (gyro_unit output: the stored rate, or counts / T_k); for logs in
///         physical units the rate in deg/h (an identity coefficient set K = 1 leaves it as is);
///   w_k = E^-1 (K^-1 N_k - w0) in deg/h with the coefficients, else N_k;
///   dtheta_k = w_k T_k (rad).
/// Accelerometers are used as stored (m/s^2 * T_k or m/s).
///
/// Errors: against the reference (GNSS/DGPS or truth) when given, else against the initial
/// position (a static run does not move).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>

#include "fogcal/io/imu_csv.hpp"
#include "fogcal/io/imu_log.hpp"
#include "fogcal/io/trajectory_log.hpp"
#include "fogcal/model/coefficients.hpp"
#include "fogcal/nav/alignment.hpp"
#include "fogcal/nav/mechanisation.hpp"
#include "fogcal/nav/metrics.hpp"

namespace fogcal::nav {

struct NavigateOptions {
  AlignmentOptions alignment;
  MechanisationOptions mechanisation;
  /// Initial position. Default: the log header, else the reference at the start time;
  /// OptionError when neither exists.
  std::optional<Geodetic> initial_position;
  /// Attitude for the reference alignment. Default: the reference CSV's attitude at the start,
  /// else the log header.
  std::optional<Attitude> reference_attitude;
  double output_interval_s = 1.0;  ///< trajectory/error sampling
  double max_duration_s = 0.0;     ///< navigate at most this long after alignment (0 = all)

  void validate() const;  ///< OptionError naming the field
};

struct NavigateResult {
  AlignmentResult alignment;
  TrajectoryLog trajectory;  ///< from the end of alignment, every output_interval_s
  PositionErrors errors;
  std::string error_reference;  ///< "start position" or the reference's source
  Geodetic initial_position;
  double duration_s = 0.0;  ///< navigation time after alignment
  std::size_t samples = 0;  ///< samples navigated
  double wall_s = 0.0;

  std::string summary() const;  ///< one line
};

/// The summary keys: alignment {roll_deg, pitch_deg, yaw_deg, lat_est_deg, method}, duration_s,
/// samples, final/max/rms_position_error_m, final_north_error_m, final_east_error_m,
/// final_position_error_nmi, error_reference, wall_s.
nlohmann::json summary_json(const NavigateResult& r);

/// SI increments of samples [begin, end) after gyro compensation (see the file comment).
/// OptionError when a raw-output log comes without coefficients.
ImuLog compensate_log(const RawImuLog& log, const Coefficients* gyro, std::size_t begin = 0,
                      std::size_t end = static_cast<std::size_t>(-1));

/// Navigates a raw log with a gyro coefficient set (nullptr: identity; required for raw outputs).
NavigateResult navigate(const RawImuLog& log, const Coefficients* gyro,
                        const NavigateOptions& options, const TrajectoryLog* reference = nullptr);
/// Navigates SI increments (PSINS logs, text increments, ideal simulations).
NavigateResult navigate(const ImuLog& log, const NavigateOptions& options,
                        const TrajectoryLog* reference = nullptr);
/// One run per coefficient set, in parallel; results in the order of `sets`.
std::vector<NavigateResult> navigate_each(const RawImuLog& log,
                                          const std::vector<Coefficients>& sets,
                                          const NavigateOptions& options,
                                          const TrajectoryLog* reference = nullptr);

}  // namespace fogcal::nav
