#include "fogcal/calib/imu_least_squares.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "imu_test_util.hpp"

#include "../test_env.hpp"
#include "calib_test_util.hpp"
#include "fogcal/calib/least_squares.hpp"
#include "fogcal/core/error.hpp"
#include "fogcal/geo/units.hpp"
#include "fogcal/io/imu_samples.hpp"
#include "fogcal/sim/rotation_simulator.hpp"

namespace fogcal::calib {
namespace {

using units::kArcsec;
using units::kMicroG;

// The default experiment (24 cube attitudes, 90 deg turns, the paper's gyro, a
// navigation-grade accelerometer) and a preset that is not the truth.
struct Experiment {
  RotationSimOptions o;
  ImuParameters truth, preset;
  explicit Experiment(bool noise_free = true) {
    if (noise_free) o = RotationSimOptions::noise_free();
    o.means_only = true;
    truth = imu_parameters(o.gyro_truth, o.accel_truth);
    Coefficients g = o.gyro_truth;
    g[Kgx] *= 1 + 200e-6;
    g[Kgz] *= 1 - 150e-6;
    g[wyo] += 0.01;
    g[Egxy] += 3e-5;
    g[Egzx] -= 2e-5;
    preset = imu_parameters(g, AccelCoefficients::ideal());
  }
  ImuParameters half() const {
    Coefficients g;
    AccelCoefficients a;
    split_imu_parameters(preset, g, a);
    return ImuSolveOptions{}.prior.half_widths(g, a);
  }
};

// Errors of an estimate in the targets' units: ppm, deg/h, arcsec, ug, ug/g^2.
Eigen::VectorXd errors(const ImuParameters& z, const ImuParameters& truth) {
  Eigen::VectorXd e = z - truth;
  for (int i : {0, 1, 2, kAccelOffset + 0, kAccelOffset + 1, kAccelOffset + 2})
    e[i] *= 1e6 / truth[i];
  for (int i = 6; i < 12; ++i) e[i] /= kArcsec;
  for (int i = kAccelOffset + axo; i <= kAccelOffset + azo; ++i) e[i] /= kMicroG;
  for (int i = kAccelOffset + Eayx; i <= kAccelOffset + Eazy; ++i) e[i] /= kArcsec;
  for (int i = kAccelOffset + K2ax; i < kNumImuParameters; ++i) e[i] *= 9.80665 * 9.80665 / kMicroG;
  return e;
}

void expect_recovered(const Eigen::VectorXd& e, const ImuParameterFlags& estimated) {
  for (int i = 0; i < kNumImuParameters; ++i) {
    if (!estimated[static_cast<std::size_t>(i)]) continue;
    const double tol = i < 6 ? (i < 3 ? 0.1 : 1e-5) : (i < 12 ? 0.1 : 0.1);  // ppm, deg/h, ", ug
    EXPECT_LT(std::abs(e[i]), tol) << imu_parameter_name(i) << " error " << e[i];
  }
}

TEST(ImuLeastSquares, RanksPerSourceSet) {
  // The whitened, prior-scaled Jacobian: the norm sees 9 of the gyro's 12 (a rotation of the
  // triad is invisible) and, on the cube schedule, the accelerometers' K and biases only;
  // adding the vertical references the gyro to the accelerometer frame (all 12), and the
  // rotations also separate the quadratic terms from the biases.
  Experiment x;
  const RotationSimResult sim = simulate_rotation_schedule(x.o);
  const ImuProblem p(sim.means, x.o.schedule.site, x.preset);
  const ImuSolveOptions so;
  const SourceSetAnalysis norm = analyse_sources(p, SourceSet::only_norm(), x.preset, x.half(), so);
  const SourceSetAnalysis vert =
      analyse_sources(p, SourceSet::norm_vertical(), x.preset, x.half(), so);
  const SourceSetAnalysis all = analyse_sources(p, SourceSet::all(), x.preset, x.half(), so);
  EXPECT_EQ(norm.gyro_rank, 9);
  EXPECT_EQ(norm.accel_rank, 6);
  EXPECT_EQ(norm.rank, 15);
  EXPECT_EQ(vert.gyro_rank, 12);
  EXPECT_EQ(vert.accel_rank, 9);
  EXPECT_EQ(all.gyro_rank, 12);
  EXPECT_EQ(all.accel_rank, 12);
  EXPECT_EQ(all.rank, 24);
  // The selection holds exactly the undetermined ones.
  const std::vector<std::string> held_norm = {"Egxy-Egyx", "Egxz-Egzx", "Egyz-Egzy", "Eayx", "Eazx",
                                              "Eazy",      "K2ax",      "K2ay",      "K2az"};
  EXPECT_EQ(norm.held(), held_norm);
  EXPECT_EQ(vert.held(), (std::vector<std::string>{"K2ax", "K2ay", "K2az"}));
  EXPECT_TRUE(all.held().empty());
  // Rotation alone (with the accelerometer norm) determines the gyro's scale factors and all six
  // misalignments but not its biases: the Earth-rate removal subtracts the dwell's own
  // compensated rate, so a bias cancels from the measured turn to first order.
  const SourceSetAnalysis rot =
      analyse_sources(p, SourceSet::parse({"rotation"}, "s"), x.preset, x.half(), so);
  EXPECT_EQ(rot.gyro_rank, 9);
  for (int i = 0; i < kNumCoefficients; ++i) {
    EXPECT_EQ(rot.estimated[static_cast<std::size_t>(i)], i < 3 || i >= 6) << imu_parameter_name(i);
  }
}

TEST(ImuLeastSquares, NoiseFreeRecoveryOfBothTriads) {
  Experiment x;
  const RotationSimResult sim = simulate_rotation_schedule(x.o);
  const ImuProblem p(sim.means, x.o.schedule.site, x.preset);
  const ImuSolveOptions so;
  const SourceSetAnalysis a = analyse_sources(p, SourceSet::all(), x.preset, x.half(), so);
  const ImuSolution s = solve_imu(p, SourceSet::all(), x.preset, a.estimated, so);
  EXPECT_TRUE(s.converged) << s.summary();
  EXPECT_LE(s.iterations, 8) << s.summary();
  expect_recovered(errors(s.z, x.truth), a.estimated);
  // Much tighter than the targets in fact.
  const Eigen::VectorXd e = errors(s.z, x.truth);
  EXPECT_LT(e.head(3).cwiseAbs().maxCoeff(), 1e-3);  // ppm
}

TEST(ImuLeastSquares, NoiseFreeRecoveryFromSamples) {
  // The whole path: raw samples, detection of the dwells (no labels), robust means, transition
  // windows, integration: <= 0.1 ppm, 0.1 arcsec, 1e-5 deg/h, 0.1 ug.
  Experiment x;
  x.o.means_only = false;
  RotationSimResult sim = simulate_rotation_schedule(x.o);
  sim.samples.position.reset();
  const ImuDwellData d = extract_imu_dwells(imu_samples_from_log(std::move(sim.samples), {}));
  ASSERT_EQ(d.size(), 24);
  const ImuProblem p(d, x.o.schedule.site, x.preset);
  const ImuSolveOptions so;
  const SourceSetAnalysis a = analyse_sources(p, SourceSet::all(), x.preset, x.half(), so);
  const ImuSolution s = solve_imu(p, SourceSet::all(), x.preset, a.estimated, so);
  EXPECT_TRUE(s.converged) << s.summary();
  expect_recovered(errors(s.z, x.truth), a.estimated);
}

TEST(ImuLeastSquares, NormOnlyAgreesWithTheNormRecalibration) {
  // Gyro only, the norm: the joint solver is the norm pipeline of calib/least_squares.hpp.
  Experiment x(false);
  RotationSimResult sim = simulate_rotation_schedule(x.o);
  sim.means.has_accel = false;
  sim.means.transitions.clear();
  const ImuProblem p(sim.means, x.o.schedule.site, x.preset);
  const ImuSolveOptions so;
  const SourceSetAnalysis a = analyse_sources(p, SourceSet::only_norm(), x.preset, x.half(), so);
  const ImuSolution s = solve_imu(p, SourceSet::only_norm(), x.preset, a.estimated, so);
  const StaticPositions pos = testing::gyro_positions(sim.means);
  Coefficients g0;
  AccelCoefficients a0;
  split_imu_parameters(x.preset, g0, a0);
  const LeastSquaresResult ref = recalibrate_least_squares(pos, g0);
  for (int i = 0; i < kNumCoefficients; ++i) {
    EXPECT_NEAR(s.gyro[i], ref.coefficients[i], 1e-9 * std::abs(ref.coefficients[i]) + 1e-12)
        << kCoefficientNames[static_cast<std::size_t>(i)];
    EXPECT_NEAR(s.std.gyro_gauge[static_cast<std::size_t>(i)],
                ref.std_coefficients[static_cast<std::size_t>(i)],
                1e-6 * ref.std_coefficients[static_cast<std::size_t>(i)]);
  }
  EXPECT_TRUE(std::isnan(s.std.gyro[Egxy]));  // individual misalignments: not determined
}

TEST(ImuLeastSquares, InformationLadderEachSourceLowersEveryBound) {
  // On one parameter set (the accelerometer's 9, K2 held), each added source lowers every
  // bound, the scale factors' strictly and by far.
  Experiment x;
  const RotationSimResult sim = simulate_rotation_schedule(x.o);
  const ImuProblem p(sim.means, x.o.schedule.site, x.truth);
  ImuSolveOptions so;
  so.estimate_quadratic = false;
  const SourceSet sets[3] = {SourceSet::only_norm(), SourceSet::norm_vertical(), SourceSet::all()};
  std::vector<SourceSetAnalysis> ladder;
  for (const SourceSet& s : sets) ladder.push_back(analyse_sources(p, s, x.truth, x.half(), so));
  auto bound = [](const SourceSetAnalysis& a, int i) {
    const double v = i < kNumCoefficients ? a.bound.gyro[static_cast<std::size_t>(i)]
                                          : a.bound.accel[static_cast<std::size_t>(i - 12)];
    return std::isnan(v) ? std::numeric_limits<double>::infinity() : v;
  };
  for (int rung = 1; rung < 3; ++rung) {
    for (int i = 0; i < kNumImuParameters - 3; ++i) {
      const double before = bound(ladder[static_cast<std::size_t>(rung - 1)], i);
      const double after = bound(ladder[static_cast<std::size_t>(rung)], i);
      EXPECT_LE(after, before * (1 + 1e-9)) << "rung " << rung << " coefficient " << i;
      if (i <= Kgz) {
        EXPECT_LT(after, 0.9 * before) << "rung " << rung << " K " << i;
      }
    }
    for (std::size_t s = 0; s < 3; ++s) {
      EXPECT_LT(ladder[static_cast<std::size_t>(rung)].bound.gyro_sums[s],
                ladder[static_cast<std::size_t>(rung - 1)].bound.gyro_sums[s]);
    }
  }
  // The rotations pin the gyro scale factors to a few ppm where the norm gives ~190.
  for (int i = 0; i < 3; ++i) {
    EXPECT_GT(ladder[0].bound.gyro[static_cast<std::size_t>(i)] / x.truth[i] * 1e6, 100.0);
    EXPECT_LT(ladder[2].bound.gyro[static_cast<std::size_t>(i)] / x.truth[i] * 1e6, 5.0);
  }
  // With K2 free, only the rotations determine it.
  so.estimate_quadratic = true;
  EXPECT_TRUE(std::isnan(analyse_sources(p, sets[1], x.truth, x.half(), so).bound.accel[K2ax]));
  EXPECT_TRUE(std::isfinite(analyse_sources(p, sets[2], x.truth, x.half(), so).bound.accel[K2ax]));
}

TEST(ImuLeastSquares, LadderRungsShareOneParameterSet) {
  // The ladder of fogcal calibrate: every rung on the parameter set the full sources determine
  // (K2 included). Each added source lowers every bound it determines and determines a superset;
  // the full rung is the full analysis' bound; under the norm the accelerometer offsets are not
  // determined (a_0 + K2 g^2 only, gravity at +-g on each axis), nor Eayx Eazx Eazy.
  Experiment x;
  const RotationSimResult sim = simulate_rotation_schedule(x.o);
  const ImuProblem p(sim.means, x.o.schedule.site, x.truth);
  const ImuSolveOptions so;
  const SourceSetAnalysis full = analyse_sources(p, SourceSet::all(), x.truth, x.half(), so);
  const SourceSet sets[3] = {SourceSet::only_norm(), SourceSet::norm_vertical(), SourceSet::all()};
  std::vector<SourceSetAnalysis> rungs;
  for (const SourceSet& s : sets)
    rungs.push_back(ladder_rung(p, s, x.truth, x.half(), full.estimated, so));
  auto bound = [](const SourceSetAnalysis& a, int i) {
    return i < kNumCoefficients ? a.bound.gyro[static_cast<std::size_t>(i)]
                                : a.bound.accel[static_cast<std::size_t>(i - kNumCoefficients)];
  };
  for (int i = 0; i < kNumImuParameters; ++i) {
    EXPECT_NEAR(bound(rungs[2], i), bound(full, i), 1e-6 * bound(full, i)) << i;
  }
  for (int rung = 1; rung < 3; ++rung) {
    const SourceSetAnalysis& lo = rungs[static_cast<std::size_t>(rung - 1)];
    const SourceSetAnalysis& hi = rungs[static_cast<std::size_t>(rung)];
    for (std::size_t i = 0; i < kNumImuParameters; ++i) {
      if (lo.estimated[i]) {
        EXPECT_TRUE(hi.estimated[i]) << "rung " << rung << " z " << i;
      }
    }
    for (int i = 0; i < kNumImuParameters; ++i) {
      const double before = bound(lo, i), after = bound(hi, i);
      if (std::isfinite(before)) {
        EXPECT_LE(after, before * (1 + 1e-6)) << "rung " << rung << " coefficient " << i;
      }
    }
  }
  const SourceSetAnalysis& norm = rungs[0];
  for (int i = axo; i <= azo; ++i) {
    EXPECT_FALSE(norm.estimated[static_cast<std::size_t>(kAccelOffset + i)]) << i;
    // Nor K2: the norm sees a_0 + K2 g^2 only, and neither may stand in for the other.
    EXPECT_FALSE(norm.estimated[static_cast<std::size_t>(kAccelOffset + K2ax + i - axo)]) << i;
    EXPECT_TRUE(std::isfinite(bound(rungs[2], kNumCoefficients + i))) << i;
  }
  for (int i = Kax; i <= Kaz; ++i)
    EXPECT_TRUE(norm.estimated[static_cast<std::size_t>(kAccelOffset + i)]);
  for (int i = Eayx; i <= Eazy; ++i) {
    EXPECT_FALSE(norm.estimated[static_cast<std::size_t>(kAccelOffset + i)]);
    EXPECT_TRUE(rungs[1].estimated[static_cast<std::size_t>(kAccelOffset + i)]);
  }
  // The gyro scale factors: the norm's ~190 ppm against a few ppm with the rotations.
  EXPECT_GT(bound(norm, Kgx) / x.truth[Kgx] * 1e6, 100.0);
  EXPECT_LT(bound(rungs[2], Kgx) / x.truth[Kgx] * 1e6, 5.0);
}

TEST(ImuLeastSquares, MonteCarloStdAttainsTheFullModelBound) {
  FOGCAL_RELEASE_ONLY("a Monte Carlo spread against the bound");
  // Means-mode experiments (exact joint dwell-mean noise, sampled transitions): the spread of
  // the estimates over independent realisations against the Cramér-Rao bound at the truth.
  const int runs = testing::sanitized() ? 12 : 120;
  Experiment x;
  const RotationSimResult clean = simulate_rotation_schedule(x.o);
  const ImuProblem p0(clean.means, x.o.schedule.site, x.truth);
  const ImuSolveOptions so;
  const SourceSetAnalysis a = analyse_sources(p0, SourceSet::all(), x.truth, x.half(), so);
  Eigen::MatrixXd est(kNumImuParameters, runs);
  Experiment noisy(false);
  for (int r = 0; r < runs; ++r) {
    RotationSimOptions o = noisy.o;
    o.seed = 5000 + static_cast<std::uint64_t>(r);
    const RotationSimResult sim = simulate_rotation_schedule(o);
    const ImuProblem p(sim.means, o.schedule.site, noisy.preset);
    est.col(r) = solve_imu(p, SourceSet::all(), noisy.preset, a.estimated, so).z;
  }
  const Eigen::VectorXd mean = est.rowwise().mean();
  const Eigen::VectorXd sd =
      ((est.colwise() - mean).array().square().rowwise().sum() / (runs - 1)).sqrt();
  Eigen::Matrix<double, kNumImuParameters, kNumImuParameters> cov;
  {
    const Eigen::MatrixXd L = imu_weight_factor(p0, SourceSet::all(), x.truth, so);
    Eigen::VectorXd r;
    Eigen::MatrixXd j;
    p0.evaluate(SourceSet::all(), x.truth, r, &j);
    coefficient_spread(L.triangularView<Eigen::Lower>().solve(j), a.estimated, "bound", &cov);
  }
  // Key coefficients: gyro K and misalignments, accelerometer K, biases, misalignments.
  const int key[] = {0, 1, 2, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20};
  const double tol = testing::sanitized() ? 0.6 : 0.2;
  for (int i : key) {
    const double bound = std::sqrt(cov(i, i));
    EXPECT_NEAR(sd[i] / bound, 1.0, tol) << imu_parameter_name(i);
    std::printf("MC means %-10s sd/bound %.3f (%d runs)\n",
                std::string(imu_parameter_name(i)).c_str(), sd[i] / bound, runs);
    EXPECT_LT(std::abs(mean[i] - x.truth[i]), 4.0 * bound / std::sqrt(runs))
        << "bias " << imu_parameter_name(i);
  }
}

TEST(ImuLeastSquares, MonteCarloFromShortSampledLogs) {
  FOGCAL_RELEASE_ONLY("a Monte Carlo spread over 24 sampled logs");
  // The whole path on raw samples (the dwell detector, robust means, transition windows) of 24
  // short logs (24 dwells of 40 s at 50 Hz, independent noise, the same schedule): per group of
  // coefficients, the pooled ratio sqrt(mean(sd^2 / bound^2)) is within 30 % of 1, the bound
  // taken from the noise-free log of the same schedule at the truth.
  const int runs = testing::sanitized() ? 6 : 24;
  Experiment x(false);
  x.o.means_only = false;
  x.o.schedule.dwell_s = 40.0;
  x.o.schedule.rate_hz = 50.0;
  auto cut = [](RotationSimResult sim) {
    sim.samples.position.reset();
    return extract_imu_dwells(imu_samples_from_log(std::move(sim.samples), {}));
  };
  RotationSimOptions clean_o = x.o;
  clean_o.gyro_noise = GyroNoiseOptions::none();
  clean_o.accel_noise = AccelNoiseOptions::none();
  const ImuDwellData clean = cut(simulate_rotation_schedule(clean_o));
  ASSERT_EQ(clean.size(), 24);
  const ImuProblem p0(clean, x.o.schedule.site, x.truth);
  const ImuSolveOptions so;
  // Bound with the noisy options' noise model (the clean log only fixes the geometry).
  ImuSolveOptions bound_o = so;
  bound_o.lm.noise = x.o.gyro_noise;
  bound_o.accel_noise = x.o.accel_noise;
  const SourceSetAnalysis a = analyse_sources(p0, SourceSet::all(), x.truth, x.half(), bound_o);
  ImuSolveOptions fit_o = bound_o;
  Eigen::MatrixXd est(kNumImuParameters, runs);
  for (int r = 0; r < runs; ++r) {
    RotationSimOptions o = x.o;
    o.seed = 9000 + static_cast<std::uint64_t>(r);
    const ImuProblem p(cut(simulate_rotation_schedule(o)), o.schedule.site, x.preset);
    est.col(r) = solve_imu(p, SourceSet::all(), x.preset, a.estimated, fit_o).z;
  }
  const Eigen::VectorXd mean = est.rowwise().mean();
  const Eigen::VectorXd var = (est.colwise() - mean).array().square().rowwise().sum() / (runs - 1);
  Eigen::Matrix<double, kNumImuParameters, kNumImuParameters> cov;
  {
    const Eigen::MatrixXd L = imu_weight_factor(p0, SourceSet::all(), x.truth, bound_o);
    Eigen::VectorXd r;
    Eigen::MatrixXd j;
    p0.evaluate(SourceSet::all(), x.truth, r, &j);
    coefficient_spread(L.triangularView<Eigen::Lower>().solve(j), a.estimated, "bound", &cov);
  }
  struct Group {
    const char* name;
    std::vector<int> z;
  };
  const Group groups[] = {{"gyro K", {0, 1, 2}},
                          {"gyro bias", {3, 4, 5}},
                          {"gyro misalignments", {6, 7, 8, 9, 10, 11}},
                          {"accel K", {12, 13, 14}},
                          {"accel bias", {15, 16, 17}},
                          {"accel misalignments", {18, 19, 20}}};
  const double tol = testing::sanitized() ? 0.8 : 0.3;
  for (const Group& g : groups) {
    double ratio2 = 0.0;
    for (int i : g.z) ratio2 += var[i] / cov(i, i);
    const double pooled = std::sqrt(ratio2 / static_cast<double>(g.z.size()));
    EXPECT_NEAR(pooled, 1.0, tol) << g.name;
    std::printf("MC short logs %-20s sd/bound %.3f (%d runs)\n", g.name, pooled, runs);
  }
}

}  // namespace
}  // namespace fogcal::calib
