// The one set of Ceres solver options fogcal uses: Levenberg-Marquardt trust region, dense QR,
// silent and single-threaded (fogcal parallelises over runs, never inside one solve). Shared by
// the optimiser peer (optim/levenberg_marquardt.cpp) and the least-squares estimators (calib/).
#pragma once

#include <ceres/ceres.h>

namespace fogcal::optim::detail {

struct CeresTolerances {
  int max_iterations = 200;
  double function_tolerance = 1e-12;
  double gradient_tolerance = 1e-14;
  double parameter_tolerance = 1e-12;
};

inline ceres::Solver::Options lm_solver_options(const CeresTolerances& t) {
  ceres::Solver::Options o;
  o.minimizer_type = ceres::TRUST_REGION;
  o.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  o.linear_solver_type = ceres::DENSE_QR;
  o.max_num_iterations = t.max_iterations;
  o.function_tolerance = t.function_tolerance;
  o.gradient_tolerance = t.gradient_tolerance;
  o.parameter_tolerance = t.parameter_tolerance;
  o.num_threads = 1;
  o.logging_type = ceres::SILENT;
  o.minimizer_progress_to_stdout = false;
  return o;
}

}  // namespace fogcal::optim::detail
