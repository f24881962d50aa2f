#include "fogcal/sim/static_simulator.hpp"

#include <cmath>
#include <random>

#include <fmt/format.h>

#include "fogcal/core/error.hpp"
#include "fogcal/geo/earth.hpp"
#include "fogcal/geo/units.hpp"
#include "fogcal/io/static_segments.hpp"
#include "fogcal/model/fog_model.hpp"
#include "fogcal/sim/attitudes.hpp"

namespace fogcal {

void StaticSimOptions::validate() const {
  truth.validate("truth");
  require_in_range("site.lat_deg", site.lat_deg(), -89.9, 89.9);
  require_in_range("dwell_s", dwell_s, 1e-3, 1e7);
  require_in_range("rate_hz", rate_hz, 1e-3, 1e5);
  require_in_range("transition_s", transition_s, 0.0, 1e4);
  noise.validate();
  if (samples && dwell_s * rate_hz < 1.0) {
    throw_option_error("dwell_s",
                       "a position must hold at least one sample (dwell_s * rate_hz >= 1)");
  }
  if (samples && static_cast<double>(attitudes.empty() ? 24 : attitudes.size()) *
                         (dwell_s + transition_s) * rate_hz >
                     5e8) {
    throw_option_error("samples", "more than 5e8 samples requested; lower dwell_s or rate_hz");
  }
}

namespace {

struct AxisNoise {
  GaussMarkov gm[3];
  explicit AxisNoise(const GyroNoiseOptions& n)
      : gm{{n.bias_instability_dph, n.bias_corr_s},
           {n.bias_instability_dph, n.bias_corr_s},
           {n.bias_instability_dph, n.bias_corr_s}} {}
};

// Mean of the Gauss-Markov bias over `dwell_s`, stepped at (at most) 1 s.
double gm_mean_over(GaussMarkov& gm, double dwell_s, Rng& rng) {
  const int steps = std::max(1, static_cast<int>(std::ceil(dwell_s)));
  const double dt = dwell_s / steps;
  double sum = 0.0;
  for (int i = 0; i < steps; ++i) sum += gm.step(dt, rng);
  return sum / steps;
}

}  // namespace

StaticSimResult simulate_static(const StaticSimOptions& o) {
  o.validate();
  const std::vector<Attitude> atts = o.attitudes.empty() ? cube_attitudes_24() : o.attitudes;
  const GyroNoiseOptions& nz = o.noise;
  Rng rng(o.seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  AxisNoise noise(nz);
  for (auto& g : noise.gm) g.reset(rng);

  const auto m = static_cast<Eigen::Index>(atts.size());
  StaticSimResult res;
  StaticPositions& p = res.positions;
  p.N.resize(m, 3);
  p.attitudes = atts;
  p.site = o.site;
  const double white_density = units::arw_to_density_dph_rthz(nz.arw_deg_rth);  // (deg/h)/sqrt(Hz)

  SampleLog log;
  std::size_t per_pos = 0, per_move = 0;
  if (o.samples) {
    per_pos = static_cast<std::size_t>(std::llround(o.dwell_s * o.rate_hz));
    per_move = static_cast<std::size_t>(std::llround(o.transition_s * o.rate_hz));
    const std::size_t total = per_pos * atts.size() + per_move * (atts.size() - 1);
    log.t_s.reserve(total);
    log.N.resize(static_cast<Eigen::Index>(total), 3);
    log.position.emplace();
    log.position->reserve(total);
    log.source = "simulated";
  }
  const double dt = 1.0 / o.rate_hz;
  const double white_sample = white_density * std::sqrt(o.rate_hz);
  std::size_t row = 0;
  double t = 0.0;
  auto emit = [&](const Coefficients& c, const Eigen::Vector3d& w, const std::string& label) {
    Eigen::Vector3d n = fog_output(c, w);
    for (int a = 0; a < 3; ++a) {
      if (nz.spike_probability > 0.0 && u01(rng) < nz.spike_probability) {
        n[a] += (u01(rng) < 0.5 ? -1.0 : 1.0) * nz.spike_dph * c[Kgx + a];
      }
      if (nz.quantisation > 0.0) n[a] = nz.quantisation * std::round(n[a] / nz.quantisation);
    }
    t += dt;
    log.t_s.push_back(t);
    log.N.row(static_cast<Eigen::Index>(row++)) = n.transpose();
    log.position->push_back(label);
  };

  for (Eigen::Index k = 0; k < m; ++k) {
    const Attitude& att = atts[static_cast<std::size_t>(k)];
    const Eigen::Vector3d w_true = earth_rate_body_dph(att, o.site.lat_rad);
    // Scale-factor jitter: one draw per position and axis.
    Coefficients c = o.truth;
    for (int a = 0; a < 3; ++a) c[Kgx + a] *= 1.0 + 1e-6 * nz.sf_jitter_ppm * n01(rng);
    const std::string label = fmt::format("P{:02d}", k + 1);
    p.labels.push_back(label);
    p.dwell_s.push_back(o.dwell_s);
    if (!o.samples) {
      Eigen::Vector3d w = w_true;
      for (int a = 0; a < 3; ++a) {
        w[a] += white_density / std::sqrt(o.dwell_s) * n01(rng);
        w[a] += gm_mean_over(noise.gm[a], o.dwell_s, rng);
      }
      p.N.row(k) = fog_output(c, w).transpose();
      // Between positions the bias keeps evolving.
      if (o.transition_s > 0.0) {
        for (auto& g : noise.gm) g.step(o.transition_s, rng);
      }
      continue;
    }
    if (k > 0 && per_move > 0) {
      // Rate-table move: 1 rad over the transition about the body x axis, on top of Earth rate.
      const Eigen::Vector3d spin(units::rad_to_deg(1.0) * 3600.0 / o.transition_s, 0.0, 0.0);
      for (std::size_t i = 0; i < per_move; ++i) {
        Eigen::Vector3d w = w_true + spin;
        for (int a = 0; a < 3; ++a) w[a] += white_sample * n01(rng) + noise.gm[a].step(dt, rng);
        emit(o.truth, w, "transition");
      }
    }
    for (std::size_t i = 0; i < per_pos; ++i) {
      Eigen::Vector3d w = w_true;
      for (int a = 0; a < 3; ++a) w[a] += white_sample * n01(rng) + noise.gm[a].step(dt, rng);
      emit(c, w, label);
    }
  }
  if (o.samples) {
    const StaticSegmentOptions seg;
    StaticPositions from_samples = positions_from_samples(log, seg);
    from_samples.attitudes = atts;
    from_samples.site = o.site;
    res.positions = std::move(from_samples);
    res.samples = std::move(log);
  }
  return res;
}

}  // namespace fogcal
