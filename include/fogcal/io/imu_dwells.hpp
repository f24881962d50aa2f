/// @file
/// A hand-rotated multi-position IMU log cut into what calibration uses (spec/full-imu.md): the
/// static dwells, each reduced to the robust mean outputs of both triads, and the transitions
/// between consecutive dwells, each kept whole as the gyro samples that carry the rotation.
///
/// Dwells: by the `position` labels of a samples CSV when it has them (each contiguous run of a
/// label other than "" and "transition" is a dwell), otherwise by the static-segment detector
/// of io/static_segments.hpp on the gyro rates (runs of steady 1 s windows, at least
/// `segments.min_duration_s` long, trimmed by one window at both ends: the averaged part is
/// truly static). Means: robust_mean (median, outlier rejection) per triad.
///
/// Gaps: a time step longer than `max_gap_s` (default 5 nominal intervals) inside a dwell splits
/// it into pieces labelled `<label>.1`, `<label>.2` ... (each a dwell of its own when long
/// enough); smaller missing stretches inside a dwell are harmless (the mean does not need every
/// sample).
///
/// Temperature: when the log has one per sample, each dwell carries the mean over its averaged
/// part (fogcal does not model temperature terms; calibration reports the span).
///
/// Short dwells: a dwell (or piece) whose averaged part is shorter than `min_dwell_s` is
/// dropped, with a warning naming it; the dwells that are kept weigh by their length (the noise
/// model of calib/imu_problem.hpp uses dwell_s). The log is refused only when fewer than
/// `min_dwells` dwells remain; whether they determine the model is the rank analysis' business
/// (calib/imu_least_squares.hpp), not a fixed count's.
///
/// Transition between consecutive kept dwells a -> b: the samples from `margin_samples` before
/// the end of a's averaged part to `margin_samples` after the start of b's, i.e. it starts and
/// ends inside the static parts so that no motion is lost (across a dropped short dwell it
/// integrates through that dwell: still one rotation from a to b; a short piece split off a or b
/// at a gap has that dwell's attitude, so the turn starts or ends in it instead, which keeps the
/// gap out of the turn, when the piece's mean specific force is within `anchor_tilt_rad` of the
/// dwell's (not moved in the gap); the drop warning says which turn it anchors); plus the sample
/// before it
/// (the coning term's history). Every time step inside it must be the nominal interval
/// +-`step_tolerance`: a transition with a gap or a rate change would lose or mis-scale part of
/// the rotation and is dropped, with a warning in `transition_warnings` (only the rotation
/// source uses transitions; a gap that split a dwell is not reported twice).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "fogcal/geo/geodetic.hpp"
#include "fogcal/io/imu_log.hpp"
#include "fogcal/io/imu_samples.hpp"
#include "fogcal/io/static_segments.hpp"

namespace fogcal {

struct ImuDwell {
  std::string label;
  double start_s = 0.0;  ///< start of the averaged part, s from the start of the log
  double dwell_s = 0.0;  ///< length of the averaged part, s
  Eigen::Vector3d gyro = Eigen::Vector3d::Zero();   ///< mean gyro rate, FOG model input units
  Eigen::Vector3d accel = Eigen::Vector3d::Zero();  ///< mean specific force, m/s^2
  std::size_t begin = 0, end = 0;                   ///< averaged samples [begin, end) of the log
  /// Mean temperature over the averaged part, deg C, when the log has a temperature column.
  std::optional<double> temp_c;
};

/// The gyro samples of the transition from dwell `from` to dwell `from + 1` (of the kept dwells).
struct ImuTransition {
  int from = 0;
  double start_s = 0.0;  ///< start of the first integrated sample interval, s from the log start
  double dt_s = 0.0;     ///< sample interval
  /// 3 x (n + 1) rates in the FOG model's input units: column 0 is the sample before the
  /// integrated ones (history of the coning term only), columns 1..n are integrated.
  Eigen::Matrix3Xd gyro;

  int samples() const { return static_cast<int>(gyro.cols()) - 1; }
  double duration_s() const { return samples() * dt_s; }
};

struct ImuDwellData {
  std::string source;
  GyroUnit gyro_unit = GyroUnit::counts;  ///< counts (raw outputs) or deg/h
  bool has_accel = true;
  double dt_s = 0.0;
  std::optional<Geodetic> site;  ///< from the log header, when it has one
  std::vector<ImuDwell> dwells;  ///< in time order
  /// Between consecutive dwells, in order of `from` (at most one per pair; a pair whose
  /// transition was dropped has none); empty when the data come without samples (means only).
  std::vector<ImuTransition> transitions;
  /// What the cutting dropped or split (short dwells, dwells split at a gap), one sentence
  /// each: calibration reports them as warnings.
  std::vector<std::string> warnings;
  /// Transitions dropped for a gap or a rate change: warnings only where the rotation source
  /// is used.
  std::vector<std::string> transition_warnings;

  int size() const { return static_cast<int>(dwells.size()); }
  /// InputError naming `source` when the arrays disagree (transition order, sample counts).
  void check_consistent() const;
};

struct DwellExtractionOptions {
  StaticSegmentOptions segments;  ///< the detector, for logs without labels
  double min_dwell_s = 30.0;      ///< shorter dwells (or pieces) are dropped, with a warning
  /// Fewer kept dwells: refused. A floor only (one dwell has no attitude change, two give one
  /// turn); what the dwells determine is decided by the rank analysis.
  int min_dwells = 3;
  /// A longer time step inside a dwell splits it, s; 0: 5 nominal sample intervals.
  double max_gap_s = 0.0;
  int margin_samples = 10;       ///< transition ends inside the static parts, samples
  double step_tolerance = 0.25;  ///< relative deviation of a time step inside a transition
  /// A short piece split off a dwell at a gap anchors the turn next to it in the dwell's place
  /// only when its mean specific force is within this angle of the dwell's, rad (~21")
  double anchor_tilt_rad = 1e-4;
  void validate() const;  ///< OptionError naming the field
  /// max_gap_s, or its default for the sample interval dt_s.
  double max_gap_for(double dt_s) const { return max_gap_or_default(max_gap_s, dt_s); }
};

/// Cuts a log into dwells and transitions (see the file comment).
ImuDwellData extract_imu_dwells(const ImuSamples& log, const DwellExtractionOptions& options = {});

}  // namespace fogcal
