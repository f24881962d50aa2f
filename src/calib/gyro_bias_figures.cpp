#include "fogcal/calib/gyro_bias_figures.hpp"

#include <cmath>
#include <vector>

#include <Eigen/Cholesky>

#include "fogcal/core/error.hpp"
#include "fogcal/core/numbers.hpp"
#include "fogcal/noise/dwell_covariance.hpp"

namespace fogcal::calib {

GyroBiasFigures gyro_bias_figures(const ImuProblem& p, const SourceSet& s,
                                  const ImuParameters& start, const ImuSolution& sol,
                                  const ImuParameterFlags& estimated, const ImuSolveOptions& o,
                                  double horizon_h) {
  require_in_range("horizon_h", horizon_h, 1e-3, 1e5);
  GyroBiasFigures f;
  f.horizon_h = horizon_h;
  f.band = o.lm.noise.flicker;
  std::vector<int> free;
  for (int i = 0; i < kNumImuParameters; ++i) {
    if (estimated[static_cast<std::size_t>(i)]) free.push_back(i);
  }
  // The fit's gain A = (J_w^T J_w)^-1 J_w^T L^-1 over the estimated parameters.
  Eigen::VectorXd r;
  Eigen::MatrixXd J;
  p.evaluate(s, sol.z, r, &J);
  Eigen::MatrixXd jf(J.rows(), static_cast<Eigen::Index>(free.size()));
  for (std::size_t c = 0; c < free.size(); ++c)
    jf.col(static_cast<Eigen::Index>(c)) = J.col(free[c]);
  const Eigen::MatrixXd L = imu_weight_factor(p, s, start, o);
  const auto lower = L.triangularView<Eigen::Lower>();
  const Eigen::MatrixXd jw = lower.solve(jf);
  const Eigen::MatrixXd info = jw.transpose() * jw;
  // A^T = L^-T J_w (J_w^T J_w)^-1.
  const Eigen::MatrixXd gain_t = L.transpose().triangularView<Eigen::Upper>().solve(
      jw * info.ldlt().solve(Eigen::MatrixXd::Identity(info.rows(), info.cols())));
  const Eigen::MatrixXd c_avg =
      p.residual_covariance(s, sol.z, o.lm.noise, o.accel_noise, /*gyro_about_average=*/true);
  const Eigen::MatrixXd cov = gain_t.transpose() * c_avg * gain_t;

  const ImuDwellData& d = p.data();
  std::vector<noise::Interval> intervals;
  std::vector<double> weights;
  double total = 0.0, first = INFINITY, end = 0.0;
  for (const ImuDwell& w : d.dwells) {
    intervals.push_back({w.start_s, w.dwell_s});
    weights.push_back(w.dwell_s);
    total += w.dwell_s;
    first = std::min(first, w.start_s);
    end = std::max(end, w.start_s + w.dwell_s);
  }
  for (double& w : weights) w /= total;
  f.experiment_h = (end - first) / 3600.0;
  for (int a = 0; a < 3; ++a) {
    const int z = 3 + a;  // wxo, wyo, wzo in z (imu_parameter_name)
    const auto u = static_cast<std::size_t>(a);
    f.vs_constant_dph[u] = std::sqrt(sol.covariance(z, z));
    f.vs_experiment_dph[u] = kNaN;
    for (std::size_t c = 0; c < free.size(); ++c) {
      if (free[c] == z) {
        const auto k = static_cast<Eigen::Index>(c);
        f.vs_experiment_dph[u] = std::sqrt(std::max(0.0, cov(k, k)));
      }
    }
    f.wander_dph[u] = std::sqrt(noise::bias_wander_variance(
        o.lm.noise.axes[u], intervals, weights, 3600.0 * horizon_h, o.lm.noise.flicker));
  }
  return f;
}

}  // namespace fogcal::calib
