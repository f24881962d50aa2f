#include "fogcal/calib/estimator.hpp"

#include <limits>

#include <fmt/format.h>

#include "fogcal/core/error.hpp"
#include "fogcal/core/numbers.hpp"
#include "fogcal/optim/registry.hpp"

namespace fogcal::calib {

namespace {

EstimatorOutput run_lm(const StaticPositions& d, const Coefficients& preset,
                       const EstimatorSettings& s, std::uint64_t) {
  EstimatorOutput out;
  out.lm = recalibrate_least_squares(d, preset, s.lm);
  const LeastSquaresResult& r = *out.lm;
  out.coefficients = r.coefficients;
  out.std_coefficients = r.std_coefficients;
  out.objective = 2.0 * r.final_cost;
  out.evaluations = r.evaluations;
  out.iterations = r.iterations;
  out.converged = r.converged;
  out.termination = r.termination;
  return out;
}

EstimatorOutput run_turntable(const StaticPositions& d, const Coefficients&,
                              const EstimatorSettings& s, std::uint64_t) {
  EstimatorOutput out;
  out.turntable = calibrate_turntable(d, s.turntable);
  out.coefficients = out.turntable->coefficients;
  out.std_coefficients = out.turntable->std_coefficients;
  out.objective = out.turntable->residual_rms;
  out.evaluations = 1;
  out.iterations = 1;
  out.termination = "linear least squares";
  return out;
}

EstimatorOutput run_swarm(const std::string& method, const StaticPositions& d,
                          const Coefficients& preset, const EstimatorSettings& s,
                          std::uint64_t seed) {
  ThreePhaseOptions o = s.three_phase;
  o.method = method;
  o.seed = seed;
  EstimatorOutput out;
  out.three_phase = recalibrate_three_phase(d, preset, o);
  const ThreePhaseResult& r = *out.three_phase;
  out.coefficients = r.coefficients;
  out.std_coefficients.fill(kNaN);
  out.objective = r.indicator_value;
  out.evaluations = r.evaluations;
  out.iterations = r.cycles;
  out.termination = "stop: " + r.stop;
  out.searched_box = true;
  out.half_widths = r.half_widths;
  out.at_bound = r.at_bound;
  return out;
}

std::vector<EstimatorInfo> build_registry() {
  std::vector<EstimatorInfo> r;
  EstimatorInfo lm;
  lm.name = "lm";
  lm.description =
      "Levenberg-Marquardt, generalised least squares on r_k with the covariance (default)";
  lm.needs_residuals = true;
  lm.run = run_lm;
  r.push_back(lm);
  // Every optimiser that minimises an indicator (not the residual-based generic LM peer) runs
  // the three-phase identification.
  for (const optim::MethodInfo& m : optim::optimiser_registry()) {
    if (m.needs_residuals) continue;
    EstimatorInfo s;
    s.name = std::string(m.name);
    s.description = std::string(m.description) + ", three-phase identification";
    s.searches_box = true;
    s.min_population = m.min_population;
    const std::string name = s.name;
    s.run = [name](const StaticPositions& d, const Coefficients& preset,
                   const EstimatorSettings& st,
                   std::uint64_t seed) { return run_swarm(name, d, preset, st, seed); };
    r.push_back(std::move(s));
  }
  EstimatorInfo tt;
  tt.name = "turntable";
  tt.description = "conventional turntable calibration: linear least squares with known attitudes";
  tt.needs_attitudes = true;
  tt.run = run_turntable;
  r.push_back(tt);
  return r;
}

}  // namespace

EstimatorSettings recalibration_settings() {
  EstimatorSettings e;
  e.three_phase.indicator = IndicatorKind::rms;
  e.three_phase.box = BoxKind::prior;
  return e;
}

const std::vector<EstimatorInfo>& estimators() {
  static const std::vector<EstimatorInfo> registry = build_registry();
  return registry;
}

const EstimatorInfo& find_estimator(std::string_view name, std::string_view field) {
  for (const auto& e : estimators()) {
    if (e.name == name) return e;
  }
  throw_unknown_name(field, name, estimator_choices());
}

std::vector<std::string> estimator_names() {
  std::vector<std::string> n;
  for (const auto& e : estimators()) n.push_back(e.name);
  return n;
}

std::string estimator_choices() {
  return fmt::format("{}", fmt::join(estimator_names(), " | "));
}

Estimator make_estimator(const std::string& name, const Coefficients& preset,
                         const EstimatorSettings& settings) {
  const EstimatorInfo& info = find_estimator(name);
  if (info.searches_box) {
    ThreePhaseOptions o = settings.three_phase;
    o.method = name;
    o.validate();
  }
  settings.lm.validate();
  EstimatorSettings st = settings;
  st.three_phase.keep_logs = false;
  return [&info, preset, st](const StaticPositions& d, std::uint64_t seed) {
    const EstimatorOutput out = info.run(d, preset, st, seed);
    RunOutput r;
    r.estimate = out.coefficients;
    r.indicator = out.objective;
    r.evaluations = out.evaluations;
    r.iterations = out.iterations;
    r.at_bound = out.at_bound;
    return r;
  };
}

}  // namespace fogcal::calib
