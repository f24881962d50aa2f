#include "fogcal/judge/judge.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>

#include <fmt/format.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "fogcal/core/error.hpp"
#include "fogcal/core/quantile.hpp"
#include "fogcal/core/seed.hpp"
#include "fogcal/nav/metrics.hpp"

namespace fogcal::judge {

namespace {

constexpr double kStaticOutputS = 60.0;         // a 24 h static error changes slowly
constexpr double kMovingOutputS = 1.0;          // the DGPS rate
constexpr double kWilsonZ = 1.959963984540054;  // 95 % two-sided

bool segment_static(const Segment& s) {
  return s.kind == SegmentKind::static_ && !s.oscillation.active();
}

// 95 % Wilson score interval of a proportion p over n trials.
std::pair<double, double> wilson(double p, int n) {
  const double z2 = kWilsonZ * kWilsonZ / n;
  const double centre = (p + z2 / 2.0) / (1.0 + z2);
  const double half = kWilsonZ * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n)) / (1.0 + z2);
  // The interval holds p itself (rounding would leave 0 or 1 just outside).
  return {std::clamp(centre - half, 0.0, p), std::clamp(centre + half, p, 1.0)};
}

// Cumulative horizontal distance along a track at each of its points.
std::vector<double> cumulative_distance(const TrajectoryLog& track) {
  std::vector<double> d(track.size(), 0.0);
  for (std::size_t i = 1; i < track.size(); ++i) {
    d[i] = d[i - 1] + nav::positioning_error_m(track[i - 1].pos, track[i].pos);
  }
  return d;
}

double interpolate(const TrajectoryLog& track, const std::vector<double>& v, double t) {
  if (track.empty()) return 0.0;
  const auto& pts = track.points();
  const auto it = std::lower_bound(pts.begin(), pts.end(), t,
                                   [](const TrajectoryPoint& p, double x) { return p.t_s < x; });
  if (it == pts.begin()) return v.front();
  if (it == pts.end()) return v.back();
  const auto k = static_cast<std::size_t>(it - pts.begin());
  const double f = (t - pts[k - 1].t_s) / (pts[k].t_s - pts[k - 1].t_s);
  return v[k - 1] + f * (v[k] - v[k - 1]);
}

Band band_of(const std::vector<std::vector<double>>& series, std::size_t points) {
  Band b;
  std::vector<double> column(series.size());
  for (std::size_t k = 0; k < points; ++k) {
    for (std::size_t r = 0; r < series.size(); ++r) column[r] = series[r][k];
    std::sort(column.begin(), column.end());
    b.p5.push_back(sorted_quantile(column, 0.05));
    b.p50.push_back(sorted_quantile(column, 0.5));
    b.p95.push_back(sorted_quantile(column, 0.95));
  }
  return b;
}

std::vector<ImuCoefficients> coefficients_of(const std::vector<CoefficientSet>& sets) {
  std::vector<ImuCoefficients> c;
  for (const auto& s : sets) c.push_back(s.coefficients);
  return c;
}

// Navigates the noise-free realisation with `coefficients`; the DGPS reference of a moving
// trajectory is then the true track.
std::vector<nav::NavigateResult> navigate_noise_free(const TrajectorySpec& spec,
                                                     const Coefficients& truth,
                                                     const std::vector<ImuCoefficients>& sets,
                                                     const nav::NavigateOptions& nav,
                                                     TrajectoryLog* truth_track) {
  ImuSimOptions sim = ImuSimOptions::noise_free(truth);
  sim.gnss.enabled = !is_static(spec);
  const ImuSimResult log = simulate_imu(spec, sim);
  if (truth_track != nullptr) *truth_track = log.truth;
  return nav::navigate_each(log.imu, sets, nav, sim.gnss.enabled ? &log.gnss : nullptr);
}

}  // namespace

TrajectorySpec judge_trajectory(const std::string& name, double static_hours, double rate_hz) {
  TrajectorySpec spec;
  const auto presets = trajectory_preset_names();
  if (name == "static24h") {
    require_in_range("static_hours", static_hours, 0.1, 240.0);
    spec = trajectory_preset(name);
    spec.segments.front().duration_s = static_hours * 3600.0 + kAlignS;
  } else if (std::find(presets.begin(), presets.end(), name) != presets.end()) {
    spec = trajectory_preset(name);
  } else {
    spec = read_trajectory(name);
  }
  if (rate_hz != 0.0) {  // 0: the trajectory's own rate; a negative or NaN rate is an error
    require_positive("rate_hz", rate_hz);
    spec.rate_hz = rate_hz;
  }
  spec.validate();
  return spec;
}

bool is_static(const TrajectorySpec& spec) {
  return spec.initial_speed_mps == 0.0 &&
         std::all_of(spec.segments.begin(), spec.segments.end(), segment_static);
}

nav::NavigateOptions default_navigation(const TrajectorySpec& spec) {
  spec.validate();
  nav::NavigateOptions o;
  const Segment& first = spec.segments.front();
  o.alignment.align_s = std::min(kAlignS, first.duration_s);
  if (segment_static(first) && spec.initial_speed_mps == 0.0) {
    o.alignment.method = nav::AlignmentMethod::static_fine;
  } else if (spec.initial_speed_mps == 0.0 && first.kind != SegmentKind::accelerate) {
    o.alignment.method = nav::AlignmentMethod::moored;
  } else {
    o.alignment.method = nav::AlignmentMethod::reference;  // moving start: the header's attitude
  }
  o.output_interval_s = is_static(spec) ? kStaticOutputS : kMovingOutputS;
  return o;
}

void JudgeOptions::validate() const {
  trajectory.validate();
  truth.validate("truth");
  simulation.validate();
  if (navigation) navigation->validate();
  if (runs < 2 || runs > 100000) throw_option_error("runs", "must be in [2, 100000]");
  if (threads < 0) throw_option_error("threads", "must be >= 0 (0 = all cores)");
}

Distribution distribution(const std::vector<double>& values) {
  Distribution d;
  if (values.empty()) return d;
  std::vector<double> v = values;
  std::sort(v.begin(), v.end());
  double sum = 0.0;
  for (double x : v) sum += x;
  d.mean = sum / static_cast<double>(v.size());
  double ss = 0.0;
  for (double x : v) ss += (x - d.mean) * (x - d.mean);
  d.std = v.size() > 1 ? std::sqrt(ss / static_cast<double>(v.size() - 1)) : 0.0;
  d.p5 = sorted_quantile(v, 0.05);
  d.p50 = sorted_quantile(v, 0.5);
  d.p95 = sorted_quantile(v, 0.95);
  return d;
}

const SetVerdict* JudgeResult::find(const std::string& name) const {
  for (const auto& s : sets) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

const PairwiseVerdict* JudgeResult::pair(const std::string& a, const std::string& b) const {
  for (const auto& p : pairwise) {
    if (p.a == a && p.b == b) return &p;
  }
  return nullptr;
}

std::vector<double> noise_free_final_errors(const TrajectorySpec& trajectory,
                                            const Coefficients& truth,
                                            const std::vector<CoefficientSet>& sets,
                                            const nav::NavigateOptions& navigation) {
  std::vector<double> out;
  for (const auto& r :
       navigate_noise_free(trajectory, truth, coefficients_of(sets), navigation, nullptr)) {
    out.push_back(r.errors.final_m);
  }
  return out;
}

JudgeResult judge(const JudgeOptions& o, const std::vector<CoefficientSet>& given,
                  const JudgeProgress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  o.validate();
  std::vector<CoefficientSet> sets = given;
  if (o.include_truth) {
    sets.push_back({"truth",
                    "the simulated triad's exact coefficients (noise floor)",
                    {o.truth, std::nullopt},
                    std::nullopt,
                    ""});
  }
  if (sets.empty()) throw_option_error("coefficients", "give at least one coefficient set");
  const TrajectorySpec& spec = o.trajectory;
  const bool moving = !is_static(spec);
  const nav::NavigateOptions nav = o.navigation ? *o.navigation : default_navigation(spec);

  JudgeResult res;
  res.trajectory = spec.name;
  res.rate_hz = spec.rate_hz;
  res.runs = o.runs;
  res.seed = o.seed;
  res.alignment = std::string(nav::to_string(nav.alignment.method));
  res.error_reference = moving ? "DGPS reference" : "start position";
  res.origin = spec.origin;

  // 1. The noise-free realisation: every set, the truth and its 12 perturbations (the linear
  // model's H) in one pass; run as one more task beside the noisy realisations (it is the
  // longest single task, so it starts first).
  const std::array<double, kNumCoefficients> steps = nav::sensitivity_steps(o.truth);
  std::vector<ImuCoefficients> all = coefficients_of(sets);
  const ImuCoefficients truth{o.truth, std::nullopt};
  all.push_back(truth);
  for (const auto& p : nav::perturbed_sets(truth, steps)) all.push_back(p);
  std::vector<nav::NavigateResult> nf;

  // 2. The noisy realisations, in parallel; each navigated with every set.
  const std::vector<ImuCoefficients> coefficients = coefficients_of(sets);
  std::vector<std::vector<nav::PositionErrors>> errors(
      static_cast<std::size_t>(o.runs), std::vector<nav::PositionErrors>(sets.size()));
  std::vector<TrajectoryLog> tracks(sets.size());
  std::atomic<int> done{0};
  std::mutex progress_mutex;
  const auto realisation = [&](int r) {
    ImuSimOptions sim = o.simulation;
    sim.now = o.truth;
    sim.seed = derive_seed(o.seed, static_cast<std::uint64_t>(r));
    sim.gnss.enabled = moving;
    const ImuSimResult log = simulate_imu(spec, sim);
    nav::NavigateOptions n = nav;
    n.keep_trajectory = r == 0;
    std::vector<nav::NavigateResult> runs =
        nav::navigate_each(log.imu, coefficients, n, moving ? &log.gnss : nullptr);
    const auto ri = static_cast<std::size_t>(r);
    for (std::size_t s = 0; s < sets.size(); ++s) {
      errors[ri][s] = std::move(runs[s].errors);
      if (r == 0) tracks[s] = std::move(runs[s].trajectory);
    }
    if (r == 0) res.reference = log.gnss;
    const int d = ++done;
    if (progress) {
      const std::lock_guard<std::mutex> lock(progress_mutex);
      progress(d, o.runs);
    }
  };
  tbb::task_arena arena(o.threads > 0 ? o.threads : tbb::task_arena::automatic);
  arena.execute([&] {
    // Task 0 is the noise-free pass, task r + 1 realisation r; every task writes its own slots.
    tbb::parallel_for(0, o.runs + 1, [&](int task) {
      if (task == 0) {
        nf = navigate_noise_free(spec, o.truth, all, nav, &res.truth_track);
      } else {
        realisation(task - 1);
      }
    });
  });
  const std::vector<nav::NavigateResult> perturbed(
      nf.begin() + static_cast<std::ptrdiff_t>(sets.size()) + 1, nf.end());
  res.sensitivity = nav::error_sensitivity(o.truth, nf[sets.size()], perturbed, steps);

  // 3. Statistics per set and per pair.
  const std::vector<double> distance = cumulative_distance(res.truth_track);
  for (std::size_t s = 0; s < sets.size(); ++s) {
    SetVerdict v;
    v.name = sets[s].name;
    v.source = sets[s].source;
    v.coefficients = sets[s].coefficients;
    v.covariance_from = sets[s].covariance_from;
    std::size_t points = errors[0][s].t_s.size();
    std::vector<std::vector<double>> north, east, horizontal;
    for (const auto& run : errors) {
      const nav::PositionErrors& e = run[s];
      v.final_m.push_back(e.final_m);
      v.max_m.push_back(e.max_m);
      v.final_north_m.push_back(e.final_north_m);
      v.final_east_m.push_back(e.final_east_m);
      points = std::min(points, e.t_s.size());
      north.push_back(e.north_m);
      east.push_back(e.east_m);
      horizontal.push_back(e.horizontal_m);
    }
    v.final_error_m = distribution(v.final_m);
    v.max_error_m = distribution(v.max_m);
    v.final_north = distribution(v.final_north_m);
    v.final_east = distribution(v.final_east_m);
    v.predicted = nav::predict_final_error(res.sensitivity, v.coefficients.gyro,
                                           sets[s].covariance ? &*sets[s].covariance : nullptr);
    v.noise_free = std::move(nf[s]);
    v.bands.t_s.assign(errors[0][s].t_s.begin(),
                       errors[0][s].t_s.begin() + static_cast<std::ptrdiff_t>(points));
    for (double t : v.bands.t_s)
      v.bands.distance_m.push_back(interpolate(res.truth_track, distance, t));
    v.bands.north_m = band_of(north, points);
    v.bands.east_m = band_of(east, points);
    v.bands.horizontal_m = band_of(horizontal, points);
    v.track = std::move(tracks[s]);
    res.sets.push_back(std::move(v));
  }
  res.duration_s = res.sets.front().noise_free.duration_s;
  for (std::size_t i = 0; i < res.sets.size(); ++i) {
    for (std::size_t j = i + 1; j < res.sets.size(); ++j) {
      const SetVerdict& a = res.sets[i];
      const SetVerdict& b = res.sets[j];
      double wins = 0.0;
      std::vector<double> diff;
      for (std::size_t r = 0; r < a.final_m.size(); ++r) {
        wins += a.final_m[r] < b.final_m[r] ? 1.0 : (a.final_m[r] == b.final_m[r] ? 0.5 : 0.0);
        diff.push_back(a.final_m[r] - b.final_m[r]);
      }
      PairwiseVerdict p;
      p.a = a.name;
      p.b = b.name;
      p.p_a_better = wins / static_cast<double>(o.runs);
      std::tie(p.ci_low, p.ci_high) = wilson(p.p_a_better, o.runs);
      p.median_difference_m = quantile(diff, 0.5);
      res.pairwise.push_back(p);
    }
  }
  res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

}  // namespace fogcal::judge
