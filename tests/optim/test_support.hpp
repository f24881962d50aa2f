// Helpers shared by the optim tests.
#pragma once

#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "../test_env.hpp"
#include "fogcal/core/error.hpp"
#include "fogcal/optim/problem.hpp"

namespace fogcal::optim::test {

/// FOGCAL_SANITIZED=1 (ASan/UBSan builds, 5-10x slower): shrink the sizes.
using fogcal::testing::sanitized;

/// Runs f and checks it throws OptionError whose message names `field`.
template <typename F>
void expect_option_error(F&& f, const std::string& field) {
  try {
    f();
    ADD_FAILURE() << "no OptionError for field '" << field << "'";
  } catch (const OptionError& e) {
    EXPECT_NE(std::string(e.what()).find("'" + field + "'"), std::string::npos)
        << "message does not name '" << field << "': " << e.what();
  }
}

/// check(mutate, field): default Options changed by `mutate` make `run` throw an OptionError
/// naming `field`.
template <typename Options, typename Run>
auto option_checker(Run run) {
  return [run](auto mutate, const std::string& field) {
    Options o;
    mutate(o);
    expect_option_error([&] { run(o); }, field);
  };
}

/// The sphere |x|^2 in the box [-half, half]^dim, for behaviour tests.
inline Problem sphere(int dim, double half = 10.0) {
  return Problem(
      Bounds::uniform(dim, -half, half), [](const Eigen::VectorXd& x) { return x.squaredNorm(); },
      "sphere");
}

/// A budget that never stops a behaviour test.
inline StopCriteria unlimited() {
  StopCriteria s;
  s.max_evaluations = 1000000;
  return s;
}

}  // namespace fogcal::optim::test
