/// @file
/// Levenberg-Marquardt recalibration (Ceres, automatic differentiation) on the norm residuals
///
///   r_k = |w_hat_k| - w_ie                                           (model/indicator.hpp)
///
/// - the same templated expression the swarms minimise through sigma / rms - as generalised
/// least squares: the residuals are whitened by the Cholesky factor L of their covariance C
/// (calib/residual_noise.hpp, the gyro noise model at the preset, correlated between dwells by
/// the flicker bias instability), so the cost is (1/2) r^T C^-1 r. The gauge is fixed
/// (calib/gauge.hpp): the 9 observable combinations q = (K, w0, Egij + Egji) are estimated, the
/// antisymmetric parts Egij - Egji are held at the preset. The covariance is (J^T C^-1 J)^-1 at
/// the solution (known noise model, not rescaled; `reduced_chi2` tells how well the model fits
/// the scatter: about 1 when it does).
#pragma once

#include <string>

#include <Eigen/Core>

#include "fogcal/calib/gauge.hpp"
#include "fogcal/core/enum_names.hpp"
#include "fogcal/model/coefficients.hpp"
#include "fogcal/model/static_positions.hpp"
#include "fogcal/sim/gyro_noise.hpp"

namespace fogcal::calib {

/// How the residuals are weighted: `gls` the full covariance (default), `diagonal` the
/// per-position variances only (independent positions), `unit` no weights.
enum class Weighting { gls, diagonal, unit };
inline constexpr EnumTable<Weighting, 3> kWeightingNames{
    {{Weighting::gls, "gls"}, {Weighting::diagonal, "diagonal"}, {Weighting::unit, "unit"}}};

struct LeastSquaresOptions {
  int max_iterations = 50;
  double function_tolerance = 1e-14;   ///< Ceres: relative cost change
  double parameter_tolerance = 1e-14;  ///< Ceres: relative step
  double gradient_tolerance = 1e-20;   ///< Ceres: max-norm of the gradient
  Weighting weighting = Weighting::gls;
  GyroNoiseOptions noise;           ///< for the weights and the covariance
  bool check_observability = true;  ///< refuse undetermined data (InputError)
  void validate() const;            ///< OptionError naming the field
};

struct LeastSquaresResult {
  Coefficients coefficients;  ///< estimate (antisymmetric parts = preset)
  ObservableVector observable;
  /// Covariance of q (9 x 9), (J^T C^-1 J)^-1 at the solution, in q's units.
  Eigen::Matrix<double, kNumObservable, kNumObservable> covariance;
  ObservableVector std_observable;
  std::array<double, kNumCoefficients> std_coefficients{};  ///< gauge-fixed, see cramer_rao.hpp
  double initial_cost = 0.0;                                ///< (1/2) r^T C^-1 r at the preset
  double final_cost = 0.0;
  double reduced_chi2 = 0.0;     ///< 2 final_cost / (M - 9)
  int iterations = 0;            ///< successful LM steps
  std::int64_t evaluations = 0;  ///< residual + Jacobian evaluations
  bool converged = false;
  bool correlated = true;   ///< the weights used the correlation between dwells
  std::string termination;  ///< Ceres' termination message
  std::string summary() const;
};

/// Recalibrates from `preset` (starting point and held gauge). InputError for data that cannot
/// determine q (StaticPositions::check_determinable and calib/observability.hpp).
LeastSquaresResult recalibrate_least_squares(const StaticPositions& data,
                                             const Coefficients& preset,
                                             const LeastSquaresOptions& options = {});

}  // namespace fogcal::calib
