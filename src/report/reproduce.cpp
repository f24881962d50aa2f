#include "fogcal/report/reproduce.hpp"

#include <chrono>

#include "fogcal/calib/estimator.hpp"
#include "fogcal/core/error.hpp"
#include "fogcal/core/seed.hpp"
#include "fogcal/model/indicator.hpp"
#include "fogcal/sim/static_simulator.hpp"

namespace fogcal::report {

namespace {

// Independent random streams of the reproduction, all derived from the master seed.
enum Stream : std::uint64_t {
  kTable3 = 1,
  kRecalData = 2,
  kRecalSwarm = 3,
  kStaticLog = 4,
  kLakeLog = 5,
  kDriftedStudy = 6,
  kFullImu = 7
};

constexpr int kQuickTable3Runs = 12;
constexpr int kQuickNavRuns = 5;
constexpr double kSignificantM = 10.0;  // the rate check compares errors above this

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The recalibrated sets (and the stale presets) from one fresh 24-position data set; each
// set's covariance is its method's error covariance in the drifted-truth study.
std::vector<NavigationSet> recalibrated_sets(const ReproduceResult& r, std::uint64_t seed) {
  StaticSimOptions fresh;
  fresh.truth = r.now;
  fresh.seed = derive_seed(seed, kRecalData);
  const StaticPositions data = simulate_static(fresh).positions;
  const calib::EstimatorSettings paper;  // Table 1 settings, sigma indicator; GLS, Table 4 noise
  const struct {
    const char* name;
    const char* method;
    const char* how;
  } recal[] = {
      {"conventional", "turntable",
       "the conventional 24-position turntable calibration (known attitudes) of the drifted "
       "triad, same data set"},
      {"OAFSA", "oafsa", "three-phase OAFSA (paper settings, sigma) on a fresh 24-position set"},
      {"NAFSA", "nafsa", "three-phase NAFSA (paper settings, sigma) on a fresh 24-position set"},
      {"LM", "lm", "Levenberg-Marquardt on r_k, gauge fixed at the presets, same data set"},
  };
  std::vector<NavigationSet> sets;
  for (const auto& m : recal) {
    const calib::EstimatorOutput out =
        calib::find_estimator(m.method).run(data, r.preset, paper, derive_seed(seed, kRecalSwarm));
    NavigationSet s;
    s.set.name = m.name;
    s.set.source = m.how;
    s.set.coefficients = {out.coefficients, std::nullopt};
    if (const auto* mc = r.table3_drifted.find(m.method)) {
      s.set.covariance = judge::error_covariance(mc->mc.estimates(), r.table3_drifted.truth);
      s.set.covariance_from = "monte carlo";
    }
    s.how = m.how;
    s.indicator_rms = indicator_rms(out.coefficients.data(), data.N);
    s.evaluations = out.evaluations;
    sets.push_back(std::move(s));
  }
  NavigationSet stale;
  stale.set.name = "stale preset";
  stale.set.source = "the turntable presets of the last calibration, before the drift";
  stale.set.coefficients = {r.preset, std::nullopt};
  stale.how = stale.set.source;
  stale.indicator_rms = indicator_rms(r.preset.data(), data.N);
  sets.push_back(std::move(stale));
  return sets;
}

}  // namespace

void ReproduceOptions::validate() const {
  if (runs < 2 || runs > 100000) throw_option_error("runs", "must be in [2, 100000]");
  if (nav_runs < 2 || nav_runs > 10000) throw_option_error("nav_runs", "must be in [2, 10000]");
  if (threads < 0) throw_option_error("threads", "must be >= 0 (0 = all cores)");
  require_in_range("static_hours", static_hours, 0.5, 240.0);
  require_in_range("static_rate_hz", static_rate_hz, 1.0, 1000.0);
}

int ReproduceOptions::table3_runs() const {
  return quick ? std::min(runs, kQuickTable3Runs) : runs;
}

int ReproduceOptions::navigation_runs() const {
  return quick ? std::min(nav_runs, kQuickNavRuns) : nav_runs;
}

Coefficients drifted_coefficients(const Coefficients& preset) {
  Coefficients now = preset;
  const double ppm[3] = {25.0, -15.0, 35.0};
  const double bias_dph[3] = {0.004, -0.003, 0.002};
  const double mis[6] = {1.5e-5, -1e-5, 0.5e-5, 1e-5, -0.5e-5, 1e-5};
  for (int i = 0; i < 3; ++i) {
    now[Kgx + i] *= 1.0 + 1e-6 * ppm[i];
    now[wxo + i] += bias_dph[i];
  }
  for (int i = 0; i < 6; ++i) now[Egxy + i] += mis[i];
  return now;
}

ReproduceResult run_reproduction(const ReproduceOptions& o, const ReproduceProgress& progress) {
  o.validate();
  const auto t0 = std::chrono::steady_clock::now();
  auto report = [&](const std::string& stage, double f) {
    if (progress) progress(stage, f);
  };
  ReproduceResult r;
  r.options = o;
  r.preset = Coefficients::paper_preset();
  r.now = drifted_coefficients(r.preset);
  auto timed = [&](const std::string& stage, auto&& fn) {
    const auto ts = std::chrono::steady_clock::now();
    fn();
    r.stage_wall_s.emplace_back(stage, seconds_since(ts));
  };

  // 1. Table 3, Figs. 1-4: the paper's simulated study (truth = preset, the paper's Table 1
  // box and sigma indicator, reproduction.md).
  calib::McsStudyOptions study;
  study.methods = {"nafsa", "oafsa", "safsa", "lm", "turntable"};
  study.runs = o.table3_runs();
  study.seed = derive_seed(o.seed, kTable3);
  study.threads = o.threads;
  study.truth_mode = calib::TruthMode::preset;
  study.estimators.three_phase = calib::ThreePhaseOptions{};  // the paper's settings
  timed("Table 3, paper set-up", [&] {
    r.table3 = calib::run_mcs_study(study, [&](const std::string& m, int done, int total) {
      report("Table 3 (" + m + ")", static_cast<double>(done) / total);
    });
  });
  // 1b. The same study with a drifted truth drawn from the prior: the box is still the
  // paper's, but the truth no longer sits at its centre.
  calib::McsStudyOptions drifted = study;
  drifted.seed = derive_seed(o.seed, kDriftedStudy);
  drifted.truth_mode = calib::TruthMode::prior;
  drifted.trace_methods.clear();
  timed("Table 3, drifted truth", [&] {
    r.table3_drifted =
        calib::run_mcs_study(drifted, [&](const std::string& m, int done, int total) {
          report("drifted truth (" + m + ")", static_cast<double>(done) / total);
        });
  });

  // 2. Recalibration of the drifted triad from a fresh 24-position data set.
  timed("recalibration", [&] {
    report("recalibration", 0.0);
    r.sets = recalibrated_sets(r, o.seed);
  });
  std::vector<judge::CoefficientSet> sets;
  for (const auto& s : r.sets) sets.push_back(s.set);

  // 3. Table 5, Fig. 6 (24 h static, self-aligned) and Table 6, Fig. 7 (lake, moored
  // alignment, DGPS): the judge's Monte Carlo over noise realisations.
  judge::JudgeOptions bench;
  bench.trajectory = judge::judge_trajectory("static24h", o.static_hours, o.static_rate_hz);
  bench.truth = r.now;
  bench.runs = o.navigation_runs();
  bench.seed = derive_seed(o.seed, kStaticLog);
  bench.threads = o.threads;
  timed("Table 5, static navigation", [&] {
    r.static24h = judge::judge(bench, sets, [&](int done, int total) {
      report("static navigation Monte Carlo", static_cast<double>(done) / total);
    });
  });
  judge::JudgeOptions lake = bench;
  lake.trajectory = judge::judge_trajectory("lake");
  lake.seed = derive_seed(o.seed, kLakeLog);
  timed("Table 6, lake navigation", [&] {
    r.lake = judge::judge(lake, sets, [&](int done, int total) {
      report("lake navigation Monte Carlo", static_cast<double>(done) / total);
    });
  });

  // 4. The sample-rate check: noise-free static errors at the bench's rate and at the Monte
  // Carlo's.
  if (!o.quick) {
    timed("sample-rate check", [&] {
      report("sample-rate check", 0.0);
      RateCheck& c = r.rate_check;
      const TrajectorySpec full = judge::judge_trajectory("static24h", o.static_hours);
      c.done = true;
      c.full_rate_hz = full.rate_hz;
      c.reduced_rate_hz = bench.trajectory.rate_hz;
      for (const auto& s : sets) c.sets.push_back(s.name);
      c.full_m = judge::noise_free_final_errors(full, r.now, sets, judge::default_navigation(full));
      for (const auto& s : sets)
        c.reduced_m.push_back(r.static24h.find(s.name)->noise_free.errors.final_m);
      for (std::size_t i = 0; i < sets.size(); ++i) {
        const double d = std::abs(c.reduced_m[i] - c.full_m[i]);
        c.max_absolute_m = std::max(c.max_absolute_m, d);
        if (c.full_m[i] > kSignificantM) c.max_relative = std::max(c.max_relative, d / c.full_m[i]);
      }
      report("sample-rate check", 1.0);
    });
    r.rate_check.wall_s = r.stage_wall_s.back().second;
  }

  timed("full IMU calibration", [&] {
    report("full IMU", 0.0);
    r.full_imu = full_imu_section(derive_seed(o.seed, kFullImu), o.quick);
  });
  r.wall_s = seconds_since(t0);
  return r;
}

}  // namespace fogcal::report
