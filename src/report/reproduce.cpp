#include "fogcal/report/reproduce.hpp"

#include <chrono>

#include "fogcal/calib/monte_carlo.hpp"
#include "fogcal/core/error.hpp"
#include "fogcal/core/seed.hpp"
#include "fogcal/model/indicator.hpp"
#include "fogcal/sim/imu_simulator.hpp"
#include "fogcal/sim/static_simulator.hpp"
#include "fogcal/sim/trajectory.hpp"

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

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

void ReproduceOptions::validate() const {
  if (runs < 2 || runs > 100000) throw_option_error("runs", "must be in [2, 100000]");
  if (threads < 0) throw_option_error("threads", "must be >= 0 (0 = all cores)");
  require_in_range("static_hours", static_hours, 0.5, 240.0);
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

  // 1. Table 3, Figs. 1-4: the paper's simulated study (truth = preset, the paper's Table 1
  // box and sigma indicator, reproduction.md).
  calib::McsStudyOptions study;
  study.methods = {"nafsa", "oafsa", "safsa", "lm", "turntable"};
  study.runs = o.quick ? std::min(o.runs, 20) : o.runs;
  study.seed = derive_seed(o.seed, kTable3);
  study.threads = o.threads;
  study.truth_mode = calib::TruthMode::preset;
  study.estimators.three_phase = calib::ThreePhaseOptions{};  // the paper's settings
  r.table3 = calib::run_mcs_study(study, [&](const std::string& m, int done, int total) {
    report("Table 3 (" + m + ")", static_cast<double>(done) / total);
  });
  // 1b. The same study with a drifted truth drawn from the prior: the box is still the
  // paper's, but the truth no longer sits at its centre.
  calib::McsStudyOptions drifted = study;
  drifted.seed = derive_seed(o.seed, kDriftedStudy);
  drifted.truth_mode = calib::TruthMode::prior;
  drifted.trace_methods.clear();
  r.table3_drifted = calib::run_mcs_study(drifted, [&](const std::string& m, int done, int total) {
    report("drifted truth (" + m + ")", static_cast<double>(done) / total);
  });

  // 2. Recalibration of the drifted triad from a fresh 24-position data set.
  StaticSimOptions fresh;
  fresh.truth = r.now;
  fresh.seed = derive_seed(o.seed, kRecalData);
  const StaticPositions data = simulate_static(fresh).positions;
  r.sets.push_back({"conventional", "stale turntable presets (paper Table 3 preset column)",
                    r.preset, indicator_rms(r.preset.data(), data.N), 0});
  calib::EstimatorSettings paper;  // Table 1 settings, sigma indicator; GLS with Table 4 noise
  const struct {
    const char* name;
    const char* method;
    const char* how;
  } recal[] = {
      {"OAFSA", "oafsa", "three-phase OAFSA (paper settings, sigma) on a fresh 24-position set"},
      {"NAFSA", "nafsa", "three-phase NAFSA (paper settings, sigma) on a fresh 24-position set"},
      {"LM", "lm", "Levenberg-Marquardt on r_k, gauge fixed at the presets, same data set"},
  };
  for (const auto& m : recal) {
    report("recalibration (" + std::string(m.name) + ")", 0.0);
    const calib::Estimator est = calib::make_estimator(m.method, r.preset, paper);
    const calib::RunOutput out = est(data, derive_seed(o.seed, kRecalSwarm));
    r.sets.push_back(
        {m.name, m.how, out.estimate, indicator_rms(out.estimate.data(), data.N), out.evaluations});
  }
  r.sets.push_back({"truth", "the true now coefficients (noise floor)", r.now,
                    indicator_rms(r.now.data(), data.N), 0});
  std::vector<Coefficients> sets;
  for (const auto& s : r.sets) sets.push_back(s.coefficients);

  // 3. Table 5, Fig. 6: 24 h static, self-aligned; 4. Table 6, Fig. 7: the lake run against
  // DGPS, moored alignment. Each log is simulated twice: with the paper's sensor noise, and
  // noise-free (coefficient errors alone).
  auto experiment = [&](NavExperiment& e, const std::string& preset, Stream stream,
                        nav::AlignmentMethod align, double output_interval_s) {
    const auto ts = std::chrono::steady_clock::now();
    report(preset + " navigation", 0.0);
    constexpr double kAlign_s = 600.0;
    TrajectorySpec spec = trajectory_preset(preset);
    if (preset == "static24h") {
      spec.segments.front().duration_s = o.static_hours * 3600.0 + kAlign_s;  // after alignment
      if (o.quick) spec.rate_hz = 20.0;
    }
    nav::NavigateOptions nav;
    nav.alignment.method = align;
    nav.alignment.align_s = kAlign_s;
    nav.output_interval_s = output_interval_s;
    e.name = preset;
    e.rate_hz = spec.rate_hz;
    e.attitude = spec.initial;
    e.site = spec.origin;
    for (int noisy = 1; noisy >= 0; --noisy) {
      ImuSimOptions sim = noisy ? ImuSimOptions{} : ImuSimOptions::noise_free(r.now);
      sim.now = r.now;
      sim.gnss.enabled = preset != "static24h";
      sim.seed = derive_seed(o.seed, stream);
      const ImuSimResult log = simulate_imu(spec, sim);
      if (noisy) e.reference = log.gnss;
      const TrajectoryLog* ref = sim.gnss.enabled ? &log.gnss : nullptr;
      (noisy ? e.runs : e.runs_noise_free) = nav::navigate_each(log.imu, sets, nav, ref);
      report(preset + " navigation", noisy ? 0.5 : 1.0);
    }
    e.duration_s = e.runs.front().duration_s;
    e.wall_s = seconds_since(ts);
  };
  experiment(r.static24h, "static24h", kStaticLog, nav::AlignmentMethod::static_fine, 60.0);
  experiment(r.lake, "lake", kLakeLog, nav::AlignmentMethod::moored, 1.0);
  report("full IMU", 0.0);
  r.full_imu = full_imu_section(derive_seed(o.seed, kFullImu), o.quick);
  r.wall_s = seconds_since(t0);
  report("done", 1.0);
  return r;
}

}  // namespace fogcal::report
