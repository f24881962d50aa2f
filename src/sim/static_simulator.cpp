#include "fogcal/sim/static_simulator.hpp"

#include <cmath>
#include <random>

#include <fmt/format.h>

#include "fogcal/core/error.hpp"
#include "fogcal/core/memory_budget.hpp"
#include "fogcal/geo/earth.hpp"
#include "fogcal/io/static_segments.hpp"
#include "fogcal/model/fog_model.hpp"
#include "fogcal/noise/dwell_sampler.hpp"
#include "fogcal/noise/noise_generator.hpp"
#include "fogcal/noise/normal_sampler.hpp"
#include "fogcal/sim/attitudes.hpp"

namespace fogcal {

void StaticSimOptions::validate() const {
  truth.validate("truth");
  require_in_range("site.lat_deg", site.lat_deg(), -89.9, 89.9);
  require_in_range("dwell_s", dwell_s, 1e-3, 1e7);
  require_in_range("rate_hz", rate_hz, 1e-3, 1e4);
  require_in_range("transition_s", transition_s, 0.0, 1e4);
  noise.validate();
  if (samples && dwell_s * rate_hz < 1.0) {
    throw_option_error("dwell_s",
                       "a position must hold at least one sample (dwell_s * rate_hz >= 1)");
  }
  if (samples) {
    // Held as times and three rates per sample while the file is written.
    const double n = static_cast<double>(attitudes.empty() ? 24 : attitudes.size()) *
                     (dwell_s + transition_s) * rate_hz;
    require_fits_in_memory("dwell_s/rate_hz", n, 4 * sizeof(double),
                           "lower the dwell or the sample rate");
  }
}

namespace {

// Random streams of one simulation, all derived from its seed.
enum StaticStream : std::uint64_t { kStaticJitter = 0, kStaticAxisNoise = 10, kStaticSpikes = 20 };

}  // namespace

StaticSimResult simulate_static(const StaticSimOptions& o) {
  o.validate();
  const std::vector<Attitude> atts = o.attitudes.empty() ? cube_attitudes_24() : o.attitudes;
  const GyroNoiseOptions& nz = o.noise;
  Rng rng(derive_seed(o.seed, kStaticJitter));
  std::normal_distribution<double> n01(0.0, 1.0);
  Rng spike_rng(derive_seed(o.seed, kStaticSpikes));
  std::uniform_real_distribution<double> u01(0.0, 1.0);

  const auto m = static_cast<Eigen::Index>(atts.size());
  StaticSimResult res;
  StaticPositions& p = res.positions;
  p.N.resize(m, 3);
  p.attitudes = atts;
  p.site = o.site;
  // Dwell k starts at k (dwell + transition): the noise runs on through the transitions.
  std::vector<noise::Interval> intervals;
  for (Eigen::Index k = 0; k < m; ++k) {
    const double start = static_cast<double>(k) * (o.dwell_s + o.transition_s);
    intervals.push_back({start, o.dwell_s});
    p.start_s.push_back(start);
    p.dwell_s.push_back(o.dwell_s);
    p.labels.push_back(fmt::format("P{:02d}", k + 1));
  }
  // Scale-factor jitter: one draw per position and axis.
  std::vector<Coefficients> jittered(atts.size(), o.truth);
  for (auto& c : jittered) {
    for (int a = 0; a < 3; ++a) c[Kgx + a] *= 1.0 + 1e-6 * nz.sf_jitter_ppm * n01(rng);
  }

  if (!o.samples) {
    // Means drawn from their exact joint distribution (noise/dwell_covariance.hpp): the same
    // model the bound and the least-squares weights use.
    Eigen::Matrix3Xd noise = Eigen::Matrix3Xd::Zero(3, m);
    for (int a = 0; a < 3; ++a) {
      const noise::NoiseTerms& t = nz.axes[static_cast<std::size_t>(a)];
      if (t.is_zero()) continue;
      const noise::DwellMeanSampler sampler(noise::dwell_mean_covariance(t, intervals, nz.flicker));
      noise::NormalSampler normal(
          derive_seed(o.seed, kStaticAxisNoise + static_cast<std::uint64_t>(a)));
      noise.row(a) = sampler.draw(normal).transpose();
    }
    for (Eigen::Index k = 0; k < m; ++k) {
      const Eigen::Vector3d w =
          earth_rate_body_dph(atts[static_cast<std::size_t>(k)], o.site.lat_rad) + noise.col(k);
      p.N.row(k) = fog_output(jittered[static_cast<std::size_t>(k)], w).transpose();
    }
    return res;
  }

  // Samples: every raw sample, the noise generated in time (noise/noise_generator.hpp).
  const double dt = 1.0 / o.rate_hz;
  std::vector<noise::NoiseGenerator> gen;
  for (int a = 0; a < 3; ++a) {
    gen.emplace_back(nz.axes[static_cast<std::size_t>(a)], dt,
                     derive_seed(o.seed, kStaticAxisNoise + static_cast<std::uint64_t>(a)),
                     nz.flicker);
  }
  const auto per_pos = static_cast<std::size_t>(std::llround(o.dwell_s * o.rate_hz));
  const auto per_move = static_cast<std::size_t>(std::llround(o.transition_s * o.rate_hz));
  const std::size_t total = per_pos * atts.size() + per_move * (atts.size() - 1);
  SampleLog log;
  log.t_s.reserve(total);
  log.N.resize(static_cast<Eigen::Index>(total), 3);
  log.position.emplace();
  log.position->reserve(total);
  log.source = "simulated";
  std::size_t row = 0;
  auto emit = [&](const Coefficients& c, const Eigen::Vector3d& w_true, const std::string& label) {
    Eigen::Vector3d w = w_true;
    for (int a = 0; a < 3; ++a) w[a] += gen[static_cast<std::size_t>(a)].next();
    Eigen::Vector3d n = fog_output(c, w);
    for (int a = 0; a < 3; ++a) {
      if (nz.spike_probability > 0.0 && u01(spike_rng) < nz.spike_probability) {
        n[a] += (u01(spike_rng) < 0.5 ? -1.0 : 1.0) * nz.spike_dph * c[Kgx + a];
      }
      if (nz.quantisation > 0.0) n[a] = nz.quantisation * std::round(n[a] / nz.quantisation);
    }
    log.t_s.push_back(static_cast<double>(row + 1) * dt);
    log.N.row(static_cast<Eigen::Index>(row++)) = n.transpose();
    log.position->push_back(label);
  };
  for (Eigen::Index k = 0; k < m; ++k) {
    const Attitude& att = atts[static_cast<std::size_t>(k)];
    const Eigen::Vector3d w_true = earth_rate_body_dph(att, o.site.lat_rad);
    if (k > 0 && per_move > 0) {
      // Rate-table move: 1 rad over the transition about the body x axis, on top of Earth rate.
      const Eigen::Vector3d spin(units::rad_to_deg(1.0) * 3600.0 / o.transition_s, 0.0, 0.0);
      for (std::size_t i = 0; i < per_move; ++i) emit(o.truth, w_true + spin, "transition");
    }
    for (std::size_t i = 0; i < per_pos; ++i) {
      emit(jittered[static_cast<std::size_t>(k)], w_true, p.labels[static_cast<std::size_t>(k)]);
    }
  }
  const StaticSegmentOptions seg;
  StaticPositions from_samples = positions_from_samples(log, seg);
  from_samples.attitudes = atts;
  from_samples.site = o.site;
  res.positions = std::move(from_samples);
  res.samples = std::move(log);
  return res;
}

}  // namespace fogcal
