#include "fogcal/sim/rotation_simulator.hpp"

#include <cmath>
#include <random>

#include <fmt/format.h>

#include "fogcal/core/error.hpp"
#include "fogcal/core/seed.hpp"
#include "fogcal/geo/units.hpp"
#include "fogcal/model/fog_model.hpp"
#include "fogcal/noise/dwell_sampler.hpp"
#include "fogcal/noise/noise_generator.hpp"
#include "fogcal/noise/normal_sampler.hpp"

namespace fogcal {

namespace {

// Random streams of one simulation, all derived from its seed.
enum Stream : std::uint64_t { kJitter = 0, kGyroNoise = 10, kAccelNoise = 20 };

std::string dwell_label(int k) {
  return fmt::format("P{:02d}", k + 1);
}

// Scale-factor jitter factors (1 + j) per dwell and axis.
std::vector<Eigen::Vector3d> draw_jitter(int dwells, const GyroNoiseOptions& n,
                                         std::uint64_t seed) {
  Rng rng(derive_seed(seed, kJitter));
  std::normal_distribution<double> n01(0.0, 1.0);
  std::vector<Eigen::Vector3d> j(static_cast<std::size_t>(dwells));
  for (auto& v : j) {
    for (int a = 0; a < 3; ++a) v[a] = 1.0 + 1e-6 * n.sf_jitter_ppm * n01(rng);
  }
  return j;
}

// The dwell whose jitter applies to sample i: the current dwell, or the one a turn leaves.
int jitter_dwell(const RotationSchedule& s, std::size_t i) {
  const auto it = std::upper_bound(s.dwell_start.begin(), s.dwell_start.end(), i);
  return static_cast<int>(it - s.dwell_start.begin()) - 1;
}

Eigen::Vector3d gyro_rate_dph(const Eigen::Vector3d& dtheta, double dt) {
  return dtheta / (dt * units::kDph);
}

void simulate_samples(const RotationSimOptions& o, RotationSimResult& res) {
  const RotationSchedule& s = res.schedule;
  const double dt = s.dt_s();
  const std::size_t n = s.total_samples;
  const std::vector<Eigen::Vector3d> jitter = draw_jitter(s.dwells(), o.gyro_noise, o.seed);
  std::vector<noise::NoiseGenerator> gyro_gen, accel_gen;
  for (std::uint64_t a = 0; a < 3; ++a) {
    gyro_gen.emplace_back(o.gyro_noise.axes[a], dt, derive_seed(o.seed, kGyroNoise + a),
                          o.gyro_noise.flicker);
    accel_gen.emplace_back(o.accel_noise.axes[a], dt, derive_seed(o.seed, kAccelNoise + a),
                           o.accel_noise.flicker);
  }
  SampleLog& log = res.samples;
  log.source = "simulated rotation schedule";
  log.t_s.resize(n);
  log.N.resize(static_cast<Eigen::Index>(n), 3);
  log.accel.emplace(static_cast<Eigen::Index>(n), 3);
  log.position.emplace(n);
  std::vector<std::string> labels;
  for (int k = 0; k < s.dwells(); ++k) labels.push_back(dwell_label(k));
  const double q = o.gyro_noise.quantisation;
  Eigen::Vector3d carry = Eigen::Vector3d::Zero();
  Eigen::Vector3d dth, dv;
  int dwell = 0;
  for (std::size_t i = 0; i < n; ++i) {
    s.increments(i, dth, dv, dwell);
    const auto r = static_cast<Eigen::Index>(i);
    log.t_s[i] = static_cast<double>(i + 1) * dt;
    Eigen::Vector3d w = gyro_rate_dph(dth, dt);
    Eigen::Vector3d f = dv / dt;
    for (std::size_t a = 0; a < 3; ++a) {
      w[static_cast<Eigen::Index>(a)] += gyro_gen[a].next();
      f[static_cast<Eigen::Index>(a)] += accel_gen[a].next();
    }
    Eigen::Vector3d out = fog_output(o.gyro_truth, w)
                              .cwiseProduct(jitter[static_cast<std::size_t>(jitter_dwell(s, i))]);
    if (q > 0.0) {
      for (int a = 0; a < 3; ++a) {
        carry[a] += out[a];
        out[a] = q * std::round(carry[a] / q);
        carry[a] -= out[a];
      }
    }
    log.N.row(r) = out.transpose();
    log.accel->row(r) = accel_output(o.accel_truth, f).transpose();
    (*log.position)[i] = dwell >= 0 ? labels[static_cast<std::size_t>(dwell)] : "transition";
  }
}

void simulate_means(const RotationSimOptions& o, RotationSimResult& res) {
  const RotationSchedule& s = res.schedule;
  const double dt = s.dt_s();
  const int m = s.dwells();
  const std::vector<Eigen::Vector3d> jitter = draw_jitter(m, o.gyro_noise, o.seed);
  std::vector<noise::Interval> intervals;
  for (int k = 0; k < m; ++k) {
    intervals.push_back({static_cast<double>(s.dwell_start[static_cast<std::size_t>(k)]) * dt,
                         static_cast<double>(s.dwell_samples) * dt});
  }
  // Dwell-mean noise, exact joint distribution per axis.
  Eigen::Matrix3Xd gyro_noise = Eigen::Matrix3Xd::Zero(3, m), accel_noise = gyro_noise;
  auto draw = [&](const auto& model, std::uint64_t stream, Eigen::Matrix3Xd& out) {
    for (std::uint64_t a = 0; a < 3; ++a) {
      if (model.axes[a].is_zero()) continue;
      noise::NormalSampler normal(derive_seed(o.seed, stream + a));
      out.row(static_cast<Eigen::Index>(a)) =
          noise::DwellMeanSampler(
              noise::dwell_mean_covariance(model.axes[a], intervals, model.flicker))
              .draw(normal)
              .transpose();
    }
  };
  draw(o.gyro_noise, kGyroNoise, gyro_noise);
  draw(o.accel_noise, kAccelNoise, accel_noise);
  ImuDwellData& d = res.means;
  d.source = "simulated rotation schedule (means)";
  d.gyro_unit = GyroUnit::counts;
  d.has_accel = true;
  d.dt_s = dt;
  d.site = s.site;
  Eigen::Vector3d dth, dv;
  int dwell = 0;
  for (int k = 0; k < m; ++k) {
    const auto ks = static_cast<std::size_t>(k);
    s.increments(s.dwell_start[ks], dth, dv, dwell);
    ImuDwell w;
    w.label = dwell_label(k);
    w.begin = s.dwell_start[ks];
    w.end = w.begin + s.dwell_samples;
    w.start_s = intervals[ks].start_s;
    w.dwell_s = intervals[ks].duration_s;
    w.gyro = fog_output(o.gyro_truth, gyro_rate_dph(dth, dt) + gyro_noise.col(k))
                 .cwiseProduct(jitter[ks]);
    w.accel = accel_output(o.accel_truth, dv / dt + accel_noise.col(k));
    d.dwells.push_back(std::move(w));
  }
  // Transition windows: white gyro noise and the jitter.
  noise::NormalSampler normal(derive_seed(o.seed, kGyroNoise + 3));
  Eigen::Vector3d white;
  for (int a = 0; a < 3; ++a) {
    white[a] = o.gyro_noise.axes[static_cast<std::size_t>(a)].white / std::sqrt(dt);
  }
  const auto margin = static_cast<std::size_t>(o.margin_samples);
  for (int k = 0; k + 1 < m; ++k) {
    const ImuDwell& a = d.dwells[static_cast<std::size_t>(k)];
    const ImuDwell& b = d.dwells[static_cast<std::size_t>(k + 1)];
    const std::size_t first = a.end - std::min(margin, s.dwell_samples / 2) - 1;
    const std::size_t last = b.begin + std::min(margin, s.dwell_samples / 2);  // one past
    ImuTransition t;
    t.from = k;
    t.dt_s = dt;
    t.start_s = static_cast<double>(first) * dt;
    t.gyro.resize(3, static_cast<Eigen::Index>(last - first));
    for (std::size_t i = first; i < last; ++i) {
      s.increments(i, dth, dv, dwell);
      Eigen::Vector3d w = gyro_rate_dph(dth, dt);
      for (int ax = 0; ax < 3; ++ax) w[ax] += white[ax] * normal();
      t.gyro.col(static_cast<Eigen::Index>(i - first)) =
          fog_output(o.gyro_truth, w)
              .cwiseProduct(jitter[static_cast<std::size_t>(jitter_dwell(s, i))]);
    }
    d.transitions.push_back(std::move(t));
  }
}

}  // namespace

void RotationSimOptions::validate() const {
  schedule.validate();
  gyro_truth.validate("gyro_truth");
  accel_truth.validate("accel_truth");
  gyro_noise.validate();
  accel_noise.validate();
  require_in_range("margin_samples", margin_samples, 1, 100000);
  if (gyro_noise.spike_probability > 0.0) {
    throw_option_error("noise.spike_probability",
                       "spikes are not simulated for rotation schedules (a spike inside a turn "
                       "would corrupt its integration)");
  }
}

AccelCoefficients RotationSimOptions::default_accel_truth() {
  AccelCoefficients a = AccelCoefficients::ideal();
  const double ppm[3] = {60.0, -40.0, 25.0}, ug[3] = {80.0, -50.0, 120.0};
  for (int i = 0; i < 3; ++i) {
    a[Kax + i] = 1.0 + 1e-6 * ppm[i];
    a[axo + i] = ug[i] * units::kMicroG;
  }
  a[Eayx] = 25.0 * units::kArcsec;
  a[Eazx] = -15.0 * units::kArcsec;
  a[Eazy] = 30.0 * units::kArcsec;
  return a;
}

RotationSimOptions RotationSimOptions::noise_free() {
  RotationSimOptions o;
  o.gyro_noise = GyroNoiseOptions::none();
  o.accel_noise = AccelNoiseOptions::none();
  return o;
}

RotationSimResult simulate_rotation_schedule(const RotationSimOptions& o) {
  o.validate();
  RotationSimResult res;
  res.schedule = make_rotation_schedule(o.schedule);
  if (!o.means_only && static_cast<double>(res.schedule.total_samples) > 5e8) {
    throw_option_error("schedule", "more than 5e8 samples; lower dwell_s or rate_hz");
  }
  if (o.means_only) {
    simulate_means(o, res);
  } else {
    simulate_samples(o, res);
  }
  return res;
}

RawImuLog raw_imu_log(const RotationSimResult& r) {
  const SampleLog& s = r.samples;
  RawImuLog log;
  log.source = s.source;
  log.kind = ImuKind::rate;
  log.gyro_unit = GyroUnit::counts;
  log.accel_unit = AccelUnit::mps2;
  log.dt_s = r.schedule.dt_s();
  log.pos0 = r.schedule.site;
  if (!r.schedule.attitudes.empty()) log.att0 = r.schedule.attitudes.front();
  log.vel0_enu = Eigen::Vector3d::Zero();
  log.t_s = s.t_s;
  log.gyro = s.N.transpose();
  log.accel = s.accel ? Eigen::Matrix3Xd(s.accel->transpose())
                      : Eigen::Matrix3Xd::Zero(3, static_cast<Eigen::Index>(s.size()));
  return log;
}

}  // namespace fogcal
