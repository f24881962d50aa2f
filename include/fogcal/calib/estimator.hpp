/// @file
/// Every recalibration method behind one registry: the swarms and the pagmo2 peers (through
/// the three-phase identification of calib/three_phase.hpp), Levenberg-Marquardt (generalised
/// least squares, calib/least_squares.hpp) and the conventional turntable calibration
/// (calib/turntable.hpp, which needs the attitudes). The facade (calib/recalibration.hpp), the
/// Monte Carlo study and the CLI's choices and help texts all come from here: adding a method
/// touches this registry (and, for an optimiser, the optimiser registry) and nothing else.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fogcal/calib/least_squares.hpp"
#include "fogcal/calib/monte_carlo.hpp"
#include "fogcal/calib/three_phase.hpp"
#include "fogcal/calib/turntable.hpp"
#include "fogcal/model/coefficients.hpp"
#include "fogcal/model/static_positions.hpp"

namespace fogcal::calib {

/// The settings every method draws from (each uses its part).
struct EstimatorSettings {
  ThreePhaseOptions three_phase;  ///< swarms and peers (`method` and `seed` set per run)
  LeastSquaresOptions lm;
  TurntableOptions turntable;
};

/// The settings for real recalibration and for a user's study [choice]: the swarms on the rms
/// indicator (sigma is ill-posed, algorithms.md §2) inside the stated prior's box; the default
/// EstimatorSettings{} keep the paper's (sigma, Table 1 box) for the reproduction.
EstimatorSettings recalibration_settings();

/// What one run of a method returns.
struct EstimatorOutput {
  Coefficients coefficients;
  /// Standard deviation per coefficient when the method gives one (LM: the gauge-fixed
  /// covariance; turntable: from its residual scatter); NaN otherwise.
  std::array<double, kNumCoefficients> std_coefficients{};
  double objective = 0.0;  ///< indicator (swarms), chi^2 (lm), residual rms (turntable)
  std::int64_t evaluations = 0;
  int iterations = 0;  ///< cycles or LM steps
  bool converged = true;
  std::string termination;  ///< one line: how the method stopped
  /// Swarms: the box half-widths and the coefficients held by the box.
  bool searched_box = false;
  std::array<double, kNumCoefficients> half_widths{};
  std::array<bool, kNumCoefficients> at_bound{};
  std::optional<ThreePhaseResult> three_phase;
  std::optional<LeastSquaresResult> lm;
  std::optional<TurntableResult> turntable;
};

struct EstimatorInfo {
  std::string name;
  std::string description;       ///< one line, for help texts
  bool needs_residuals = false;  ///< minimises the residuals r_k directly (least squares)
  bool searches_box = false;     ///< a swarm or peer: the answer is bounded by a search box
  bool needs_attitudes = false;  ///< uses the known attitudes (turntable)
  int min_population = 0;        ///< swarms and peers: the smallest population they accept
  std::function<EstimatorOutput(const StaticPositions& data, const Coefficients& preset,
                                const EstimatorSettings& settings, std::uint64_t seed)>
      run;
};

/// The registry, LM first (the default), then the swarms, the peers and the turntable.
const std::vector<EstimatorInfo>& estimators();
/// The entry named `name`; OptionError naming `field` and listing the names otherwise.
const EstimatorInfo& find_estimator(std::string_view name, std::string_view field = "method");
std::vector<std::string> estimator_names();
/// "lm | nafsa | ... | turntable", for help texts.
std::string estimator_choices();

/// A Monte Carlo estimator (calib/monte_carlo.hpp) running `name` from `preset`.
Estimator make_estimator(const std::string& name, const Coefficients& preset,
                         const EstimatorSettings& settings);

}  // namespace fogcal::calib
