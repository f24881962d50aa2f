#include "fogcal/sim/imu_simulator.hpp"

#include <array>
#include <cmath>
#include <random>

#include "fogcal/core/error.hpp"
#include "fogcal/core/seed.hpp"
#include "fogcal/geo/earth.hpp"
#include "fogcal/geo/units.hpp"
#include "fogcal/model/fog_model.hpp"
#include "fogcal/noise/noise_generator.hpp"

namespace fogcal {

using units::kDeg;

void AccelErrorOptions::validate() const {
  for (int i = 0; i < 3; ++i) {
    require_in_range("accel.bias_ug", bias_ug[i], -1e5, 1e5);
    require_in_range("accel.scale_ppm", scale_ppm[i], -1e5, 1e5);
  }
  require_in_range("accel.vrw_ug_rthz", vrw_ug_rthz, 0.0, 1e5);
}

AccelErrorOptions AccelErrorOptions::none() {
  AccelErrorOptions a;
  a.bias_ug.setZero();
  a.scale_ppm.setZero();
  a.vrw_ug_rthz = 0.0;
  return a;
}

void GnssOptions::validate() const {
  require_positive("gnss.interval_s", interval_s);
  require_in_range("gnss.horizontal_sigma_m", horizontal_sigma_m, 0.0, 1e4);
  require_in_range("gnss.vertical_sigma_m", vertical_sigma_m, 0.0, 1e4);
}

void ImuSimOptions::validate() const {
  now.validate("options.now");
  gyro_noise.validate();
  accel.validate();
  gnss.validate();
  require_positive("truth_interval_s", truth_interval_s);
}

ImuSimOptions ImuSimOptions::noise_free(const Coefficients& now) {
  ImuSimOptions o;
  o.now = now;
  o.silence();
  return o;
}

void ImuSimOptions::silence() {
  gyro_noise = GyroNoiseOptions::none();
  accel = AccelErrorOptions::none();
  gnss.horizontal_sigma_m = 0.0;
  gnss.vertical_sigma_m = 0.0;
}

namespace {

// Every `interval_s` on the sample grid (and at the end), appends the truth.
struct TruthRecorder {
  TrajectoryLog* log;
  void record(const TruthSample& s) { log->append({s.t_s, s.pos, s.vel_enu_mps, s.attitude}); }
};

std::size_t steps_for(double interval_s, double dt_s) {
  return std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(interval_s / dt_s)));
}

// Runs the generator, calling sample(k, t_end, dtheta, dv) per sample and keeping the truth.
template <typename Fn>
void run_trajectory(const TrajectorySpec& spec, TrajectoryLog* truth, double truth_interval_s,
                    Fn&& sample) {
  TrajectoryGenerator gen(spec);
  const std::size_t n = gen.samples();
  std::size_t every = steps_for(truth_interval_s, gen.dt_s());
  TruthRecorder rec{truth};
  if (truth != nullptr) {
    *truth = TrajectoryLog("truth:" + spec.name, true, true);
    rec.record(gen.truth());
  }
  Eigen::Vector3d dth;
  Eigen::Vector3d dv;
  for (std::size_t k = 0; k < n; ++k) {
    gen.next(dth, dv);
    sample(k, static_cast<double>(k + 1) * gen.dt_s(), dth, dv, gen);
    if (truth != nullptr && ((k + 1) % every == 0 || k + 1 == n)) rec.record(gen.truth());
  }
}

}  // namespace

ImuLog simulate_ideal_increments(const TrajectorySpec& spec, TrajectoryLog* truth,
                                 double truth_interval_s) {
  spec.validate();
  ImuLog log;
  const std::size_t n = spec.samples();
  log.dt_s = 1.0 / spec.rate_hz;
  log.t_s.resize(n);
  log.dtheta_rad.resize(3, static_cast<Eigen::Index>(n));
  log.dv_mps.resize(3, static_cast<Eigen::Index>(n));
  log.source = "ideal:" + spec.name;
  log.pos0 = spec.origin;
  log.att0 = spec.initial;
  run_trajectory(spec, truth, truth_interval_s,
                 [&](std::size_t k, double t, const Eigen::Vector3d& dth, const Eigen::Vector3d& dv,
                     const TrajectoryGenerator&) {
                   const auto c = static_cast<Eigen::Index>(k);
                   log.t_s[k] = t;
                   log.dtheta_rad.col(c) = dth;
                   log.dv_mps.col(c) = dv;
                 });
  return log;
}

ImuSimResult simulate_imu(const TrajectorySpec& spec, const ImuSimOptions& options,
                          const std::function<void(double)>& progress) {
  spec.validate();
  options.validate();
  ImuSimResult res;
  res.spec = spec;
  RawImuLog& imu = res.imu;
  const std::size_t n = spec.samples();
  const double dt = 1.0 / spec.rate_hz;
  imu.kind = ImuKind::rate;
  imu.gyro_unit = GyroUnit::counts;
  imu.accel_unit = AccelUnit::mps2;
  imu.dt_s = dt;
  imu.t_s.resize(n);
  imu.gyro.resize(3, static_cast<Eigen::Index>(n));
  imu.accel.resize(3, static_cast<Eigen::Index>(n));
  imu.source = "simulated:" + spec.name;
  imu.pos0 = spec.origin;
  imu.att0 = spec.initial;
  imu.vel0_enu =
      Eigen::Vector3d(-spec.initial_speed_mps * std::sin(spec.initial.yaw_deg * kDeg),
                      spec.initial_speed_mps * std::cos(spec.initial.yaw_deg * kDeg), 0.0);

  Rng gyro_rng(derive_seed(options.seed, 1));
  Rng accel_rng(derive_seed(options.seed, 2));
  Rng gnss_rng(derive_seed(options.seed, 3));
  std::normal_distribution<double> n01(0.0, 1.0);
  const GyroNoiseOptions& gn = options.gyro_noise;
  std::vector<noise::NoiseGenerator> gyro_noise;
  for (int i = 0; i < 3; ++i) {
    gyro_noise.emplace_back(gn.axes[static_cast<std::size_t>(i)], dt,
                            derive_seed(options.seed, 10 + static_cast<std::uint64_t>(i)),
                            gn.flicker);
  }
  Eigen::Vector3d jitter;
  for (int i = 0; i < 3; ++i) jitter[i] = 1.0 + 1e-6 * gn.sf_jitter_ppm * n01(gyro_rng);
  Eigen::Vector3d carry = Eigen::Vector3d::Zero();
  const Eigen::Vector3d accel_bias = options.accel.bias_ug * units::kMicroG;
  const Eigen::Vector3d accel_scale = Eigen::Vector3d::Ones() + 1e-6 * options.accel.scale_ppm;
  const double accel_white = options.accel.vrw_ug_rthz * units::kMicroG / std::sqrt(dt);

  const GnssOptions& go = options.gnss;
  const std::size_t gnss_every = steps_for(go.interval_s, dt);
  res.gnss = TrajectoryLog("gnss:" + spec.name, false, false);
  auto gnss_fix = [&](const TruthSample& s) {
    const double dn = go.horizontal_sigma_m * n01(gnss_rng);
    const double de = go.horizontal_sigma_m * n01(gnss_rng);
    const double du = go.vertical_sigma_m * n01(gnss_rng);
    res.gnss.append({s.t_s, offset_enu(s.pos, de, dn, du), Eigen::Vector3d::Zero(), Attitude{}});
  };

  if (go.enabled) {  // the first fix at t = 0
    TruthSample start;
    start.pos = spec.origin;
    gnss_fix(start);
  }
  run_trajectory(spec, &res.truth, options.truth_interval_s,
                 [&](std::size_t k, double t, const Eigen::Vector3d& dth, const Eigen::Vector3d& dv,
                     const TrajectoryGenerator& gen) {
                   const auto c = static_cast<Eigen::Index>(k);
                   imu.t_s[k] = t;
                   // Gyro: true mean rate in deg/h plus noise, then the FOG model.
                   Eigen::Vector3d w_dph = dth / (dt * units::kDph);
                   for (int i = 0; i < 3; ++i) {
                     w_dph[i] += gyro_noise[static_cast<std::size_t>(i)].next();
                   }
                   Eigen::Vector3d out;
                   fog_forward(options.now.data(), w_dph.data(), out.data());
                   out = out.cwiseProduct(jitter);
                   if (gn.quantisation > 0.0) {
                     // Quantise the output per sample, carrying the remainder (pulse counting).
                     for (int i = 0; i < 3; ++i) {
                       carry[i] += out[i];
                       const double q = gn.quantisation * std::round(carry[i] / gn.quantisation);
                       carry[i] -= q;
                       out[i] = q;
                     }
                   }
                   imu.gyro.col(c) = out;
                   Eigen::Vector3d f = (dv / dt).cwiseProduct(accel_scale) + accel_bias;
                   if (accel_white > 0.0) {
                     for (int i = 0; i < 3; ++i) f[i] += accel_white * n01(accel_rng);
                   }
                   imu.accel.col(c) = f;
                   if (go.enabled && (k + 1) % gnss_every == 0) gnss_fix(gen.truth());
                   if (progress && (k & 0xFFFF) == 0) {
                     progress(static_cast<double>(k) / static_cast<double>(n));
                   }
                 });
  if (progress) progress(1.0);
  return res;
}

}  // namespace fogcal
