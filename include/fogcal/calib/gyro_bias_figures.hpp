/// @file
/// The gyro-bias figures a user can act on (docs/calibration.md §11 "Gyro bias: three
/// figures"). A calibrated bias is compared with three different things, and each answers a
/// different question:
///
/// * **against a constant bias** — the std of the coefficient table, (J^T C^-1 J)^-1: the error
///   if the bias were one constant for ever. Under flicker noise (1/f, no variance of its own)
///   this figure depends on the band the model gives the flicker (FlickerBand::tau_max_s, 1e6 s
///   by default): it mixes the calibration's error with the bias' own wander.
/// * **against the experiment's average** — what the calibration achieved: the error of the
///   estimate relative to the bias averaged over the dwells (weighted by their lengths). A
///   constant error of every dwell mean moves the estimated bias by itself and nothing else
///   (the estimate is linear in the data and the bias' column is the constant's), so with
///   A = (J_w^T J_w)^-1 J_w^T L^-1 the fit's gain and C_avg the residual covariance with the
///   gyro's dwell-mean noise taken about its average (ImuProblem::residual_covariance), the
///   covariance is A C_avg A^T: a sandwich, because the weights stay those of the fit.
/// * **the wander after it** — the bias averaged over the `horizon_h` hours after the last
///   dwell, against the experiment's average: noise::bias_wander_variance of the noise model
///   (the constant part of the bias error a navigation over that horizon sees).
///
/// All three are 1 sigma, deg/h, per axis (wxo, wyo, wzo).
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "fogcal/calib/imu_least_squares.hpp"
#include "fogcal/calib/imu_problem.hpp"
#include "fogcal/noise/dwell_covariance.hpp"
#include "fogcal/noise/flicker.hpp"
#include "fogcal/sim/gyro_noise.hpp"

namespace fogcal::calib {

struct GyroBiasFigures {
  std::array<double, 3> vs_constant_dph{};    ///< the table's std
  std::array<double, 3> vs_experiment_dph{};  ///< relative to the bias averaged over the dwells
  std::array<double, 3> wander_dph{};         ///< mean over the horizon - that average
  double horizon_h = 24.0;
  double experiment_h = 0.0;  ///< first dwell's start to the last dwell's end
  noise::FlickerBand band;    ///< the flicker band of the noise model
};

/// The figures of a solution of `s` (weights evaluated at `start`, as solve_imu does) over the
/// parameters flagged in `estimated`, which must include the gyro biases.
GyroBiasFigures gyro_bias_figures(const ImuProblem& problem, const SourceSet& s,
                                  const ImuParameters& start, const ImuSolution& solution,
                                  const ImuParameterFlags& estimated,
                                  const ImuSolveOptions& options, double horizon_h);

/// The same at a point z without a solution (the planner: z the truth of a noise-free schedule,
/// weights at `weights_at`); `vs_constant_dph` is taken as given (the bound's bias std).
GyroBiasFigures gyro_bias_figures_at(const ImuProblem& problem, const SourceSet& s,
                                     const ImuParameters& z, const ImuParameters& weights_at,
                                     const ImuParameterFlags& estimated,
                                     const std::array<double, 3>& vs_constant_dph,
                                     const ImuSolveOptions& options, double horizon_h);

/// The covariance of a generalised least-squares estimate whose weights are (L L^T)^-1 when
/// the data have covariance `c`: A c A^T, A = (J_w^T J_w)^-1 J_w^T L^-1, J_w = L^-1 J
/// (columns x columns of `jacobian`). With c the weights' own covariance it is (J_w^T J_w)^-1.
Eigen::MatrixXd gls_sandwich(const Eigen::MatrixXd& weight_factor, const Eigen::MatrixXd& jacobian,
                             const Eigen::MatrixXd& c);

/// The horizon, the band, the experiment's span and the wander per axis (the figures that do
/// not depend on the estimator) for a schedule of `dwells` (weights proportional to their
/// lengths) under `noise`; vs_experiment and vs_constant are left to the caller.
GyroBiasFigures gyro_bias_schedule_figures(const std::vector<noise::Interval>& dwells,
                                           const GyroNoiseOptions& noise, double horizon_h);

/// The figures as JSON (`gyro_bias` of calibrate and plan): per axis vs_experiment_average_dph,
/// wander_dph, vs_constant_dph; horizon_h, experiment_h, flicker_band_s and a note.
nlohmann::ordered_json gyro_bias_json(const GyroBiasFigures& figures);

}  // namespace fogcal::calib
