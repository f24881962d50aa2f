/// @file
/// The rendering of `fogcal optimise` (optim/benchmark_study.hpp): the milestone table and the
/// JSON of an optimiser benchmark study.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "fogcal/optim/benchmark_study.hpp"

namespace fogcal::report {

/// Median / IQR of the error at the evaluation milestones, final mean / std, success rate and
/// expected running time per method, as printed by `fogcal optimise`.
std::string benchmark_table(const optim::BenchmarkStudyResult& r);

/// The same as JSON (non-finite numbers as null).
nlohmann::ordered_json benchmark_json(const optim::BenchmarkStudyResult& r);

}  // namespace fogcal::report
