/// @file
/// `fogcal reproduce`: the paper's whole study on built-in defaults (shared/spec/
/// reproduction.md), as one library call and one report (report.md, report.html,
/// results.json, the figures).
///
/// 1. Table 3 and Figs. 1-4: the simulated Monte Carlo study (calib/mcs_study.hpp) for NAFSA,
///    OAFSA, SAFSA, Levenberg-Marquardt and the turntable method, with the Cramér-Rao bound,
///    twice: the paper's set-up (truth = preset, at the centre of every search box) and a
///    drifted truth drawn from the prior (the box no longer centred on the answer).
/// 2. The navigation experiments. Coefficients drift: the triad's "now" coefficients are the
///    stale turntable presets plus a documented drift (`drifted_coefficients`). A fresh
///    24-position data set is simulated with the now values; from it the conventional
///    turntable calibration (known attitudes, the paper's "conventional"), OAFSA and NAFSA
///    (paper settings) and LM recalibrate, starting from the presets. Each set's uncertainty is
///    its method's error covariance in the drifted-truth study. The sets, the stale presets and
///    the exact now values ("truth", the noise floor) are judged by navigation
///    (judge/judge.hpp): Table 5 / Fig. 6 on the 24 h static bench (self-aligned), Table 6 /
///    Fig. 7 on the lake run (moored alignment, DGPS reference), each over `nav_runs` noise
///    realisations.
/// 3. The sample-rate check: the static Monte Carlo runs at `static_rate_hz` (5 Hz) instead of
///    the bench's 100 Hz; the noise-free 24 h errors of every set at both rates are compared.
/// Every random stream derives from one master seed.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "fogcal/calib/mcs_study.hpp"
#include "fogcal/judge/judge.hpp"
#include "fogcal/model/coefficients.hpp"
#include "fogcal/report/full_imu_section.hpp"

namespace fogcal::report {

struct ReproduceOptions {
  int runs = 100;          ///< Monte Carlo runs of each Table 3 study
  std::uint64_t seed = 1;  ///< master seed
  /// 12 Table 3 runs, 5 navigation realisations, no sample-rate check (tests, demos).
  bool quick = false;
  double static_hours = judge::kStaticHours;  ///< navigation time of the static run, h
  int nav_runs = 30;                          ///< noise realisations per navigation experiment
  /// Sample rate of the static navigation Monte Carlo, Hz (the bench log: 100 Hz). The report
  /// shows that it leaves the noise-free 24 h errors unchanged (< 1 %).
  double static_rate_hz = 5.0;
  int threads = 0;           ///< 0 = all cores
  std::string command_line;  ///< stamped at the top of the report
  void validate() const;     ///< OptionError naming the field

  int table3_runs() const;      ///< runs, or 12 with quick
  int navigation_runs() const;  ///< nav_runs, or 5 with quick
};

/// The drift applied to the presets to make the "now" coefficients [choice]: scale factors
/// +25, -15, +35 ppm; biases +0.004, -0.003, +0.002 deg/h; misalignments +1.5e-5, -1e-5,
/// +0.5e-5, +1e-5, -0.5e-5, +1e-5 (Egxy Egxz Egyx Egyz Egzx Egzy).
Coefficients drifted_coefficients(const Coefficients& preset);

/// One coefficient set judged by navigation, with where it comes from.
struct NavigationSet {
  judge::CoefficientSet set;   ///< conventional, OAFSA, NAFSA, LM, stale preset
  std::string how;             ///< one line
  double indicator_rms = 0.0;  ///< rms indicator on the recalibration data set, (deg/h)^2
  std::int64_t evaluations = 0;
};

/// The noise-free 24 h errors of every set at the bench's own rate and at the Monte Carlo's.
struct RateCheck {
  bool done = false;
  double full_rate_hz = 0.0, reduced_rate_hz = 0.0;
  std::vector<std::string> sets;
  std::vector<double> full_m, reduced_m;  ///< final horizontal errors, m
  double max_relative = 0.0;  ///< max |reduced - full| / full over the sets with full > 10 m
  double max_absolute_m = 0.0;
  double wall_s = 0.0;
};

struct ReproduceResult {
  ReproduceOptions options;
  calib::McsStudyResult table3;          ///< the paper's set-up: truth = preset, Table 1 box
  calib::McsStudyResult table3_drifted;  ///< the same with a truth drawn from the prior
  Coefficients preset;
  Coefficients now;
  std::vector<NavigationSet> sets;  ///< the judged sets before "truth" (added by the judge)
  judge::JudgeResult static24h;     ///< Table 5, Fig. 6
  judge::JudgeResult lake;          ///< Table 6, Fig. 7
  RateCheck rate_check;
  FullImuSection full_imu;  ///< norm-only against full IMU calibration (report/full_imu_section)
  std::vector<std::pair<std::string, double>> stage_wall_s;  ///< what took how long
  double wall_s = 0.0;
};

/// Progress: a stage name and a fraction in [0, 1] of that stage.
using ReproduceProgress = std::function<void(const std::string& stage, double fraction)>;

ReproduceResult run_reproduction(const ReproduceOptions& options,
                                 const ReproduceProgress& progress = {});

/// report.md text: the stamp, a summary, one section per table and figure beside the paper's
/// values, the discussion of differences.
std::string reproduction_markdown(const ReproduceResult& r);
/// The same report as one self-contained HTML page (figures read from `dir` and embedded).
std::string reproduction_html(const ReproduceResult& r, const std::filesystem::path& dir);
/// results.json: stamp, seed, table3, table3_drifted, figure4, coefficient_sets, table5 and
/// table6 (each with the judge's verdict), rate_check, scenario.
nlohmann::ordered_json reproduction_json(const ReproduceResult& r);
/// The files write_reproduction writes into `dir` (checked before any work starts).
std::vector<std::filesystem::path> reproduction_outputs(const std::filesystem::path& dir);
/// Writes report.md, report.html, results.json, the PNG figures and their CSVs into `dir`
/// (created). Refuses to overwrite existing outputs unless `force`.
void write_reproduction(const ReproduceResult& r, const std::filesystem::path& dir, bool force);

}  // namespace fogcal::report
