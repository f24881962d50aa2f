#include "fogcal/calib/three_phase.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "fogcal/calib/gauge.hpp"
#include "fogcal/core/error.hpp"
#include "fogcal/core/seed.hpp"

namespace fogcal::calib {

void NafsaKnobs::validate() const {
  require_in_range("nafsa.cf_min", cf_min, 0.0, 1.0);
  require_in_range("nafsa.cf_max", cf_max, 0.0, 1.0);
  if (!(cf_min < cf_max)) {
    throw_option_error("nafsa.cf_min",
                       fmt::format("must be below cf_max ({} >= {})", cf_min, cf_max));
  }
  require_in_range("nafsa.visual_floor", visual_floor, 0.0, 0.999);
  if (try_number < 1) throw_option_error("nafsa.try_number", "must be at least 1");
}

void ThreePhaseOptions::validate() const {
  if (method == "lm") {
    throw_option_error("method",
                       "'lm' is not a swarm: use calib::recalibrate_least_squares (--method lm)");
  }
  const auto methods = optim::available_methods();
  if (std::find(methods.begin(), methods.end(), method) == methods.end()) {
    throw_option_error("method", fmt::format("unknown optimiser '{}'", method));
  }
  for (int i = 0; i < 3; ++i) {
    const PhaseSettings& p = phases[static_cast<std::size_t>(i)];
    const std::string f = fmt::format("phases[{}]", i);
    if (p.fish < 2) throw_option_error(f + ".fish", "must be at least 2");
    if (p.iterations < 1) throw_option_error(f + ".iterations", "must be at least 1");
  }
  prior.validate();
  nafsa.validate();
  if (joint_iterations < 1) throw_option_error("joint_iterations", "must be at least 1");
  if (joint_fish < 2) throw_option_error("joint_fish", "must be at least 2");
  if (max_cycles < 1) throw_option_error("max_cycles", "must be at least 1");
  if (std::isnan(target)) throw_option_error("target", "must not be NaN");
  require_in_range("cycle_tolerance", cycle_tolerance, 0.0, 1.0);
}

std::string ThreePhaseResult::summary() const {
  return fmt::format(
      "{} ({} phases, indicator {}): {:.6g} -> {:.6g} after {} cycles, {} "
      "evaluations (stop: {})",
      method, to_string(mode), to_string(indicator), indicator_preset, indicator_value, cycles,
      evaluations, stop);
}

optim::Bounds phase_bounds(const Coefficients& preset, Category c,
                           const ThreePhaseOptions& options) {
  int n = 0;
  const auto idx = category_indices(c, &n);
  const auto h = box_half_widths(preset, options.box, options.prior);
  Eigen::VectorXd centre(n), half(n);
  for (int i = 0; i < n; ++i) {
    centre[i] = preset[idx[static_cast<std::size_t>(i)]];
    half[i] = h[static_cast<std::size_t>(idx[static_cast<std::size_t>(i)])];
  }
  return optim::Bounds::around(centre, half);
}

namespace {

// One swarm over the box; the candidate from its best point. `to_coefficients` maps the
// optimiser's x to the 12 coefficients.
template <typename Map>
PhaseRecord run_phase(const StaticPositions& data, IndicatorKind kind, const optim::Bounds& box,
                      optim::MethodOptions mo, const ThreePhaseOptions& o, Map to_coefficients,
                      Coefficients& current, double& f_current, const std::string& name) {
  const OutputMatrix& N = data.N;
  mo.visual = box.half_width();
  if (o.nafsa.visual_floor > 0.0) mo.visual_min = o.nafsa.visual_floor * box.half_width();
  mo.cf_min = o.nafsa.cf_min;
  mo.cf_max = o.nafsa.cf_max;
  mo.try_number = o.nafsa.try_number;
  optim::Problem problem(
      box,
      [&N, kind, &to_coefficients](const Eigen::VectorXd& x) {
        const Coefficients p = to_coefficients(x);
        return evaluate_indicator(kind, p.data(), N);
      },
      name);
  PhaseRecord rec;
  rec.indicator_before = f_current;
  rec.result = optim::optimise(problem, mo);
  const Coefficients cand = to_coefficients(rec.result.best_x);
  const double f_cand = evaluate_indicator(kind, cand.data(), N);
  rec.indicator_after = f_cand;
  if (f_cand <= f_current) {  // accept only what does not raise the indicator
    current = cand;
    f_current = f_cand;
    rec.accepted = true;
  }
  return rec;
}

}  // namespace

ThreePhaseResult recalibrate_three_phase(const StaticPositions& data, const Coefficients& preset,
                                         const ThreePhaseOptions& options) {
  options.validate();
  preset.validate("preset");
  if (data.size() < 2) throw_input_error("static data", 0, "need at least 2 positions");
  if (!data.N.allFinite()) throw_input_error("static data", 0, "outputs are not finite");

  const IndicatorKind kind = options.indicator;
  ThreePhaseResult res;
  res.method = options.method;
  res.indicator = kind;
  res.mode = options.mode;
  res.half_widths = box_half_widths(preset, options.box, options.prior);
  Coefficients current = preset;
  double f_current = evaluate_indicator(kind, current.data(), data.N);
  res.indicator_preset = f_current;
  res.stop = "max_cycles";

  const Category cats[3] = {Category::scale_factor, Category::bias, Category::misalignment};
  for (int cycle = 0; cycle < options.max_cycles; ++cycle) {
    if (f_current < options.target) {
      res.stop = "target";
      break;
    }
    const double f_cycle_start = f_current;
    const int nphase = options.mode == PhaseMode::paper ? 3 : 1;
    for (int ph = 0; ph < nphase; ++ph) {
      optim::MethodOptions mo;
      mo.method = options.method;
      mo.seed = derive_seed(options.seed, static_cast<std::uint64_t>(cycle * 3 + ph));
      mo.stop = optim::StopCriteria{};
      mo.stop.target = options.target;
      PhaseRecord rec;
      if (options.mode == PhaseMode::paper) {
        const Category c = cats[ph];
        int n = 0;
        const auto idx = category_indices(c, &n);
        const PhaseSettings& s = options.phases[static_cast<std::size_t>(ph)];
        mo.population = s.fish;
        mo.stop.max_iterations = s.iterations;
        const Coefficients base = current;
        rec = run_phase(
            data, kind, phase_bounds(preset, c, options), mo, options,
            [base, idx, n](const Eigen::VectorXd& x) {
              Coefficients p = base;
              for (int i = 0; i < n; ++i) p[idx[static_cast<std::size_t>(i)]] = x[i];
              return p;
            },
            current, f_current, fmt::format("three-phase {}", ph));
        rec.category = c;
      } else {
        const ObservableVector q0 = observable_part(preset);
        const GaugeVector a = gauge_part(preset);
        const auto& h = res.half_widths;
        Eigen::VectorXd half(kNumObservable);
        for (int i = 0; i < 6; ++i) half[i] = h[static_cast<std::size_t>(i)];
        for (int pair = 0; pair < 3; ++pair) {
          const auto& ij = kMisalignmentPairs[static_cast<std::size_t>(pair)];
          half[6 + pair] = h[static_cast<std::size_t>(ij[0])] + h[static_cast<std::size_t>(ij[1])];
        }
        mo.population = options.joint_fish;
        mo.stop.max_iterations = options.joint_iterations;
        rec = run_phase(
            data, kind, optim::Bounds::around(q0, half), mo, options,
            [a](const Eigen::VectorXd& x) {
              return coefficients_from_observable(ObservableVector(x), a);
            },
            current, f_current, "joint");
        rec.joint = true;
      }
      rec.cycle = cycle;
      res.evaluations += rec.result.evaluations;
      if (!options.keep_logs) rec.result.log.clear();
      res.phases.push_back(std::move(rec));
    }
    res.cycles = cycle + 1;
    if (f_current < options.target) {
      res.stop = "target";
      break;
    }
    if (cycle + 1 < options.max_cycles &&
        f_cycle_start - f_current <= options.cycle_tolerance * f_cycle_start) {
      res.stop = "cycle_tolerance";
      break;
    }
  }
  res.coefficients = current;
  res.indicator_value = f_current;
  // Estimates on the edge of their box (1 % of the half-width).
  auto near_edge = [](double x, double centre, double half) {
    return std::abs(x - centre) >= 0.99 * half;
  };
  if (options.mode == PhaseMode::paper) {
    for (int i = 0; i < kNumCoefficients; ++i) {
      res.at_bound[static_cast<std::size_t>(i)] =
          near_edge(current[i], preset[i], res.half_widths[static_cast<std::size_t>(i)]);
    }
  } else {
    const ObservableVector q = observable_part(current), q0 = observable_part(preset);
    for (int i = 0; i < 6; ++i) {
      res.at_bound[static_cast<std::size_t>(i)] =
          near_edge(q[i], q0[i], res.half_widths[static_cast<std::size_t>(i)]);
    }
    for (int pair = 0; pair < 3; ++pair) {
      const auto& ij = kMisalignmentPairs[static_cast<std::size_t>(pair)];
      const double half = res.half_widths[static_cast<std::size_t>(ij[0])] +
                          res.half_widths[static_cast<std::size_t>(ij[1])];
      const bool held = near_edge(q[6 + pair], q0[6 + pair], half);
      res.at_bound[static_cast<std::size_t>(ij[0])] = held;
      res.at_bound[static_cast<std::size_t>(ij[1])] = held;
    }
  }
  return res;
}

}  // namespace fogcal::calib
