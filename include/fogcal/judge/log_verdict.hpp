/// @file
/// Several coefficient sets on one real log (`fogcal navigate --coefficients a.json,b.json`):
/// the log is read once and navigated with every set (nav::navigate_stream), and, beside the
/// measured errors, the linear error model of nav/error_sensitivity.hpp measured on the log
/// itself: the first set and its 12 perturbations ride along in the same pass, giving H at the
/// first set. Without the truth, the model is anchored at the first set's measured final error:
/// set s is predicted at e_first + H (c_s - c_first), and its covariance (judge/
/// coefficient_set.hpp) gives the ± of that prediction: how far the set's own uncertainty
/// moves its final error on this log. A difference between two sets smaller than their ± is not
/// a verdict.
#pragma once

#include <optional>
#include <vector>

#include "fogcal/io/imu_reader.hpp"
#include "fogcal/io/trajectory_log.hpp"
#include "fogcal/judge/coefficient_set.hpp"
#include "fogcal/nav/error_sensitivity.hpp"
#include "fogcal/nav/navigate.hpp"

namespace fogcal::judge {

struct LogVerdict {
  std::vector<nav::NavigateResult> runs;  ///< in the order of the sets
  std::optional<nav::ErrorSensitivity> sensitivity;
  std::vector<nav::PredictedError> predicted;  ///< per set, when there is a sensitivity
};

/// Navigates the stream with every set (an empty list: the identity). `predict`: also the 12
/// perturbations of the first set and the predictions (needs at least one set). The sink sees
/// the sets' own indices only; progress is the fraction of the log read.
LogVerdict navigate_sets(ImuReader& reader, const std::vector<CoefficientSet>& sets,
                         const nav::NavigateOptions& options, const TrajectoryLog* reference,
                         bool predict, const nav::TrajectorySink& sink = {},
                         const nav::NavigateProgress& progress = {});

}  // namespace fogcal::judge
