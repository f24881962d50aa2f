/// @file
/// The navigation pipeline: raw IMU samples -> gyro compensation with a coefficient set
/// (fog_model.hpp, w_hat = E^-1 (K^-1 N - w0)) -> alignment -> mechanisation -> errors.
/// This is how fogcal judges a coefficient set (paper §5, Tables 5 and 6): re-navigate the same
/// stored log with each set. The log is read once, as a stream (io/imu_reader.hpp), and every
/// set navigates it chunk by chunk (in parallel over the sets): memory does not grow with the
/// log beyond the alignment window and the outputs kept.
///
/// Gyro compensation per sample k with interval T_k:
///   N_k = the rate in the FOG model's input units (io/imu_log.hpp gyro_model_rate);
///   w_k = E^-1 (K^-1 N_k - w0) in deg/h with the coefficients, else N_k;
///   dtheta_k = w_k T_k (rad).
/// Accelerometers are used as stored (m/s^2 * T_k or m/s).
///
/// Gaps (time steps longer than 1.5 nominal intervals: missing rows): up to `max_gap_s` they are
/// bridged; a longer one refuses the log (InputError with the gap's time) unless `on_gap` is
/// `bridge`. Bridging integrates across a gap with its own time step, holding the rate of the
/// sample after it (rates x T; increments x T / dt): the motion during the gap is not seen, and
/// the result says how many gaps were bridged (gap_warning()).
///
/// Errors: against the reference (GNSS/DGPS or truth) when given, else against the initial
/// position (a static run does not move).
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "fogcal/core/enum_names.hpp"
#include "fogcal/io/imu_log.hpp"
#include "fogcal/io/imu_reader.hpp"
#include "fogcal/io/trajectory_log.hpp"
#include "fogcal/model/coefficients.hpp"
#include "fogcal/model/fog_model.hpp"
#include "fogcal/model/imu_coefficients.hpp"
#include "fogcal/nav/alignment.hpp"
#include "fogcal/nav/mechanisation.hpp"
#include "fogcal/nav/metrics.hpp"

namespace fogcal::nav {

/// What navigation does at a gap longer than NavigateOptions::max_gap_s.
enum class OnGap { refuse, bridge };
inline constexpr EnumTable<OnGap, 2> kOnGapNames{
    {{OnGap::refuse, "refuse"}, {OnGap::bridge, "bridge"}}};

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
  /// Keep the trajectory in the result (every output_interval_s). Off: only the errors are kept
  /// and the points go to the sink, so memory stays flat whatever the log length.
  bool keep_trajectory = true;
  double max_gap_s = 0.0;        ///< longest gap bridged without asking, s; 0: 5 sample intervals
  OnGap on_gap = OnGap::refuse;  ///< at a longer gap

  void validate() const;  ///< OptionError naming the field
};

struct NavigateResult {
  AlignmentResult alignment;
  TrajectoryLog trajectory;  ///< from the end of alignment, every output_interval_s (if kept)
  PositionErrors errors;
  std::string error_reference;  ///< "start position" or the reference's source
  Geodetic initial_position;
  double duration_s = 0.0;  ///< navigation time after alignment
  std::size_t samples = 0;  ///< samples navigated
  double wall_s = 0.0;
  std::size_t gaps = 0;             ///< gaps bridged (time steps over 1.5 sample intervals)
  std::size_t missing_samples = 0;  ///< the rows they lack
  double first_gap_t_s = 0.0;       ///< time stamp before the first gap
  double longest_gap_s = 0.0;

  std::string summary() const;  ///< one line
  /// One sentence on the gaps bridged; empty when there were none.
  std::string gap_warning() const;
};

/// Receives the trajectory points of set `set` as they are computed (output_interval_s apart).
using TrajectorySink = std::function<void(std::size_t set, const TrajectoryPoint& point)>;
/// Progress: the fraction of the log read (0..1).
using NavigateProgress = std::function<void(double fraction)>;

/// Per-sample compensation of raw samples into SI increments with one coefficient set (nullptr:
/// identity): the gyro through the FOG model, the accelerometer through its model
/// (model/accel_model.hpp) when the set has one. OptionError when raw counts come without
/// coefficients.
class Compensator {
 public:
  Compensator(const ImuHeader& header, const Coefficients* gyro,
              const AccelCoefficients* accel = nullptr);
  void apply(const Eigen::Vector3d& gyro, const Eigen::Vector3d& accel, double interval_s,
             Eigen::Vector3d& dtheta_rad, Eigen::Vector3d& dv_mps) const;

 private:
  const ImuHeader& header_;
  CompensationMap<double> map_{};
  bool have_map_ = false;
  std::optional<AccelCoefficients> accel_;
};

/// SI increments of samples [begin, end) after gyro compensation (see the file comment).
ImuLog compensate_log(const RawImuLog& log, const Coefficients* gyro, std::size_t begin = 0,
                      std::size_t end = static_cast<std::size_t>(-1));

/// Navigates the stream once with every set (nullptr entries: identity), in parallel over the
/// sets; results in the order of `sets`.
std::vector<NavigateResult> navigate_stream(ImuReader& reader,
                                            const std::vector<const ImuCoefficients*>& sets,
                                            const NavigateOptions& options,
                                            const TrajectoryLog* reference = nullptr,
                                            const TrajectorySink& sink = {},
                                            const NavigateProgress& progress = {});

/// Navigates a raw log in memory with a gyro coefficient set (nullptr: identity; required for
/// raw counts).
NavigateResult navigate(const RawImuLog& log, const Coefficients* gyro,
                        const NavigateOptions& options, const TrajectoryLog* reference = nullptr);
/// Navigates SI increments (PSINS logs, text increments, ideal simulations).
NavigateResult navigate(const ImuLog& log, const NavigateOptions& options,
                        const TrajectoryLog* reference = nullptr);
/// One run per coefficient set over one reading of the log; results in the order of `sets`.
std::vector<NavigateResult> navigate_each(const RawImuLog& log,
                                          const std::vector<Coefficients>& sets,
                                          const NavigateOptions& options,
                                          const TrajectoryLog* reference = nullptr);
std::vector<NavigateResult> navigate_each(const RawImuLog& log,
                                          const std::vector<ImuCoefficients>& sets,
                                          const NavigateOptions& options,
                                          const TrajectoryLog* reference = nullptr);

}  // namespace fogcal::nav
