#include "fogcal/calib/gyro_bias_figures.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Cholesky>

#include "fogcal/core/error.hpp"
#include "fogcal/core/numbers.hpp"

namespace fogcal::calib {

Eigen::MatrixXd gls_sandwich(const Eigen::MatrixXd& L, const Eigen::MatrixXd& jacobian,
                             const Eigen::MatrixXd& c) {
  const auto lower = L.triangularView<Eigen::Lower>();
  const Eigen::MatrixXd jw = lower.solve(jacobian);
  const Eigen::MatrixXd info = jw.transpose() * jw;
  // A^T = L^-T J_w (J_w^T J_w)^-1.
  const Eigen::MatrixXd gain_t = L.transpose().triangularView<Eigen::Upper>().solve(
      jw * info.ldlt().solve(Eigen::MatrixXd::Identity(info.rows(), info.cols())));
  return gain_t.transpose() * c * gain_t;
}

GyroBiasFigures gyro_bias_schedule_figures(const std::vector<noise::Interval>& dwells,
                                           const GyroNoiseOptions& noise, double horizon_h) {
  require_in_range("horizon_h", horizon_h, 1e-3, 1e5);
  GyroBiasFigures f;
  f.horizon_h = horizon_h;
  f.band = noise.flicker;
  std::vector<double> weights;
  double total = 0.0, first = INFINITY, end = 0.0;
  for (const noise::Interval& w : dwells) {
    weights.push_back(w.duration_s);
    total += w.duration_s;
    first = std::min(first, w.start_s);
    end = std::max(end, w.start_s + w.duration_s);
  }
  for (double& w : weights) w /= total;
  f.experiment_h = (end - first) / 3600.0;
  for (std::size_t a = 0; a < 3; ++a) {
    f.vs_constant_dph[a] = f.vs_experiment_dph[a] = kNaN;
    f.wander_dph[a] = std::sqrt(noise::bias_wander_variance(noise.axes[a], dwells, weights,
                                                            3600.0 * horizon_h, noise.flicker));
  }
  return f;
}

GyroBiasFigures gyro_bias_figures_at(const ImuProblem& p, const SourceSet& s,
                                     const ImuParameters& z, const ImuParameters& weights_at,
                                     const ImuParameterFlags& estimated,
                                     const std::array<double, 3>& vs_constant_dph,
                                     const ImuSolveOptions& o, double horizon_h) {
  std::vector<noise::Interval> intervals;
  for (const ImuDwell& w : p.data().dwells) intervals.push_back({w.start_s, w.dwell_s});
  GyroBiasFigures f = gyro_bias_schedule_figures(intervals, o.lm.noise, horizon_h);
  f.vs_constant_dph = vs_constant_dph;
  std::vector<int> free;
  for (int i = 0; i < kNumImuParameters; ++i) {
    if (estimated[static_cast<std::size_t>(i)]) free.push_back(i);
  }
  // The fit's gain over the estimated parameters, its weights at `weights_at`.
  Eigen::VectorXd r;
  Eigen::MatrixXd J;
  p.evaluate(s, z, r, &J);
  Eigen::MatrixXd jf(J.rows(), static_cast<Eigen::Index>(free.size()));
  for (std::size_t c = 0; c < free.size(); ++c)
    jf.col(static_cast<Eigen::Index>(c)) = J.col(free[c]);
  const Eigen::MatrixXd cov = gls_sandwich(
      imu_weight_factor(p, s, weights_at, o), jf,
      p.residual_covariance(s, z, o.lm.noise, o.accel_noise, /*gyro_about_average=*/true));
  for (int a = 0; a < 3; ++a) {
    const int zi = 3 + a;  // wxo, wyo, wzo in z (imu_parameter_name)
    for (std::size_t c = 0; c < free.size(); ++c) {
      if (free[c] == zi) {
        const auto k = static_cast<Eigen::Index>(c);
        f.vs_experiment_dph[static_cast<std::size_t>(a)] = std::sqrt(std::max(0.0, cov(k, k)));
      }
    }
  }
  return f;
}

GyroBiasFigures gyro_bias_figures(const ImuProblem& p, const SourceSet& s,
                                  const ImuParameters& start, const ImuSolution& sol,
                                  const ImuParameterFlags& estimated, const ImuSolveOptions& o,
                                  double horizon_h) {
  std::array<double, 3> constant{};
  for (int a = 0; a < 3; ++a)
    constant[static_cast<std::size_t>(a)] = std::sqrt(sol.covariance(3 + a, 3 + a));
  return gyro_bias_figures_at(p, s, sol.z, start, estimated, constant, o, horizon_h);
}

nlohmann::ordered_json gyro_bias_json(const GyroBiasFigures& b) {
  auto triple = [](const std::array<double, 3>& v) {
    nlohmann::ordered_json j = nlohmann::ordered_json::object();
    const char* names[] = {"wxo", "wyo", "wzo"};
    for (std::size_t a = 0; a < 3; ++a) {
      j[names[a]] =
          std::isfinite(v[a]) ? nlohmann::ordered_json(v[a]) : nlohmann::ordered_json(nullptr);
    }
    return j;
  };
  return {{"vs_experiment_average_dph", triple(b.vs_experiment_dph)},
          {"wander_dph", triple(b.wander_dph)},
          {"vs_constant_dph", triple(b.vs_constant_dph)},
          {"horizon_h", b.horizon_h},
          {"experiment_h", b.experiment_h},
          {"flicker_band_s", {b.band.tau_min_s, b.band.tau_max_s}},
          {"note",
           "1 sigma, deg/h. vs_experiment_average: the estimate's error relative to the bias "
           "averaged over the dwells (what the calibration achieved); wander: the bias averaged "
           "over the horizon_h hours after the last dwell against that average (the noise "
           "model); vs_constant: the table's std, the error against one constant bias for ever, "
           "which under flicker depends on the band's longest correlation time"}};
}

}  // namespace fogcal::calib
