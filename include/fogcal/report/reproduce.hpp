/// @file
/// `fogcal reproduce`: the paper's whole study on built-in defaults (shared/spec/
/// reproduction.md), as one library call and one report.
///
/// 1. Table 3 and Figs. 1-4: the simulated Monte Carlo study (calib/mcs_study.hpp) for NAFSA,
///    OAFSA, SAFSA, Levenberg-Marquardt and the turntable method, with the Cramer-Rao bound.
/// 2. The navigation experiments. Coefficients drift: the triad's "now" coefficients are the
///    stale turntable presets plus a documented drift (`drifted_coefficients`). A fresh
///    24-position data set is simulated with the now values; OAFSA and NAFSA (paper settings)
///    and LM recalibrate from it, starting from the presets. Then one 24 h static log (Table 5,
///    Fig. 6; self-aligned, damped vertical channel) and one lake run (Table 6, Fig. 7; moored
///    alignment, DGPS reference at 1 Hz) are simulated with the now values and re-navigated
///    with each set: conventional (the stale presets), OAFSA, NAFSA, LM and the true now values
///    (the floor that noise alone leaves). Both logs are also simulated noise-free, which
///    isolates what the coefficient errors alone do.
/// Every random stream derives from one master seed.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "fogcal/calib/mcs_study.hpp"
#include "fogcal/io/trajectory_log.hpp"
#include "fogcal/model/coefficients.hpp"
#include "fogcal/nav/navigate.hpp"
#include "fogcal/report/full_imu_section.hpp"

namespace fogcal::report {

struct ReproduceOptions {
  int runs = 100;              ///< Monte Carlo runs for Table 3
  std::uint64_t seed = 1;      ///< master seed
  bool quick = false;          ///< 20 runs, 24 h static run at 20 Hz instead of 100 Hz
  double static_hours = 24.0;  ///< length of the static navigation run (the paper: 24 h)
  int threads = 0;             ///< 0 = all cores
  void validate() const;       ///< OptionError naming the field
};

/// The drift applied to the presets to make the "now" coefficients [choice]: scale factors
/// +25, -15, +35 ppm; biases +0.004, -0.003, +0.002 deg/h; misalignments +1.5e-5, -1e-5,
/// +0.5e-5, +1e-5, -0.5e-5, +1e-5 (Egxy Egxz Egyx Egyz Egzx Egzy).
Coefficients drifted_coefficients(const Coefficients& preset);

/// One coefficient set judged by navigation.
struct CoefficientSet {
  std::string name;  ///< conventional, OAFSA, NAFSA, LM, truth
  std::string how;   ///< one line: where it comes from
  Coefficients coefficients;
  double indicator_rms = 0.0;  ///< on the recalibration data set
  std::int64_t evaluations = 0;
};

/// One navigation experiment: the same log navigated with every set.
struct NavExperiment {
  std::string name;  ///< static24h | lake
  double duration_s = 0.0;
  double rate_hz = 0.0;
  std::vector<nav::NavigateResult> runs;  ///< in the order of ReproduceResult::sets
  /// The same trajectory simulated without any noise (coefficient errors alone).
  std::vector<nav::NavigateResult> runs_noise_free;
  Attitude attitude;        ///< initial body attitude of the trajectory
  Geodetic site;            ///< where the trajectory starts
  TrajectoryLog reference;  ///< the DGPS reference (lake), empty for static
  double wall_s = 0.0;
};

struct ReproduceResult {
  ReproduceOptions options;
  calib::McsStudyResult table3;          ///< the paper's set-up: truth = preset, Table 1 box
  calib::McsStudyResult table3_drifted;  ///< the same with a truth drawn from the prior
  Coefficients preset;
  Coefficients now;
  std::vector<CoefficientSet> sets;
  NavExperiment static24h;
  NavExperiment lake;
  FullImuSection full_imu;  ///< norm-only against full IMU calibration (report/full_imu_section)
  double wall_s = 0.0;
};

/// Progress: a stage name and a fraction in [0, 1] of that stage.
using ReproduceProgress = std::function<void(const std::string& stage, double fraction)>;

ReproduceResult run_reproduction(const ReproduceOptions& options,
                                 const ReproduceProgress& progress = {});

/// report.md text (tables beside the paper's values, the discussion of differences).
std::string reproduction_markdown(const ReproduceResult& r);
/// results.json: table3, figure4, table5, table6, the scenario and the seed.
nlohmann::ordered_json reproduction_json(const ReproduceResult& r);
/// The files write_reproduction writes into `dir` (checked before any work starts).
std::vector<std::filesystem::path> reproduction_outputs(const std::filesystem::path& dir);
/// Writes report.md, results.json, the PNG figures and their CSVs into `dir` (created).
/// Refuses to overwrite existing outputs unless `force`.
void write_reproduction(const ReproduceResult& r, const std::filesystem::path& dir, bool force);

}  // namespace fogcal::report
