/// @file
/// From raw samples to static positions.
///
/// Robust position mean: per axis, the median and a robust scale, max(1.4826 MAD, std of the
/// central 98 % of samples, the data's resolution step) — the last two keep quantised data (MAD
/// 0; one-count steps carrying the sub-count mean) usable; samples further than `reject_sigma`
/// scales from the median on any axis are dropped, the rest averaged: spikes never bias a mean.
///
/// Static-segment detector (unlabelled logs): the log is cut into windows of `window_s`; each
/// window is summarised by its per-axis 10 %-trimmed mean (immune to spikes, not quantised like a
/// median of integer counts). Their noise: 1.4826 MAD of successive differences, at least sqrt(2/w)
/// x the median within-window std (quantised data); a window whose median differs from the previous
/// one by more than max(`threshold_sigma` x noise, `min_threshold`) on any axis starts a
/// new segment or marks a motion. Runs of steady windows at least `min_duration_s` long become
/// positions, trimmed by `trim_windows` windows at both ends (settling after a move). A steady
/// rotation also looks steady, so runs whose rate norm is outside 0.5-1.5 x the median run's norm
/// are dropped (a static triad senses the Earth rate at every attitude).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "fogcal/io/samples.hpp"
#include "fogcal/model/static_positions.hpp"

namespace fogcal {

struct StaticSegmentOptions {
  double window_s = 1.0;
  double threshold_sigma = 8.0;
  double min_threshold = 0.0;  ///< output units; floor for very quiet data
  double min_duration_s = 10.0;
  int trim_windows = 1;
  double reject_sigma = 5.0;  ///< robust-mean outlier rejection
  /// A longer time step between adjacent rows of a position splits it, s; 0: 5 sample intervals.
  double max_gap_s = 0.0;

  void validate() const;  ///< OptionError naming the field
};

struct StaticSegment {
  std::size_t begin = 0;  ///< first sample
  std::size_t end = 0;    ///< one past the last sample
};

/// Robust mean of rows [begin, end) of X (see the file comment).
Eigen::Vector3d robust_mean(const Eigen::Matrix<double, Eigen::Dynamic, 3>& X, std::size_t begin,
                            std::size_t end, double reject_sigma);

/// Static segments of a rate-type sample series sampled every dt_s.
std::vector<StaticSegment> detect_static_segments(const Eigen::Matrix<double, Eigen::Dynamic, 3>& N,
                                                  double dt_s, const StaticSegmentOptions& options);

/// Positions from samples: by label when the log has labels, else by detection. A position with
/// a gap longer than `max_gap_s` is split into pieces label.1, label.2 ... (pieces shorter than
/// `min_duration_s` dropped); the splits and the log's missing rows are in `warnings`.
StaticPositions positions_from_samples(const SampleLog& log, const StaticSegmentOptions& options);

}  // namespace fogcal
