/// @file
/// Generalised least squares over the joint problem of calib/imu_problem.hpp: which parameters
/// the chosen sources determine, one Levenberg-Marquardt over them (Ceres, the Jacobian of
/// ImuProblem), the covariance, and the Cramér-Rao bound of any source set on the same data.
///
/// What the data determine [choice]. Some directions of z are invisible to some sources: a
/// rotation of the gyro triad to the norm (the 3 antisymmetric a_ij, calib/gauge.hpp), the
/// accelerometer misalignments to the gravity norm when gravity only ever lies along body axes
/// (the cube schedule: to first order they move |f| by f_x f_y / |f| = 0), the quadratic terms
/// when gravity only ever has the size g on an axis (then K2 g^2 is one more bias). Exact or
/// not, what matters is whether the data say more than the prior does: the whitened Jacobian
/// L^-1 dr/dz with each column scaled by its prior half-width (ImuPrior) measures, per prior-
/// sized change, how many noise standard deviations the residuals move. Parameters are taken in
/// the order K, w0, Egij+Egji (gyro), K, a_0, E (accelerometer), Egij-Egji, K2, each kept when
/// its column, orthogonalised against those already kept, has a norm of at least
/// `determination_threshold` (default 1: its bound, given the others, is below its prior);
/// the others are held at the preset. The "rank" of a source set is the number of parameters
/// this selection keeps (of all 24, the gyro's 12, the accelerometer's 12): the same
/// decomposition decides what is estimated and what the rank says.
///
/// Weights: the residual covariance of ImuProblem at the starting point (`gls`), its diagonal,
/// or none; the covariance of the estimate is (J^T C^-1 J)^-1 over the estimated parameters,
/// the bound the same at any point.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "fogcal/calib/imu_problem.hpp"
#include "fogcal/calib/least_squares.hpp"
#include "fogcal/calib/prior.hpp"
#include "fogcal/sim/accel_noise.hpp"

namespace fogcal::calib {

/// Half-widths of what is known before the data: the gyro's Prior (calib/prior.hpp) and the
/// accelerometer's. Used to judge what the data determine (see the file comment).
struct ImuPrior {
  Prior gyro;
  double accel_scale_factor_ppm = 1000.0;
  double accel_bias_ug = 1000.0;
  double accel_misalignment_arcsec = 120.0;
  double accel_quadratic_ug_per_g2 = 100.0;  ///< K2 in ug per g^2
  void validate() const;                     ///< OptionError naming the field
  /// Per parameter of z, in z's units, around the preset (the scale factors relative to it).
  ImuParameters half_widths(const Coefficients& gyro_preset,
                            const AccelCoefficients& accel_preset) const;
};

struct ImuSolveOptions {
  /// Iterations, tolerances, weighting and the gyro noise model (calib/least_squares.hpp).
  LeastSquaresOptions lm;
  AccelNoiseOptions accel_noise;
  ImuPrior prior;
  double determination_threshold = 1.0;
  bool estimate_quadratic = true;  ///< the K2 terms, when the data determine them
  void validate() const;           ///< OptionError naming the field
};

/// Standard deviations per canonical coefficient from a covariance of z (NaN where a
/// coefficient depends on a held parameter: not determined; the gauge-fixed value in `*_gauge`).
struct CoefficientSpread {
  std::array<double, kNumCoefficients> gyro{};
  std::array<double, kNumAccelCoefficients> accel{};
  std::array<double, 3> gyro_sums{};  ///< Egxy+Egyx, Egxz+Egzx, Egyz+Egzy
  /// Gyro misalignments with the antisymmetric parts held (std of the sum / 2), as the
  /// norm-only recalibration reports them; equal to `gyro` where those are estimated.
  std::array<double, kNumCoefficients> gyro_gauge{};
};

/// What a source set determines on the data and its bound at a point.
struct SourceSetAnalysis {
  SourceSet sources;
  int residuals = 0;
  ImuParameterFlags estimated{};                        ///< kept by the selection
  std::array<double, kNumImuParameters> information{};  ///< column norm when taken in order
  Eigen::VectorXd singular_values;  ///< of the scaled whitened Jacobian, descending
  int rank = 0, gyro_rank = 0, accel_rank = 0;
  CoefficientSpread bound;  ///< Cramér-Rao bound at the point (NaN: not determined)
  /// Names of the held parameters of z.
  std::vector<std::string> held() const;
};

/// The selection and the bound of `s` at z (weights evaluated at z).
SourceSetAnalysis analyse_sources(const ImuProblem& problem, const SourceSet& s,
                                  const ImuParameters& z, const ImuParameters& half_widths,
                                  const ImuSolveOptions& options);

struct ImuSolution {
  ImuParameters z;
  Coefficients gyro;
  AccelCoefficients accel;
  Eigen::Matrix<double, kNumImuParameters, kNumImuParameters> covariance;  ///< of z (held: 0)
  CoefficientSpread std;
  Eigen::VectorXd residuals;  ///< at the solution, unwhitened
  Eigen::VectorXd whitened;   ///< L^-1 residuals
  double initial_cost = 0.0;  ///< (1/2) r^T C^-1 r at the start
  double final_cost = 0.0;
  double reduced_chi2 = 0.0;  ///< 2 final_cost / (residuals - estimated)
  int iterations = 0;
  std::int64_t evaluations = 0;
  bool converged = false;
  std::string termination;
  std::string summary() const;
};

/// One Levenberg-Marquardt from `start` over the parameters flagged in `estimated` (the
/// others held). `iteration` is called after each LM iteration with its number.
ImuSolution solve_imu(const ImuProblem& problem, const SourceSet& s, const ImuParameters& start,
                      const ImuParameterFlags& estimated, const ImuSolveOptions& options,
                      const std::function<void(int)>& iteration = {});

/// Standard deviations of the canonical coefficients for a whitened Jacobian (rows x 24) and
/// the estimated parameters (InputError naming `what` when the information is singular).
CoefficientSpread coefficient_spread(
    const Eigen::MatrixXd& whitened_jacobian, const ImuParameterFlags& estimated,
    std::string_view what,
    Eigen::Matrix<double, kNumImuParameters, kNumImuParameters>* covariance = nullptr);

/// Standard deviations of the canonical coefficients from a covariance of z (held parameters:
/// zero rows and columns; `estimated` says which are not held).
CoefficientSpread spread_from_covariance(
    const Eigen::Matrix<double, kNumImuParameters, kNumImuParameters>& covariance,
    const ImuParameterFlags& estimated);

/// One rung of the information ladder: the Cramér-Rao bound of source set `s` for the parameter
/// set `parameters`, the same for every rung, so that rungs differ in information, not in model.
/// Of the set, the rung estimates what its sources determine (the greedy selection above); the
/// rest is held. A parameter whose variance then comes out below the reference's (the richest
/// sources the data allow, the whole set free) owes it to a held one (a_0 with K2 held under
/// the norm) and is not determined either; it is held in turn until none is left. Not
/// determined: NaN in `bound`, false in `estimated`. The ranks are those of analyse_sources.
SourceSetAnalysis ladder_rung(const ImuProblem& problem, const SourceSet& s, const ImuParameters& z,
                              const ImuParameters& half_widths, const ImuParameterFlags& parameters,
                              const ImuSolveOptions& options);

/// The lower Cholesky factor of the weights of `s` at z (calib/least_squares.hpp Weighting).
Eigen::MatrixXd imu_weight_factor(const ImuProblem& problem, const SourceSet& s,
                                  const ImuParameters& z, const ImuSolveOptions& options);

}  // namespace fogcal::calib
