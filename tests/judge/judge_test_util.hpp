// Coefficient sets for the judge's tests (tests/judge, tests/report).
#pragma once

#include <string>

#include "fogcal/judge/coefficient_set.hpp"

namespace fogcal::judge::testing {

// The paper's preset with its biases off by `dph` deg/h on every axis; no covariance.
inline CoefficientSet biased_set(const std::string& name, double dph) {
  CoefficientSet s;
  s.name = name;
  s.source = "test";
  s.coefficients.gyro = Coefficients::paper_preset();
  for (int i : {wxo, wyo, wzo}) s.coefficients.gyro[i] += dph;
  return s;
}

}  // namespace fogcal::judge::testing
