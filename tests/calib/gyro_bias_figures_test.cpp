#include "fogcal/calib/gyro_bias_figures.hpp"

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "../test_env.hpp"
#include "fogcal/calib/imu_calibration.hpp"
#include "fogcal/io/imu_samples.hpp"
#include "fogcal/model/fog_model.hpp"
#include "fogcal/sim/rotation_simulator.hpp"

namespace fogcal::calib {
namespace {

// The reported error against the experiment's average, in a Monte Carlo of sampled logs (the
// noise generator's time series, not the dwell-mean covariance the figure is computed from):
// the observed error is the estimate minus the truth minus the true noise averaged over the
// dwells, measured from the samples themselves (noisy minus noise-free log, compensated with
// the true coefficients).
TEST(GyroBiasFigures, ExperimentAverageStdMatchesAMonteCarlo) {
  FOGCAL_RELEASE_ONLY("a Monte Carlo over 12 sampled logs");
  RotationSimOptions o;
  o.schedule.rate_hz = 20.0;
  o.gyro_noise.sf_jitter_ppm = 0.0;
  RotationSimOptions clean_o = o;
  clean_o.gyro_noise = GyroNoiseOptions::none();
  clean_o.accel_noise = AccelNoiseOptions::none();
  const RotationSimResult clean = simulate_rotation_schedule(clean_o);
  ImuCalibrationOptions co;
  co.site = o.schedule.site;
  co.solve.lm.noise = o.gyro_noise;
  co.solve.accel_noise = o.accel_noise;
  co.ladder = false;
  const int runs = 12;
  double sum_sq = 0.0, reported_sq = 0.0;
  int n = 0;
  for (int r = 0; r < runs; ++r) {
    RotationSimOptions ro = o;
    ro.seed = 700 + static_cast<std::uint64_t>(r);
    RotationSimResult sim = simulate_rotation_schedule(ro);
    const OutputMatrix noisy_n = sim.samples.N;
    const ImuDwellData data = extract_imu_dwells(imu_samples_from_log(std::move(sim.samples), {}));
    ASSERT_EQ(data.size(), 24);
    // The true noise averaged over the averaged parts of the dwells, weighted by length.
    Eigen::Vector3d avg = Eigen::Vector3d::Zero();
    double total = 0.0;
    for (const ImuDwell& d : data.dwells) {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (std::size_t i = d.begin; i < d.end; ++i) {
        const auto row = static_cast<Eigen::Index>(i);
        sum += compensate(o.gyro_truth, noisy_n.row(row).transpose()) -
               compensate(o.gyro_truth, clean.samples.N.row(row).transpose());
      }
      avg += sum / static_cast<double>(d.end - d.begin) * d.dwell_s;
      total += d.dwell_s;
    }
    avg /= total;
    const ImuCalibrationReport rep = calibrate_imu(data, co);
    ASSERT_TRUE(rep.gyro_bias.has_value());
    for (int a = 0; a < 3; ++a) {
      const auto u = static_cast<std::size_t>(a);
      const double err = rep.estimate.gyro[wxo + a] - o.gyro_truth[wxo + a] - avg[a];
      sum_sq += err * err;
      reported_sq += std::pow(rep.gyro_bias->vs_experiment_dph[u], 2);
      ++n;
    }
  }
  const double observed = std::sqrt(sum_sq / n), reported = std::sqrt(reported_sq / n);
  std::printf(
      "gyro bias vs the experiment average: observed rms %.3g deg/h, reported %.3g "
      "(%d runs x 3 axes)\n",
      observed, reported, runs);
  EXPECT_NEAR(observed / reported, 1.0, 0.25);
}

}  // namespace
}  // namespace fogcal::calib
