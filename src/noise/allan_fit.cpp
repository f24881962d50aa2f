#include "fogcal/noise/allan_fit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <Eigen/Core>
#include <Eigen/LU>

#include "fogcal/core/error.hpp"
#include "fogcal/core/seed.hpp"
#include "fogcal/noise/noise_generator.hpp"
#include "fogcal/noise/normal_sampler.hpp"
#include "noise/detail/nnls.hpp"

namespace fogcal::noise {

namespace {

using Coeffs = std::array<double, kNumNoiseTerms>;
using Allow = std::array<bool, kNumNoiseTerms>;

constexpr std::array<std::string_view, kNumNoiseTerms> kSlopeText = {
    "slope -1 (quantisation, white angle noise)", "slope -1/2 (angle/velocity random walk)",
    "slope 0 (bias instability, floor 0.664 B)", "slope +1/2 (rate random walk)",
    "slope +1 (rate ramp)"};
constexpr std::array<std::string_view, kNumNoiseTerms> kUnit = {"u*s", "u*sqrt(s)", "u",
                                                                "u/sqrt(s)", "u/s"};

double& term_ref(NoiseTerms& t, int k) {
  switch (k) {
    case 0:
      return t.quantisation;
    case 1:
      return t.white;
    case 2:
      return t.flicker;
    case 3:
      return t.random_walk;
    default:
      return t.ramp;
  }
}

double model_variance(const Coeffs& c, double tau) {
  double v = 0.0;
  for (int k = 0; k < kNumNoiseTerms; ++k) v += c[k] * allan_basis(static_cast<NoiseTerm>(k), tau);
  return v;
}

// Usable points of a curve: adev > 0 and finite.
std::vector<std::size_t> usable_points(const AllanCurve& curve) {
  std::vector<std::size_t> idx;
  for (std::size_t i = 0; i < curve.size(); ++i) {
    if (curve.adev[i] > 0.0 && std::isfinite(curve.adev[i]) && curve.edf[i] > 0.0) idx.push_back(i);
  }
  return idx;
}

// Naive weighted-least-squares covariance of c (independent points): too small, see header.
Coeffs naive_std(const AllanCurve& curve, const Coeffs& c, const Allow& allow) {
  const auto idx = usable_points(curve);
  std::vector<int> cols;
  for (int k = 0; k < kNumNoiseTerms; ++k) {
    if (allow[k] && c[k] > 0.0) cols.push_back(k);
  }
  Coeffs sd{};
  if (cols.empty()) return sd;
  Eigen::MatrixXd A(static_cast<Eigen::Index>(idx.size()), static_cast<Eigen::Index>(cols.size()));
  for (std::size_t r = 0; r < idx.size(); ++r) {
    const double tau = curve.tau_s[idx[r]];
    const double w = std::sqrt(curve.edf[idx[r]] / 2.0) / model_variance(c, tau);
    for (std::size_t q = 0; q < cols.size(); ++q) {
      A(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(q)) =
          w * allan_basis(static_cast<NoiseTerm>(cols[q]), tau);
    }
  }
  const Eigen::MatrixXd cov = (A.transpose() * A).inverse();
  for (std::size_t q = 0; q < cols.size(); ++q) {
    const auto qi = static_cast<Eigen::Index>(q);
    sd[cols[q]] = std::sqrt(std::max(0.0, cov(qi, qi)));
  }
  return sd;
}

// One simulated log of `terms` (plus quantisation as white angle noise) of n samples.
std::vector<double> simulate(const NoiseTerms& terms, double dt, std::size_t n, std::uint64_t seed,
                             const FlickerBand& band) {
  NoiseTerms gen = terms;
  gen.quantisation = 0.0;
  NoiseGenerator g(gen, dt, seed, band);
  std::vector<double> y = g.generate(n);
  if (terms.quantisation > 0.0) {
    // Rate sample k = (e_{k+1} - e_k)/dt, e ~ N(0, Q^2): Allan variance 3Q^2/tau^2.
    NormalSampler normal(derive_seed(seed, 0x51));
    double prev = terms.quantisation * normal();
    for (std::size_t k = 0; k < n; ++k) {
      const double e = terms.quantisation * normal();
      y[k] += (e - prev) / dt;
      prev = e;
    }
  }
  return y;
}

struct Bootstrap {
  std::vector<Coeffs> c;  // replicate variances c_k
  double dt = 0.0;
  int used = 0;
};

Bootstrap run_bootstrap(const AllanCurve& curve, const Coeffs& c, const Allow& allow,
                        const AllanFitOptions& o) {
  Bootstrap b;
  int j = 0;
  while ((curve.n >> j) > o.max_bootstrap_samples) ++j;
  const std::size_t nb = curve.n >> j;
  b.dt = curve.dt_s * std::ldexp(1.0, j);
  AllanOptions ao;
  ao.kind = curve.kind;
  ao.overlap = curve.overlap;
  ao.confidence = curve.confidence;
  ao.min_cluster = curve.min_cluster;
  for (const std::int64_t m : curve.m) {
    if (m % (std::int64_t{1} << j) == 0) ao.cluster_sizes.push_back(m >> j);
  }
  if (ao.cluster_sizes.size() < 2 || nb < 3) return b;
  NoiseTerms model;
  for (int k = 0; k < kNumNoiseTerms; ++k) term_ref(model, k) = std::sqrt(c[k]);
  for (int r = 0; r < o.bootstrap_replicates; ++r) {
    const auto y =
        simulate(model, b.dt, nb, derive_seed(o.seed, static_cast<std::uint64_t>(r)), o.flicker);
    const AllanCurve rc = allan_deviation(y, b.dt, ao);
    b.c.push_back(fit_allan_variances(rc, allow));
  }
  b.used = o.bootstrap_replicates;
  return b;
}

// Standard deviation over replicates of f(c_k).
template <class F>
double replicate_std(const Bootstrap& b, int k, F f) {
  if (b.c.size() < 2) return std::numeric_limits<double>::quiet_NaN();
  double mean = 0.0;
  for (const auto& c : b.c) mean += f(c[k]);
  mean /= static_cast<double>(b.c.size());
  double ss = 0.0;
  for (const auto& c : b.c) ss += (f(c[k]) - mean) * (f(c[k]) - mean);
  return std::sqrt(ss / static_cast<double>(b.c.size() - 1));
}

// Local least-squares slope of log adev vs log tau within +-0.3 decade.
double local_slope(const AllanCurve& c, std::size_t i) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  const double li = std::log10(c.tau_s[i]);
  for (std::size_t j = 0; j < c.size(); ++j) {
    const double lj = std::log10(c.tau_s[j]);
    if (std::abs(lj - li) > 0.3 + 1e-12 || !(c.adev[j] > 0.0)) continue;
    const double ly = std::log10(c.adev[j]);
    sx += lj, sy += ly, sxx += lj * lj, sxy += lj * ly, ++n;
  }
  const double den = n * sxx - sx * sx;
  return (n >= 2 && den > 0.0) ? (n * sxy - sx * sy) / den
                               : std::numeric_limits<double>::quiet_NaN();
}

ClassicReadOffs read_offs(const AllanCurve& c) {
  ClassicReadOffs r;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  r.white = r.flicker = r.random_walk = nan;
  if (c.size() == 0) return r;
  std::size_t imin = 0;
  for (std::size_t i = 1; i < c.size(); ++i) {
    if (c.adev[i] > 0.0 && c.adev[i] < c.adev[imin]) imin = i;
  }
  r.flicker = c.adev[imin] / std::sqrt(kFlickerAllanFactor);
  r.flicker_tau_s = c.tau_s[imin];
  double best_n = 0.15, best_k = 0.15;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const double s = local_slope(c, i);
    if (!std::isfinite(s)) continue;
    if (i <= imin && std::abs(s + 0.5) < best_n) {
      best_n = std::abs(s + 0.5);
      r.white = c.adev[i] * std::sqrt(c.tau_s[i]);
      r.white_tau_s = c.tau_s[i];
    }
    if (i >= imin && std::abs(s - 0.5) < best_k) {
      best_k = std::abs(s - 0.5);
      r.random_walk = c.adev[i] * std::sqrt(3.0 / c.tau_s[i]);
      r.random_walk_tau_s = c.tau_s[i];
    }
  }
  return r;
}

}  // namespace

std::string_view to_string(NoiseTerm term) {
  static constexpr std::array<std::string_view, kNumNoiseTerms> names = {
      "quantisation Q", "white N", "bias instability B", "rate random walk K", "rate ramp R"};
  return names[static_cast<std::size_t>(term)];
}

double allan_basis(NoiseTerm term, double tau) {
  switch (term) {
    case NoiseTerm::quantisation:
      return 3.0 / (tau * tau);
    case NoiseTerm::white:
      return 1.0 / tau;
    case NoiseTerm::flicker:
      return kFlickerAllanFactor;
    case NoiseTerm::random_walk:
      return tau / 3.0;
    default:
      return 0.5 * tau * tau;
  }
}

void AllanFitOptions::validate() const {
  if (bootstrap_replicates != 0 && (bootstrap_replicates < 10 || bootstrap_replicates > 10000)) {
    throw_option_error("fit.bootstrap_replicates",
                       fmt::format("{} must be 0 or in [10, 10000]", bootstrap_replicates));
  }
  require_in_range("fit.significance", significance, 0.0, 100.0);
  require_in_range("fit.min_share", min_share, 0.0, 0.5);
  if (max_bootstrap_samples < 1024) {
    throw_option_error("fit.max_bootstrap_samples",
                       fmt::format("{} must be >= 1024", max_bootstrap_samples));
  }
  flicker.validate("fit.flicker");
}

std::array<double, kNumNoiseTerms> fit_allan_variances(const AllanCurve& curve,
                                                       const Allow& allow) {
  const auto idx = usable_points(curve);
  Coeffs c{};
  if (idx.empty()) return c;
  const auto rows = static_cast<Eigen::Index>(idx.size());
  Eigen::MatrixXd A(rows, kNumNoiseTerms);
  Eigen::VectorXd b(rows);
  std::vector<bool> allowed(allow.begin(), allow.end());
  std::vector<double> model(idx.size());
  for (std::size_t r = 0; r < idx.size(); ++r) model[r] = curve.adev[idx[r]] * curve.adev[idx[r]];
  for (int it = 0; it < 20; ++it) {
    for (std::size_t r = 0; r < idx.size(); ++r) {
      const double tau = curve.tau_s[idx[r]];
      // chi-square: sd(sigma^2_hat) = model sqrt(2/edf)
      const double w = std::sqrt(curve.edf[idx[r]] / 2.0) / model[r];
      const auto ri = static_cast<Eigen::Index>(r);
      for (int k = 0; k < kNumNoiseTerms; ++k) {
        A(ri, k) = w * allan_basis(static_cast<NoiseTerm>(k), tau);
      }
      b(ri) = w * curve.adev[idx[r]] * curve.adev[idx[r]];
    }
    const Eigen::VectorXd x = detail::nnls(A, b, allowed);
    Coeffs next{};
    double change = 0.0;
    for (int k = 0; k < kNumNoiseTerms; ++k) {
      next[k] = x(k);
      change = std::max(change, std::abs(next[k] - c[k]) / std::max(std::abs(next[k]), 1e-300));
    }
    c = next;
    bool positive = true;
    for (std::size_t r = 0; r < idx.size(); ++r) {
      model[r] = model_variance(c, curve.tau_s[idx[r]]);
      positive &= model[r] > 0.0;
    }
    if (!positive) break;
    if (change < 1e-9) break;
  }
  return c;
}

AllanFitResult fit_allan_curve(const AllanCurve& curve, const AllanFitOptions& o) {
  o.validate();
  const auto idx = usable_points(curve);
  if (idx.size() < 2) {
    throw_input_error("allan curve", 0,
                      fmt::format("{} usable points; at least 2 are needed", idx.size()));
  }
  AllanFitResult res;
  res.points = static_cast<int>(idx.size());
  Allow allow = o.allow;
  Coeffs c = fit_allan_variances(curve, allow);
  const double tau_lo = curve.tau_s[idx.front()], tau_hi = curve.tau_s[idx.back()];
  // (1) at the bound, (2) not seen in the tau range.
  for (int k = 0; k < kNumNoiseTerms; ++k) {
    FittedTerm& t = res.term[static_cast<std::size_t>(k)];
    if (!o.allow[k]) {
      t.note = "not allowed by the options";
      allow[k] = false;
      continue;
    }
    if (!(c[k] > 0.0)) {
      t.note = "dropped: the fit puts it at zero (no support in the curve)";
      allow[k] = false;
      continue;
    }
    double share = 0.0;
    for (const std::size_t i : idx) {
      const double tau = curve.tau_s[i];
      share = std::max(share,
                       c[k] * allan_basis(static_cast<NoiseTerm>(k), tau) / model_variance(c, tau));
    }
    if (share < o.min_share) {
      t.note = fmt::format(
          "dropped: not seen over tau = [{:.3g}, {:.3g}] s (at most {:.1f} % of "
          "the Allan variance)",
          tau_lo, tau_hi, 100.0 * share);
      allow[k] = false;
    }
  }
  c = fit_allan_variances(curve, allow);
  // (3) significance, from the bootstrap (or the naive errors when replicates == 0).
  auto errors = [&](const Coeffs& cc, Bootstrap* boot) {
    Coeffs sd{};
    if (o.bootstrap_replicates > 0) {
      *boot = run_bootstrap(curve, cc, allow, o);
      for (int k = 0; k < kNumNoiseTerms; ++k) {
        sd[k] = allow[k] ? replicate_std(*boot, k, [](double v) { return v; }) : 0.0;
      }
    } else {
      sd = naive_std(curve, cc, allow);
    }
    return sd;
  };
  Bootstrap boot;
  Coeffs sd = errors(c, &boot);
  bool dropped = false;
  for (int k = 0; k < kNumNoiseTerms; ++k) {
    if (!allow[k]) continue;
    if (!(c[k] >= o.significance * sd[k])) {
      res.term[static_cast<std::size_t>(k)].note =
          fmt::format("dropped: not significant (c = {:.3g} < {} x sd {:.3g}, variance scale)",
                      c[k], o.significance, sd[k]);
      allow[k] = false;
      dropped = true;
    }
  }
  if (dropped) {
    c = fit_allan_variances(curve, allow);
    sd = errors(c, &boot);
  }
  res.bootstrap_replicates = boot.used;
  res.bootstrap_dt_s = boot.dt;
  for (int k = 0; k < kNumNoiseTerms; ++k) {
    FittedTerm& t = res.term[static_cast<std::size_t>(k)];
    if (!allow[k]) {
      c[k] = 0.0;
      continue;
    }
    t.included = true;
    t.value = std::sqrt(c[k]);
    t.uncorrected = t.value;
    if (o.bootstrap_replicates > 0) {
      auto root = [](double v) { return std::sqrt(std::max(0.0, v)); };
      t.std = replicate_std(boot, k, root);
      if (o.bias_correction && !boot.c.empty()) {
        // Bootstrap bias correction: the replicates' mean minus the value they were drawn
        // from estimates the estimator's bias (IRLS, and the Gauss-Markov flicker
        // approximation when the data came from the same generator).
        double mean = 0.0;
        for (const auto& cr : boot.c) mean += root(cr[k]);
        mean /= static_cast<double>(boot.c.size());
        t.value = std::max(0.0, 2.0 * t.value - mean);
        c[k] = t.value * t.value;
      }
    } else {
      t.std = 0.5 * sd[k] / std::max(t.value, 1e-300);  // delta method d sqrt(c) = dc / (2 sqrt c)
    }
    t.note = std::string(kSlopeText[static_cast<std::size_t>(k)]);
    term_ref(res.terms, k) = t.value;
  }
  res.model_adev.resize(curve.size());
  for (std::size_t i = 0; i < curve.size(); ++i) {
    res.model_adev[i] = std::sqrt(model_variance(c, curve.tau_s[i]));
  }
  for (const std::size_t i : idx) {
    const double m = model_variance(c, curve.tau_s[i]);
    const double z = (curve.adev[i] * curve.adev[i] - m) / (m * std::sqrt(2.0 / curve.edf[i]));
    res.chi2 += z * z;
  }
  res.read_offs = read_offs(curve);
  return res;
}

std::string AllanFitResult::summary() const {
  std::string s;
  for (int k = 0; k < kNumNoiseTerms; ++k) {
    const FittedTerm& t = term[static_cast<std::size_t>(k)];
    if (t.included) {
      s += fmt::format("{}: {:.6g} +- {:.3g} {} (2 sd); {}\n", to_string(static_cast<NoiseTerm>(k)),
                       t.value, 2.0 * t.std, kUnit[static_cast<std::size_t>(k)], t.note);
    } else {
      s += fmt::format("{}: - ({})\n", to_string(static_cast<NoiseTerm>(k)), t.note);
    }
  }
  s += fmt::format("read-offs: N {:.4g} at {:.3g} s, B {:.4g} at {:.3g} s, K {:.4g} at {:.3g} s\n",
                   read_offs.white, read_offs.white_tau_s, read_offs.flicker,
                   read_offs.flicker_tau_s, read_offs.random_walk, read_offs.random_walk_tau_s);
  s += fmt::format(
      "{} points, weighted misfit {:.3g}; errors from {} bootstrap replicates at dt "
      "{:.3g} s\n",
      points, chi2, bootstrap_replicates, bootstrap_dt_s);
  return s;
}

}  // namespace fogcal::noise
