/// @file
/// The simulated Monte Carlo study (paper §4, Table 3, Figs. 1-4) as a library call, so that
/// `fogcal mcs` and `fogcal reproduce` share it.
///
/// Scenario defaults: simulate_static's defaults (paper Table 4 sensor with flicker bias
/// instability, 24 cube positions, 45.7 deg N, 300 s dwell). Study design [choice]: the triad's
/// truth is drawn from the prior around the preset (calib/prior.hpp, seeded), so the truth does
/// not sit at the centre of the swarms' search box; `TruthMode::preset` asks for the paper's
/// set-up (truth = preset: Table 2 is lost, we take it equal to the preset column), which puts
/// the truth at the centre of every box and tests the box rather than the method. Each method
/// runs R Monte Carlo runs on the same R noise realisations (same master seed), so methods are
/// compared pairwise. Methods: any name of the estimator registry (calib/estimator.hpp). Beside
/// each estimator's statistics (mean, std, RMSE against the truth, the fraction of runs held
/// by the box) the study gives the Cramér-Rao bound at the truth (calib/cramer_rao.hpp, the
/// same noise model the simulator draws from) and the observability report of the attitude set.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "fogcal/calib/cramer_rao.hpp"
#include "fogcal/calib/estimator.hpp"
#include "fogcal/calib/least_squares.hpp"
#include "fogcal/calib/monte_carlo.hpp"
#include "fogcal/calib/observability.hpp"
#include "fogcal/calib/three_phase.hpp"
#include "fogcal/optim/problem.hpp"
#include "fogcal/sim/static_simulator.hpp"

namespace fogcal::calib {

enum class TruthMode { prior, preset, given };
inline constexpr EnumTable<TruthMode, 3> kTruthModeNames{
    {{TruthMode::prior, "prior"}, {TruthMode::preset, "preset"}, {TruthMode::given, "given"}}};

struct McsStudyOptions {
  StaticSimOptions scenario;  ///< latitude, dwell, noise, attitudes (its truth is set by the study)
  Coefficients preset = Coefficients::paper_preset();  ///< starting point and box centre
  TruthMode truth_mode = TruthMode::prior;  ///< where the truth comes from (see the file comment)
  Coefficients truth = Coefficients::paper_preset();  ///< TruthMode::given
  std::vector<std::string> methods = {"nafsa", "oafsa", "safsa", "lm"};
  /// The methods' settings; three_phase `method` and `seed` are set per method and run. The
  /// defaults are those of real recalibration (rms indicator, the stated prior's box); the
  /// paper's set-up is --truth preset --box paper --indicator sigma. lm's noise model is the
  /// scenario's.
  EstimatorSettings estimators = default_estimators();
  int runs = 100;
  std::uint64_t seed = 1;
  int threads = 0;  ///< 0 = all cores
  /// Fig. 4: phase-1 (K) convergence of these methods on realisation 0 (empty: none).
  std::vector<std::string> trace_methods = {"safsa", "oafsa", "nafsa"};
  void validate() const;  ///< OptionError naming the field
  /// The truth of the study (drawn from the prior with a stream of `seed`).
  Coefficients resolved_truth() const;

 private:
  static EstimatorSettings default_estimators();
};

/// Reads a scenario JSON; unknown keys are rejected, values absent keep the defaults of
/// `base`. Keys: truth ("prior" | "preset" | a coefficients object), preset (coefficients),
/// prior {scale_factor_ppm, bias_dph, misalignment_arcsec}, box ("prior" | "paper"), lat_deg,
/// dwell_s, attitudes ("24" | "12" | "random:N" | file), noise {arw_deg_rth,
/// bias_instability_dph, bias_model ("flicker" | "gauss-markov"), bias_corr_s, rrw_dph_rth,
/// sf_jitter_ppm, quantisation}, runs, seed, indicator, phases, max_cycles, methods,
/// nafsa {cf_min, cf_max, visual_floor, try_number}.
McsStudyOptions mcs_options_from_json(const nlohmann::json& j, std::string_view source,
                                      McsStudyOptions base = {});
McsStudyOptions read_mcs_scenario(const std::filesystem::path& path, McsStudyOptions base = {});
/// The `noise` object of a scenario (keys as above; absent keys keep the paper's sensor).
GyroNoiseOptions gyro_noise_from_json(const nlohmann::json& j, std::string_view source);

/// Statistics of the 9 observable combinations over the runs.
struct ObservableStats {
  ObservableVector mean = ObservableVector::Zero();
  ObservableVector std = ObservableVector::Zero();
  ObservableVector rmse = ObservableVector::Zero();
};

struct McsMethodResult {
  std::string name;
  MonteCarloResult mc;
  ObservableStats observable;
};

/// Fig. 4: one method's phase-1 convergence log (current-swarm best and best ever).
struct ConvergenceTrace {
  std::string method;
  std::vector<optim::LogEntry> log;
};

struct McsStudyResult {
  Coefficients truth;
  Coefficients preset;
  TruthMode truth_mode = TruthMode::prior;
  BoxKind box = BoxKind::prior;
  Prior prior;
  IndicatorKind indicator = IndicatorKind::sigma;
  PhaseMode mode = PhaseMode::paper;
  int runs = 0;
  std::uint64_t seed = 0;
  StaticSimOptions scenario;
  CramerRaoBound crlb;
  ObservabilityReport observability;
  std::vector<McsMethodResult> methods;
  std::vector<ConvergenceTrace> traces;
  /// The result of method `name`, or nullptr when it was not run.
  const McsMethodResult* find(std::string_view name) const;
};

/// Progress: method name, runs done, runs total.
using StudyProgress = std::function<void(const std::string& method, int done, int total)>;

McsStudyResult run_mcs_study(const McsStudyOptions& options, const StudyProgress& progress = {});

}  // namespace fogcal::calib
