#include "fogcal/optim/benchmark_functions.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include <fmt/format.h>

#include "fogcal/core/error.hpp"
#include "fogcal/core/seed.hpp"

namespace fogcal::optim {

namespace {

struct Classical {
  std::string_view name;
  double lo;
  double hi;
  double optimum_coordinate;  // the minimiser is (c, ..., c)
  double (*f)(const double* z, int d);
};

double sphere(const double* z, int d) {
  double s = 0.0;
  for (int i = 0; i < d; ++i) s += z[i] * z[i];
  return s;
}

double ellipsoid(const double* z, int d) {
  double s = 0.0;
  for (int i = 0; i < d; ++i) {
    const double w = d > 1 ? std::pow(10.0, 6.0 * i / (d - 1)) : 1.0;
    s += w * z[i] * z[i];
  }
  return s;
}

double rosenbrock(const double* z, int d) {
  double s = 0.0;
  for (int i = 0; i + 1 < d; ++i) {
    const double a = z[i + 1] - z[i] * z[i];
    const double b = 1.0 - z[i];
    s += 100.0 * a * a + b * b;
  }
  return s;
}

double rastrigin(const double* z, int d) {
  double s = 10.0 * d;
  for (int i = 0; i < d; ++i) s += z[i] * z[i] - 10.0 * std::cos(2.0 * std::numbers::pi * z[i]);
  return s;
}

double ackley(const double* z, int d) {
  double sq = 0.0, cs = 0.0;
  for (int i = 0; i < d; ++i) {
    sq += z[i] * z[i];
    cs += std::cos(2.0 * std::numbers::pi * z[i]);
  }
  return -20.0 * std::exp(-0.2 * std::sqrt(sq / d)) - std::exp(cs / d) + 20.0 + std::numbers::e;
}

double griewank(const double* z, int d) {
  double s = 0.0, p = 1.0;
  for (int i = 0; i < d; ++i) {
    s += z[i] * z[i];
    p *= std::cos(z[i] / std::sqrt(static_cast<double>(i + 1)));
  }
  return 1.0 + s / 4000.0 - p;
}

constexpr Classical kClassical[] = {
    {"sphere", -100.0, 100.0, 0.0, sphere},       {"ellipsoid", -100.0, 100.0, 0.0, ellipsoid},
    {"rosenbrock", -30.0, 30.0, 1.0, rosenbrock}, {"rastrigin", -5.12, 5.12, 0.0, rastrigin},
    {"ackley", -32.768, 32.768, 0.0, ackley},     {"griewank", -600.0, 600.0, 0.0, griewank},
};

}  // namespace

Problem make_benchmark_problem(std::string_view name, int dim, std::uint64_t shift_seed) {
  if (dim < 1) throw_option_error("dim", fmt::format("{} must be at least 1", dim));
  if (name.starts_with("cec2014-")) {
    int id = 0;
    try {
      id = std::stoi(std::string(name.substr(8)));
    } catch (const std::exception&) {
      throw_option_error("function", fmt::format("'{}': expected cec2014-N with N = 1..30", name));
    }
    return make_cec2014_problem(id, dim);
  }
  for (const auto& c : kClassical) {
    if (c.name != name) continue;
    if (c.f == rosenbrock && dim < 2) throw_option_error("dim", "rosenbrock needs dim >= 2");
    // Shifted optimum o (or the classical one): f(x) = g(x - o + c).
    Eigen::VectorXd offset = Eigen::VectorXd::Zero(dim);
    if (shift_seed != 0) {
      Rng rng(shift_seed);
      std::uniform_real_distribution<double> u(0.8 * c.lo, 0.8 * c.hi);
      for (int i = 0; i < dim; ++i) offset[i] = u(rng) - c.optimum_coordinate;
    }
    auto g = c.f;
    Problem::Objective f;
    if (shift_seed == 0) {
      f = [g, dim](const Eigen::VectorXd& x) { return g(x.data(), dim); };
    } else {
      // A small per-call buffer on the stack for typical D; heap only beyond 64.
      f = [g, dim, offset](const Eigen::VectorXd& x) {
        if (dim <= 64) {
          double z[64];
          for (int i = 0; i < dim; ++i) z[i] = x[i] - offset[i];
          return g(z, dim);
        }
        const Eigen::VectorXd z = x - offset;
        return g(z.data(), dim);
      };
    }
    Problem p(Bounds::uniform(dim, c.lo, c.hi), std::move(f),
              shift_seed == 0 ? std::string(c.name) : fmt::format("{}-shifted", c.name));
    p.known_minimum = 0.0;
    return p;
  }
  std::string known;
  for (const auto& c : kClassical) known += fmt::format("{}, ", c.name);
  throw_option_error("function",
                     fmt::format("unknown benchmark '{}'; known: {}cec2014-N", name, known));
}

}  // namespace fogcal::optim
