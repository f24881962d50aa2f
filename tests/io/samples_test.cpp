#include <random>

#include <fmt/format.h>

#include <gtest/gtest.h>

#include "fogcal/core/error.hpp"
#include "fogcal/io/imu_samples.hpp"
#include "fogcal/io/samples_csv.hpp"
#include "fogcal/io/static_data.hpp"
#include "fogcal/io/static_segments.hpp"
#include "fogcal/model/indicator.hpp"
#include "fogcal/sim/static_simulator.hpp"
#include "io_test_util.hpp"

namespace fogcal {
namespace {

using testing::write_scratch;

TEST(SamplesCsv, RoundTrip) {
  StaticSimOptions o;
  o.samples = true;
  o.dwell_s = 2.0;
  o.rate_hz = 10.0;
  const StaticSimResult r = simulate_static(o);
  const auto path = testing::scratch_dir("io") / "samples.csv";
  write_samples_csv(path, *r.samples, true);
  const SampleLog back = read_samples_csv(path);
  ASSERT_EQ(back.size(), r.samples->size());
  EXPECT_LT((back.N - r.samples->N).cwiseAbs().maxCoeff(), 1e-7);
  EXPECT_EQ(*back.position, *r.samples->position);
}

TEST(SamplesCsv, BadInputs) {
  EXPECT_THROW(read_samples_csv(write_scratch("s1.csv", "t,Ngx,Ngy\n1,2,3\n")), InputError);
  try {
    read_samples_csv(write_scratch("s2.csv", "t,Ngx,Ngy,Ngz\n0.1,1,2,3\n0.1,1,2,3\n"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("s2.csv:3"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_samples_csv(write_scratch("s3.csv", "t,Ngx,Ngy,Ngz,ax\n0.1,1,2,3,4\n")),
               InputError);
  EXPECT_THROW(read_samples_csv(write_scratch("s4.csv", "t,Ngx,Ngy,Ngz\n0.1,1,inf,3\n0.2,1,2,3\n")),
               InputError);
}

TEST(RobustMean, IgnoresSpikesAndHandlesQuantisedData) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> n01(0.0, 1.0);
  Eigen::Matrix<double, Eigen::Dynamic, 3> X(1000, 3);
  for (int i = 0; i < 1000; ++i) X.row(i) << 10 + n01(rng), -3 + n01(rng), 7 + n01(rng);
  X(100, 0) = 1e6;
  X(500, 2) = -1e6;
  const Eigen::Vector3d m = robust_mean(X, 0, 1000, 5.0);
  EXPECT_NEAR(m[0], 10.0, 0.15);
  EXPECT_NEAR(m[2], 7.0, 0.15);
  // Integer counts: 30 % of 3s among 2s, MAD = 0.
  Eigen::Matrix<double, Eigen::Dynamic, 3> Q(1000, 3);
  for (int i = 0; i < 1000; ++i) Q.row(i) << (i % 10 < 3 ? 3.0 : 2.0), 0.0, 1.0;
  EXPECT_NEAR(robust_mean(Q, 0, 1000, 5.0)[0], 2.3, 1e-12);
}

// A synthetic unlabelled log: 12 positions of 60 s with rotations between them and spikes.
TEST(StaticDetector, FindsKnownSegmentsDespiteSpikes) {
  StaticSimOptions o;
  o.attitudes = std::vector<Attitude>();
  o.samples = true;
  o.dwell_s = 60.0;
  o.rate_hz = 50.0;
  o.transition_s = 5.0;
  o.noise.spike_probability = 2e-3;
  o.noise.spike_dph = 5000.0;
  o.attitudes = {{0, 0, 0},   {0, 0, 90},   {180, 0, 0}, {180, 0, 90}, {0, 90, 0}, {0, 90, 90},
                 {0, -90, 0}, {0, -90, 90}, {-90, 0, 0}, {-90, 0, 90}, {90, 0, 0}, {90, 0, 90}};
  StaticSimResult r = simulate_static(o);
  SampleLog unlabelled = *r.samples;
  unlabelled.position.reset();
  const StaticSegmentOptions seg;
  const auto segs = detect_static_segments(unlabelled.N, 1.0 / o.rate_hz, seg);
  ASSERT_EQ(segs.size(), 12u);
  const std::size_t per_pos = 3000, per_move = 250;
  for (std::size_t k = 0; k < 12; ++k) {
    const std::size_t begin = k * (per_pos + per_move);
    EXPECT_GE(segs[k].begin, begin);
    EXPECT_LE(segs[k].end, begin + per_pos);
    EXPECT_GT(segs[k].end - segs[k].begin, per_pos - 4 * 50);  // trimmed by ~1 window each side
  }
  const StaticPositions p = positions_from_samples(unlabelled, seg);
  ASSERT_EQ(p.size(), 12);
  // Spikes do not bias the means: residuals at the truth stay at the noise level.
  EXPECT_LT(norm_residuals(o.truth.data(), p.N).cwiseAbs().maxCoeff(), 0.05);
  // Labelled and unlabelled paths agree closely.
  EXPECT_LT((p.N - r.positions.N).cwiseAbs().maxCoeff() / 645.0, 0.02);
}

TEST(StaticData, SamplesCsvBecomesPositions) {
  StaticSimOptions o;
  o.samples = true;
  o.dwell_s = 20.0;
  o.rate_hz = 20.0;
  const StaticSimResult r = simulate_static(o);
  const auto path = testing::scratch_dir("io") / "labelled.csv";
  write_samples_csv(path, *r.samples, true);
  const StaticPositions p = load_static_data(path).positions;
  EXPECT_EQ(p.size(), 24);
  EXPECT_EQ(p.labels[3], "P04");
  EXPECT_NEAR(p.dwell_s[0], 20.0, 1e-6);
}

TEST(StaticData, IncrementsAfterAGapAreOverTheNominalInterval) {
  // 9 positions of 20 s at 10 Hz, each gyro row the increment over one interval of a noisy rate
  // (uniform +-250 counts/s: the robust mean keeps every row); 1 row missing in P05 (a 0.2 s
  // step, below --max-gap: not split). The row after the gap still holds one interval's
  // increment: each mean is the mean of the rates, as load_imu_samples reads them too.
  SampleLog log;
  log.position.emplace();
  const double dt = 0.1;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> noise(-250.0, 250.0);
  std::vector<Eigen::RowVector3d> rates;
  std::vector<Eigen::Vector3d> mean(9, Eigen::Vector3d::Zero());
  std::vector<int> count(9, 0);
  for (int k = 0; k < 9; ++k) {
    for (int i = 0; i < 200; ++i) {
      const Eigen::RowVector3d r(1000.0 + 10.0 * k + noise(rng), 20.0, 30.0);
      if (k == 4 && i == 100) continue;
      log.t_s.push_back((k * 200 + i) * dt);
      rates.push_back(r);
      mean[static_cast<std::size_t>(k)] += r.transpose();
      ++count[static_cast<std::size_t>(k)];
      log.position->push_back(fmt::format("P{:02d}", k + 1));
    }
  }
  log.N.resize(static_cast<Eigen::Index>(rates.size()), 3);
  for (std::size_t r = 0; r < rates.size(); ++r)
    log.N.row(static_cast<Eigen::Index>(r)) = dt * rates[r];
  const auto path = testing::scratch_dir("io") / "increments_gap.csv";
  write_samples_csv(path, log, true);
  StaticDataOptions o;
  o.increments = true;
  const StaticPositions p = load_static_data(path, o).positions;
  ASSERT_EQ(p.size(), 9);
  for (std::size_t k = 0; k < 9; ++k) {
    const double want = mean[k][0] / count[k];
    EXPECT_NEAR(p.N(static_cast<Eigen::Index>(k), 0), want, 1e-3) << p.labels[k];
  }
  ImuSamplesOptions io;
  io.increments = true;
  const ImuSamples s = load_imu_samples(path, io);
  EXPECT_NEAR(s.gyro(4 * 200 + 100, 0), rates[4 * 200 + 100][0], 1e-3);
}

}  // namespace
}  // namespace fogcal
