/// @file
/// Benchmark functions for the optimisers, any dimension D >= 1, each with its standard box and
/// known minimum (value 0 unless stated; optimum at 0 except Rosenbrock, at 1):
///
///   sphere      sum x_i^2                                           [-100, 100]^D
///   ellipsoid   sum 10^(6 (i-1)/(D-1)) x_i^2  (condition 1e6)        [-100, 100]^D
///   rosenbrock  sum 100 (x_{i+1} - x_i^2)^2 + (1 - x_i)^2  (D >= 2) [-30, 30]^D
///   rastrigin   10 D + sum x_i^2 - 10 cos(2 pi x_i)                 [-5.12, 5.12]^D
///   ackley      -20 exp(-0.2 sqrt(mean x^2)) - exp(mean cos 2 pi x) + 20 + e  [-32.768, 32.768]^D
///   griewank    1 + sum x_i^2 / 4000 - prod cos(x_i / sqrt(i))      [-600, 600]^D
///   cec2014-N   CEC 2014 function N = 1..30 through pagmo2's cec2014 problem (shifted,
///               rotated); D in {2, 10, 20, 30, 50, 100}; box [-100, 100]^D; minimum 100 N.
///
/// Swarms that pull toward the centre of the swarm (NAFSA's group behaviour) are favoured when
/// the optimum sits at the centre of the box; `shift_seed` != 0 moves the optimum of the
/// classical functions to a random point in the inner 80 % of the box: f(x) = g(x - o).
#pragma once

#include <cstdint>
#include <string_view>

#include "fogcal/optim/problem.hpp"

namespace fogcal::optim {

/// The benchmark `name` in `dim` dimensions, with `known_minimum` set. OptionError naming
/// "function" or "dim" when unknown / unsupported.
Problem make_benchmark_problem(std::string_view name, int dim, std::uint64_t shift_seed = 0);

/// CEC 2014 function `id` (1..30) in `dim` dimensions via pagmo2 (defined in pagmo_peers.cpp).
Problem make_cec2014_problem(int id, int dim);
/// The minimiser of CEC 2014 function `id` (its shift vector o, f(o) = 100 id).
Eigen::VectorXd cec2014_optimum(int id, int dim);

}  // namespace fogcal::optim
