#include "fogcal/calib/planner.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "fogcal/calib/imu_least_squares.hpp"
#include "fogcal/calib/observability.hpp"
#include "fogcal/calib/residual_noise.hpp"
#include "fogcal/core/error.hpp"
#include "fogcal/geo/units.hpp"
#include "fogcal/sim/attitudes.hpp"
#include "fogcal/sim/rotation_simulator.hpp"
#include "fogcal/sim/static_simulator.hpp"

namespace fogcal::calib {

namespace {

// One noise term of the model on its own (or the scale-factor jitter), for the floor analysis.
struct Term {
  const char* name;
  GyroNoiseOptions alone;
};

std::vector<Term> single_terms(const GyroNoiseOptions& n) {
  std::vector<Term> out;
  auto only = [&](auto set) {
    GyroNoiseOptions g = GyroNoiseOptions::none();
    g.flicker = n.flicker;
    for (std::size_t a = 0; a < 3; ++a) set(g.axes[a], n.axes[a]);
    return g;
  };
  const noise::NoiseTerms& t = n.axes[0];
  if (t.white > 0.0) {
    out.push_back(
        {"white rate noise (ARW)", only([](auto& d, const auto& s) { d.white = s.white; })});
  }
  if (t.flicker > 0.0) {
    out.push_back({"bias instability (flicker)",
                   only([](auto& d, const auto& s) { d.flicker = s.flicker; })});
  }
  if (t.gauss_markov.sigma > 0.0) {
    out.push_back({"Gauss-Markov bias",
                   only([](auto& d, const auto& s) { d.gauss_markov = s.gauss_markov; })});
  }
  if (t.random_walk > 0.0) {
    out.push_back(
        {"rate random walk", only([](auto& d, const auto& s) { d.random_walk = s.random_walk; })});
  }
  if (t.ramp > 0.0)
    out.push_back({"rate ramp", only([](auto& d, const auto& s) { d.ramp = s.ramp; })});
  if (t.quantisation > 0.0) {
    out.push_back(
        {"quantisation", only([](auto& d, const auto& s) { d.quantisation = s.quantisation; })});
  }
  if (n.sf_jitter_ppm > 0.0) {
    GyroNoiseOptions g = GyroNoiseOptions::none();
    g.sf_jitter_ppm = n.sf_jitter_ppm;
    out.push_back({"scale-factor jitter", g});
  }
  return out;
}

// The worst axis of a triple; NaN (not determined) wins.
double worst_axis(const std::array<double, 3>& v) {
  double w = 0.0;
  for (double x : v) w = std::isnan(x) || x > w ? x : w;
  return w;
}

// The bias figures of the point: worst axes, then the target.
void judge(PlanPoint& p, const PlanTarget& t) {
  p.bias_vs_experiment_dph = worst_axis(p.gyro_bias.vs_experiment_dph);
  p.bias_wander_dph = worst_axis(p.gyro_bias.wander_dph);
  p.meets_target = (t.scale_factor_ppm <= 0.0 || p.scale_factor_ppm <= t.scale_factor_ppm) &&
                   (t.bias_dph <= 0.0 || p.bias_vs_experiment_dph <= t.bias_dph) &&
                   (t.misalignment_arcsec <= 0.0 || p.misalignment_arcsec <= t.misalignment_arcsec);
}

// The rungs of the ladder up to the requested source set.
std::vector<SourceSet> rungs_up_to(const SourceSet& s) {
  std::vector<SourceSet> out;
  for (const SourceSet& r :
       {SourceSet::only_norm(), SourceSet::norm_vertical(), SourceSet::all()}) {
    const bool subset =
        (!r.norm || s.norm) && (!r.vertical || s.vertical) && (!r.rotation || s.rotation);
    if (subset && !(r == s)) out.push_back(r);
  }
  out.push_back(s);
  return out;
}

// The joint gyro + accelerometer bound of a hand-rotated schedule over the set's attitudes.
PlanPoint evaluate_imu(const AttitudeSet& set, double dwell, const PlanOptions& o,
                       const GyroNoiseOptions& noise) {
  RotationSimOptions sim = RotationSimOptions::noise_free();
  sim.means_only = true;
  // The 24 cube attitudes are visited as the experiment would: by 90 deg turns about body axes
  // (the schedule's own tour of the same attitudes); any other set in its given order.
  if (set.name != "24") sim.schedule.attitudes = set.attitudes;
  sim.schedule.site = o.site;
  sim.schedule.dwell_s = dwell;
  sim.gyro_truth = o.preset;
  const RotationSimResult r = simulate_rotation_schedule(sim);
  const ImuParameters z = imu_parameters(sim.gyro_truth, sim.accel_truth);
  const ImuProblem problem(r.means, o.site, z);
  ImuSolveOptions so;
  so.lm.noise = noise;
  so.accel_noise = o.accel_noise;
  const ImuParameters half = so.prior.half_widths(sim.gyro_truth, sim.accel_truth);
  const ImuParameterFlags fixed = analyse_sources(problem, SourceSet::all(), z, half, so).estimated;
  PlanPoint p;
  p.dwell_s = dwell;
  p.experiment_s = static_cast<double>(r.schedule.total_samples) * r.schedule.dt_s();
  for (const SourceSet& s : rungs_up_to(o.sources)) {
    const SourceSetAnalysis a = ladder_rung(problem, s, z, half, fixed, so);
    PlanRung g;
    g.sources = s.name();
    // The worst axis; NaN (not determined by these sources) wins.
    auto worst = [](double acc, double v) { return std::isnan(v) || v > acc ? v : acc; };
    for (int i = 0; i < 3; ++i) {
      const auto k = static_cast<std::size_t>(Kgx + i), w = static_cast<std::size_t>(wxo + i);
      g.scale_factor_ppm = worst(g.scale_factor_ppm, 1e6 * a.bound.gyro[k] / o.preset[Kgx + i]);
      g.bias_dph = worst(g.bias_dph, a.bound.gyro[w]);
    }
    for (int i = Egxy; i <= Egzy; ++i) {
      const auto u = static_cast<std::size_t>(i);
      const double v = std::isfinite(a.bound.gyro[u]) ? a.bound.gyro[u] : a.bound.gyro_gauge[u];
      g.misalignment_arcsec = worst(g.misalignment_arcsec, v / units::kArcsec);
    }
    p.ladder.push_back(g);
    if (s == o.sources) {
      for (int i = 0; i < kNumCoefficients; ++i) {
        const auto u = static_cast<std::size_t>(i);
        p.bound.std_coefficients[u] =
            std::isfinite(a.bound.gyro[u]) ? a.bound.gyro[u] : a.bound.gyro_gauge[u];
      }
      const std::array<double, 3> constant = {a.bound.gyro[wxo], a.bound.gyro[wyo],
                                              a.bound.gyro[wzo]};
      p.gyro_bias = gyro_bias_figures_at(problem, s, z, z, a.estimated, constant, so, o.horizon_h);
    }
  }
  p.scale_factor_ppm = p.ladder.back().scale_factor_ppm;
  p.bias_dph = p.ladder.back().bias_dph;
  p.misalignment_arcsec = p.ladder.back().misalignment_arcsec;
  judge(p, o.target);
  return p;
}

// The bias figures of the norm alone: the GLS of the 9 observable combinations (the bound's
// estimator; q's biases are its components 3..5) under the noise about its average.
GyroBiasFigures norm_bias_figures(const StaticPositions& clean, const Coefficients& at,
                                  const GyroNoiseOptions& noise, const CramerRaoBound& bound,
                                  double horizon_h) {
  std::vector<noise::Interval> dwells;
  for (std::size_t k = 0; k < clean.dwell_s.size(); ++k)
    dwells.push_back({clean.start_s[k], clean.dwell_s[k]});
  GyroBiasFigures f = gyro_bias_schedule_figures(dwells, noise, horizon_h);
  const Eigen::MatrixXd cov = gls_sandwich(residual_noise(clean, at, noise).cholesky,
                                           residual_jacobian_observable(clean.N, at),
                                           residual_covariance_about_average(clean, at, noise));
  for (int a = 0; a < 3; ++a) {
    const auto u = static_cast<std::size_t>(a);
    f.vs_constant_dph[u] = bound.std_coefficients[static_cast<std::size_t>(wxo + a)];
    f.vs_experiment_dph[u] = std::sqrt(std::max(0.0, cov(wxo + a, wxo + a)));
  }
  return f;
}

PlanPoint evaluate(const AttitudeSet& set, double dwell, const PlanOptions& o,
                   const GyroNoiseOptions& noise) {
  if (!(o.sources == SourceSet::only_norm())) return evaluate_imu(set, dwell, o, noise);
  StaticSimOptions sim;
  sim.truth = o.preset;
  sim.site = o.site;
  sim.attitudes = set.attitudes;
  sim.dwell_s = dwell;
  sim.transition_s = o.transition_s;
  sim.noise = GyroNoiseOptions::none();
  const StaticPositions clean = simulate_static(sim).positions;
  PlanPoint p;
  p.dwell_s = dwell;
  const auto m = static_cast<double>(set.attitudes.size());
  p.experiment_s = m * dwell + (m - 1.0) * o.transition_s;
  try {
    p.bound = cramer_rao_bound(clean, o.preset, noise);
  } catch (const InputError& e) {
    // Named as the user gave it (--positions), not as "attitude set".
    std::string_view why = e.what();
    constexpr std::string_view kGeneric = "attitude set: ";
    if (why.substr(0, kGeneric.size()) == kGeneric) why.remove_prefix(kGeneric.size());
    throw InputError(
        fmt::format("attitude set '{}' ({} attitudes): {}", set.name, set.attitudes.size(), why));
  }
  for (int i = 0; i < 3; ++i) {
    p.scale_factor_ppm = std::max(
        p.scale_factor_ppm,
        1e6 * p.bound.std_coefficients[static_cast<std::size_t>(Kgx + i)] / o.preset[Kgx + i]);
    p.bias_dph = std::max(p.bias_dph, p.bound.std_coefficients[static_cast<std::size_t>(wxo + i)]);
  }
  p.gyro_bias = norm_bias_figures(clean, o.preset, noise, p.bound, o.horizon_h);
  for (int i = Egxy; i <= Egzy; ++i) {
    p.misalignment_arcsec =
        std::max(p.misalignment_arcsec,
                 p.bound.std_coefficients[static_cast<std::size_t>(i)] / units::kArcsec);
  }
  judge(p, o.target);
  return p;
}

}  // namespace

std::vector<double> default_dwell_grid() {
  std::vector<double> g;
  for (double t = 30.0; t <= 30000.0 * 1.0001; t *= std::pow(10.0, 1.0 / 3.0)) {
    g.push_back(std::round(t));
  }
  return g;
}

void PlanOptions::validate() const {
  // The norm alone fits the 9 combinations of an ellipsoid: 9 attitudes at least. With the
  // vertical or the rotations, any schedule of a few dwells: the rank analysis says what it
  // determines (the rest is held, as calibrate holds it).
  const bool norm_only = sources == SourceSet::only_norm();
  const std::size_t floor =
      norm_only ? 9 : static_cast<std::size_t>(DwellExtractionOptions{}.min_dwells);
  for (const auto& s : sets) {
    if (s.attitudes.size() < floor) {
      throw_option_error(
          "positions",
          fmt::format("attitude set '{}' has {} attitudes; at least {} are needed{}", s.name,
                      s.attitudes.size(), floor,
                      norm_only ? " for the norm alone (the 9 combinations it determines); with "
                                  "--sources norm,vertical,rotation fewer can do"
                                : ""));
    }
  }
  preset.validate("preset");
  require_in_range("site.lat_deg", site.lat_deg(), -89.9, 89.9);
  noise.validate();
  for (double d : dwell_s) require_in_range("dwell_s", d, 1.0, 1e6);
  require_in_range("transition_s", transition_s, 0.0, 1e5);
  require_in_range("horizon_h", horizon_h, 1e-3, 1e5);
  require_in_range("target.scale_factor_ppm", target.scale_factor_ppm, 0.0, 1e7);
  require_in_range("target.bias_dph", target.bias_dph, 0.0, 1e6);
  require_in_range("target.misalignment_arcsec", target.misalignment_arcsec, 0.0, 1e7);
  if (sources.empty()) throw_option_error("sources", "no source given");
  if (!(sources == SourceSet::only_norm())) accel_noise.validate();
}

PlanResult plan_experiment(const PlanOptions& options) {
  options.validate();
  PlanResult res;
  res.options = options;
  if (res.options.sets.empty()) res.options.sets.push_back({"24", cube_attitudes_24()});
  if (res.options.dwell_s.empty()) res.options.dwell_s = default_dwell_grid();
  std::sort(res.options.dwell_s.begin(), res.options.dwell_s.end());
  const PlanOptions& o = res.options;
  for (const AttitudeSet& set : o.sets) {
    SetPlan sp;
    sp.set = set;
    for (double d : o.dwell_s) sp.points.push_back(evaluate(set, d, o, o.noise));
    for (const PlanPoint& p : sp.points) {
      if (o.target.any() && p.meets_target) {
        sp.dwell_reaching_target_s = p.dwell_s;
        break;
      }
    }
    if (o.target.any() && !sp.dwell_reaching_target_s) {
      // Which term of the noise sets the floor: at the longest dwell, the bound of the first
      // group that misses its target with each term alone; the largest is the limit.
      const PlanPoint& last = sp.points.back();
      auto group = [&](const PlanPoint& p) {
        if (o.target.scale_factor_ppm > 0.0 && last.scale_factor_ppm > o.target.scale_factor_ppm) {
          return p.scale_factor_ppm;
        }
        if (o.target.bias_dph > 0.0 && last.bias_vs_experiment_dph > o.target.bias_dph)
          return p.bias_vs_experiment_dph;
        return p.misalignment_arcsec;
      };
      double worst = -1.0;
      for (const Term& t : single_terms(o.noise)) {
        const double v = group(evaluate(set, last.dwell_s, o, t.alone));
        if (v > worst) {
          worst = v;
          sp.limiting_term = t.name;
        }
      }
    }
    res.sets.push_back(std::move(sp));
  }
  return res;
}

bool PlanResult::target_reached() const {
  bool reached = !options.target.any();
  for (const SetPlan& sp : sets) reached = reached || sp.dwell_reaching_target_s.has_value();
  return reached;
}

std::string PlanResult::summary() const {
  std::string s;
  const PlanTarget& t = options.target;
  for (const SetPlan& sp : sets) {
    const PlanPoint& last = sp.points.back();
    if (!t.any()) {
      s += fmt::format(
          "{} attitudes ({}): at {:.0f} s dwells the bound is {:.3g} ppm, {:.3g} deg/h against "
          "the experiment's average bias ({:.3g} against a constant bias; wander {:.3g} deg/h "
          "over the {:g} h after it), {:.3g} arcsec\n",
          sp.set.attitudes.size(), sp.set.name, last.dwell_s, last.scale_factor_ppm,
          last.bias_vs_experiment_dph, last.bias_dph, last.bias_wander_dph, options.horizon_h,
          last.misalignment_arcsec);
    } else if (sp.dwell_reaching_target_s) {
      const auto it = std::find_if(sp.points.begin(), sp.points.end(), [&](const PlanPoint& p) {
        return p.dwell_s == *sp.dwell_reaching_target_s;
      });
      s += fmt::format(
          "{} attitudes ({}): dwell {:.0f} s per attitude reaches the target ({:.3g} ppm, {:.3g} "
          "deg/h against the experiment's average bias, {:.3g} arcsec; the experiment takes "
          "{:.1f} h; the bias then wanders {:.3g} deg/h over the {:g} h after it)\n",
          sp.set.attitudes.size(), sp.set.name, it->dwell_s, it->scale_factor_ppm,
          it->bias_vs_experiment_dph, it->misalignment_arcsec, it->experiment_s / 3600.0,
          it->bias_wander_dph, options.horizon_h);
    } else {
      std::string missed;
      auto miss = [&](const char* group, double floor, double target, const char* unit) {
        if (target > 0.0 && floor > target) {
          missed += fmt::format("{}{} reaches only {:.3g} {} (target {:.3g})",
                                missed.empty() ? "" : ", ", group, floor, unit, target);
        }
      };
      miss("scale factor", last.scale_factor_ppm, t.scale_factor_ppm, "ppm");
      miss("bias (against the experiment's average)", last.bias_vs_experiment_dph, t.bias_dph,
           "deg/h");
      miss("misalignment", last.misalignment_arcsec, t.misalignment_arcsec, "arcsec");
      s += fmt::format(
          "{} attitudes ({}): the target cannot be reached with dwells up to {:.0f} s: {}; the "
          "floor is set by {}\n",
          sp.set.attitudes.size(), sp.set.name, last.dwell_s, missed, sp.limiting_term);
    }
  }
  return s;
}

}  // namespace fogcal::calib
