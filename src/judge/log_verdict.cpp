#include "fogcal/judge/log_verdict.hpp"

namespace fogcal::judge {

LogVerdict navigate_sets(ImuReader& reader, const std::vector<CoefficientSet>& sets,
                         const nav::NavigateOptions& options, const TrajectoryLog* reference,
                         bool predict, const nav::TrajectorySink& sink,
                         const nav::NavigateProgress& progress) {
  predict = predict && !sets.empty();
  std::vector<ImuCoefficients> perturbed;
  std::array<double, kNumCoefficients> steps{};
  if (predict) {
    steps = nav::sensitivity_steps(sets.front().coefficients.gyro);
    perturbed = nav::perturbed_sets(sets.front().coefficients, steps);
  }
  std::vector<const ImuCoefficients*> all;
  for (const auto& s : sets) all.push_back(&s.coefficients);
  if (all.empty()) all.push_back(nullptr);
  for (const auto& p : perturbed) all.push_back(&p);
  const std::size_t own = all.size() - perturbed.size();
  const nav::TrajectorySink own_sink = [&](std::size_t set, const TrajectoryPoint& p) {
    if (set < own && sink) sink(set, p);
  };
  std::vector<nav::NavigateResult> runs =
      nav::navigate_stream(reader, all, options, reference, own_sink, progress);
  LogVerdict v;
  v.runs.assign(std::make_move_iterator(runs.begin()),
                std::make_move_iterator(runs.begin() + static_cast<std::ptrdiff_t>(own)));
  if (predict) {
    const std::vector<nav::NavigateResult> moved(runs.begin() + static_cast<std::ptrdiff_t>(own),
                                                 runs.end());
    v.sensitivity =
        nav::error_sensitivity(sets.front().coefficients.gyro, v.runs.front(), moved, steps);
    for (const auto& s : sets) {
      v.predicted.push_back(nav::predict_final_error(*v.sensitivity, s.coefficients.gyro,
                                                     s.covariance ? &*s.covariance : nullptr));
    }
  }
  return v;
}

}  // namespace fogcal::judge
