#include "fogcal/nav/navigate.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include "fogcal/core/error.hpp"
#include "fogcal/geo/units.hpp"
#include "fogcal/io/imu_csv.hpp"
#include "fogcal/io/imu_samples.hpp"
#include "fogcal/model/fog_model.hpp"

namespace fogcal::nav {

void NavigateOptions::validate() const {
  alignment.validate();
  mechanisation.validate();
  require_positive("output_interval_s", output_interval_s);
  require_in_range("max_duration_s", max_duration_s, 0.0, 1e9);
  require_in_range("max_gap_s", max_gap_s, 0.0, 1e6);
  if (initial_position) {
    require_in_range("initial_position.lat_deg", initial_position->lat_deg(), -89.9, 89.9);
    require_in_range("initial_position.lon_deg", initial_position->lon_deg(), -360.0, 360.0);
    require_in_range("initial_position.h_m", initial_position->h_m, -1e4, 1e5);
  }
}

std::string NavigateResult::summary() const {
  return fmt::format(
      "navigated {:.1f} h ({} samples) after {} alignment: final error {:.2f} m "
      "({:.4f} nmi; N {:.2f} m, E {:.2f} m), max {:.2f} m, vs {}",
      duration_s / units::kHour, samples, to_string(alignment.method), errors.final_m,
      errors.final_m / units::kNauticalMile, errors.final_north_m, errors.final_east_m,
      errors.max_m, error_reference);
}

std::string NavigateResult::gap_warning() const {
  if (gaps == 0) return {};
  return fmt::format(
      "bridged {} gap(s) in the log ({} missing sample(s), the first after t = {:.10g} s, the "
      "longest {:.6g} s): integrated across with their time steps, the motion during them unseen",
      gaps, missing_samples, first_gap_t_s, longest_gap_s);
}

Compensator::Compensator(const ImuHeader& header, const Coefficients* gyro,
                         const AccelCoefficients* accel)
    : header_(header) {
  header.validate();
  if (header.gyro_unit == GyroUnit::counts && gyro == nullptr) {
    throw_option_error("coefficients", fmt::format("'{}' holds raw gyro counts: a coefficient "
                                                   "set is needed to compensate them",
                                                   header.source));
  }
  if (gyro != nullptr) {
    gyro->validate("coefficients");
    map_ = make_compensation_map(gyro->data());
    have_map_ = true;
  }
  if (accel != nullptr) {
    accel->validate("accelerometer coefficients");
    accel_ = *accel;
  }
}

void Compensator::apply(const Eigen::Vector3d& g, const Eigen::Vector3d& a, double T,
                        Eigen::Vector3d& dtheta, Eigen::Vector3d& dv) const {
  if (!have_map_ && header_.gyro_unit == GyroUnit::rad) {
    dtheta = g;  // SI increments pass through exactly
  } else {
    const Eigen::Vector3d n = gyro_model_rate(header_, g, T);
    Eigen::Vector3d w = n;
    if (have_map_) map_.apply(n.data(), w.data());
    dtheta = w * (units::kDph * T);
  }
  dv = accel_increment_mps(header_, a, T);
  if (accel_) dv = compensate_accel(*accel_, dv / T) * T;  // the model acts on the rate
}

ImuLog compensate_log(const RawImuLog& log, const Coefficients* gyro, std::size_t begin,
                      std::size_t end) {
  log.validate();
  const Compensator comp(log, gyro);
  end = std::min(end, log.size());
  begin = std::min(begin, end);
  ImuLog out = imu_log_like(log);
  const auto n = static_cast<Eigen::Index>(end - begin);
  out.t_s.assign(log.t_s.begin() + static_cast<std::ptrdiff_t>(begin),
                 log.t_s.begin() + static_cast<std::ptrdiff_t>(end));
  out.dtheta_rad.resize(3, n);
  out.dv_mps.resize(3, n);
  for (std::size_t k = begin; k < end; ++k) {
    const auto c = static_cast<Eigen::Index>(k);
    const double T = k > 0 ? log.t_s[k] - log.t_s[k - 1] : log.dt_s;
    Eigen::Vector3d a, b;
    comp.apply(log.gyro.col(c), log.accel.col(c), T, a, b);
    out.dtheta_rad.col(c - static_cast<Eigen::Index>(begin)) = a;
    out.dv_mps.col(c - static_cast<Eigen::Index>(begin)) = b;
  }
  return out;
}

namespace {

// A time step longer than this many sample intervals is a gap (missing samples).
constexpr double kGapSteps = 1.5;

// One coefficient set's navigation, fed sample by sample.
class SetRun {
 public:
  SetRun(const ImuHeader& header, const ImuCoefficients* c)
      : comp_(header, c ? &c->gyro : nullptr, c && c->accel ? &*c->accel : nullptr) {}

  // Compensates the alignment window into an SI log.
  ImuLog window(const ImuHeader& h, const ImuChunk& raw) const {
    ImuLog w;
    w.source = h.source;
    w.dt_s = h.dt_s;
    w.t_s = raw.t_s;
    const auto n = static_cast<Eigen::Index>(raw.size());
    w.dtheta_rad.resize(3, n);
    w.dv_mps.resize(3, n);
    for (Eigen::Index k = 0; k < n; ++k) {
      const double T = k > 0 ? raw.t_s[k] - raw.t_s[k - 1] : h.dt_s;
      Eigen::Vector3d a, b;
      comp_.apply(raw.gyro.col(k), raw.accel.col(k), T, a, b);
      w.dtheta_rad.col(k) = a;
      w.dv_mps.col(k) = b;
    }
    return w;
  }

  void start(NavigateResult&& r, const NavState& s, const NavigateOptions& opt,
             const TrajectoryLog* ref, std::size_t every, std::size_t limit, std::size_t set,
             const TrajectorySink* sink) {
    res_ = std::move(r);
    mech_.emplace(s, opt.mechanisation);
    start_t_ = s.t_s;
    keep_ = opt.keep_trajectory;
    every_ = every;
    limit_ = limit;
    set_ = set;
    sink_ = sink;
    ref_ = ref;
    res_.trajectory = TrajectoryLog(res_.trajectory.source(), true, true);
    first_ = point();
    record(first_);
  }

  bool done() const { return limit_ > 0 && count_ >= limit_; }

  void step(double t_prev, double t, const Eigen::Vector3d& g, const Eigen::Vector3d& a,
            double dt_nominal, bool first_sample) {
    if (done()) return;
    const double T = first_sample ? dt_nominal : t - t_prev;
    if (T > kGapSteps * dt_nominal) {
      // A bridged gap: the sample's rate held across it (increments cover one interval).
      comp_.apply(g, a, dt_nominal, dth_, dv_);
      dth_ *= T / dt_nominal;
      dv_ *= T / dt_nominal;
    } else {
      comp_.apply(g, a, T, dth_, dv_);
    }
    mech_->update(dth_, dv_, T);
    ++count_;
    recorded_last_ = count_ % every_ == 0;
    if (recorded_last_) record(point());
  }

  NavigateResult finish() {
    const TrajectoryPoint last = point();
    if (!recorded_last_ && count_ > 0) record(last);
    res_.samples = count_;
    res_.duration_s = mech_->state().t_s - start_t_;
    if (ref_ != nullptr && errors_.empty()) {
      // A reference in another time base would otherwise report a silent 0 m error.
      throw_input_error(
          ref_->source(), 0,
          fmt::format("reference covers t = {} .. {} s but the navigation runs t = {} .. "
                      "{} s: no common time, errors cannot be computed",
                      ref_->front().t_s, ref_->back().t_s, first_.t_s, last.t_s));
    }
    res_.errors = errors_.finish();
    return std::move(res_);
  }

 private:
  TrajectoryPoint point() const {
    const NavState& st = mech_->state();
    return {st.t_s, st.pos, st.vel_enu_mps, attitude_from_quaternion(st.q_bn)};
  }
  void record(const TrajectoryPoint& p) {
    if (keep_) res_.trajectory.append(p);
    if (sink_ != nullptr && *sink_) (*sink_)(set_, p);
    if (ref_ == nullptr) {
      errors_.add(p.t_s, res_.initial_position, p.pos);
    } else if (p.t_s >= ref_->front().t_s - 1e-9 && p.t_s <= ref_->back().t_s + 1e-9) {
      errors_.add(p.t_s, ref_->position_at(p.t_s), p.pos);
    }
  }

  Compensator comp_;
  NavigateResult res_;
  std::optional<Mechanisation> mech_;
  PositionErrorSeries errors_;
  const TrajectoryLog* ref_ = nullptr;
  TrajectoryPoint first_;
  double start_t_ = 0.0;
  bool keep_ = true;
  std::size_t every_ = 1;
  std::size_t limit_ = 0;
  std::size_t count_ = 0;
  std::size_t set_ = 0;
  bool recorded_last_ = true;
  const TrajectorySink* sink_ = nullptr;
  Eigen::Vector3d dth_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d dv_ = Eigen::Vector3d::Zero();
};

// The gaps of the stream, checked once before the sets navigate a block: bridged up to the
// limit, refused beyond it unless told to bridge.
class GapWatch {
 public:
  GapWatch(const ImuHeader& h, const NavigateOptions& o)
      : source_(h.source),
        dt_(h.dt_s),
        max_(max_gap_or_default(o.max_gap_s, h.dt_s)),
        bridge_(o.on_gap == OnGap::bridge) {}

  // Steps of t[from..] after the stamp `prev`.
  void check(const std::vector<double>& t, std::size_t from, double prev) {
    for (std::size_t k = from; k < t.size(); prev = t[k], ++k) {
      const double step = t[k] - prev;
      if (step > kGapSteps * dt_) add(prev, step);
    }
  }
  void fill(NavigateResult& r) const {
    r.gaps = gaps_;
    r.missing_samples = missing_;
    r.first_gap_t_s = first_t_;
    r.longest_gap_s = longest_;
  }

 private:
  void add(double t, double step) {
    if (step > max_ && !bridge_) {
      throw_input_error(
          source_, 0,
          fmt::format("a gap of {:.6g} s after t = {:.10g} s (the sample interval is {:.6g} s, "
                      "--max-gap {:.3g} s): navigation cannot integrate motion it did not see; "
                      "give --on-gap bridge to integrate across the gaps with their time steps "
                      "(with a warning), or cut the log there",
                      step, t, dt_, max_));
    }
    if (gaps_++ == 0) first_t_ = t;
    missing_ += static_cast<std::size_t>(std::max(1.0, std::round(step / dt_) - 1.0));
    longest_ = std::max(longest_, step);
  }

  std::string source_;
  double dt_, max_;
  bool bridge_;
  std::size_t gaps_ = 0, missing_ = 0;
  double first_t_ = 0.0, longest_ = 0.0;
};

}  // namespace

std::vector<NavigateResult> navigate_stream(ImuReader& reader,
                                            const std::vector<const ImuCoefficients*>& sets,
                                            const NavigateOptions& opt, const TrajectoryLog* ref,
                                            const TrajectorySink& sink,
                                            const NavigateProgress& progress) {
  const auto wall0 = std::chrono::steady_clock::now();
  opt.validate();
  if (sets.empty()) throw_option_error("coefficients", "give at least one coefficient set");
  const ImuHeader& h = reader.header();
  h.validate();
  if (!h.has_accel) throw_input_error(h.source, 0, "navigation needs accelerometer data");
  if (ref != nullptr && ref->empty()) ref = nullptr;
  std::vector<SetRun> runs;
  runs.reserve(sets.size());
  for (const ImuCoefficients* c : sets) runs.emplace_back(h, c);  // checks units and coefficients

  // The alignment window, buffered raw (the only part of the log held in memory).
  const auto window_n = static_cast<std::size_t>(std::llround(opt.alignment.align_s / h.dt_s));
  ImuChunk window;
  window.reset(std::min(window_n, kImuChunkSamples));
  ImuChunk chunk;
  std::size_t in_chunk = 0;  // next unread sample of `chunk`
  bool more = true;
  while (window.size() < window_n && (more = reader.read(chunk, kImuChunkSamples))) {
    for (in_chunk = 0; in_chunk < chunk.size() && window.size() < window_n; ++in_chunk) {
      const auto c = static_cast<Eigen::Index>(in_chunk);
      window.push(chunk.t_s[in_chunk], chunk.gyro.col(c), chunk.accel.col(c));
    }
  }
  if (progress) progress(reader.fraction_read());
  if (window.size() < 2) throw_input_error(h.source, 0, "too few samples to navigate");
  const double t_first = window.t_s.front() - h.dt_s;  // start of the first interval
  GapWatch gaps(h, opt);
  gaps.check(window.t_s, 1, window.t_s.front());

  // Initial position and reference attitude.
  Geodetic pos0;
  if (opt.initial_position) {
    pos0 = *opt.initial_position;
  } else if (h.pos0) {
    pos0 = *h.pos0;
  } else if (ref != nullptr) {
    pos0 = ref->position_at(t_first);
  } else {
    throw_option_error("initial_position", fmt::format("'{}' states no position: give one "
                                                       "(--position LAT LON H) or a reference",
                                                       h.source));
  }
  std::optional<Attitude> ref_att = opt.reference_attitude;
  if (!ref_att && ref != nullptr && ref->has_attitude()) ref_att = ref->attitude_at(t_first);
  if (!ref_att) ref_att = h.att0;

  const auto every = std::max<std::size_t>(
      1, static_cast<std::size_t>(std::llround(opt.output_interval_s / h.dt_s)));
  const std::size_t limit =
      opt.max_duration_s > 0.0 ? static_cast<std::size_t>(std::llround(opt.max_duration_s / h.dt_s))
                               : 0;

  // Alignment per set on its own compensation of the window, then the start of navigation.
  std::vector<std::size_t> begin(sets.size());
  tbb::parallel_for(std::size_t{0}, sets.size(), [&](std::size_t i) {
    NavigateResult r;
    r.initial_position = pos0;
    r.trajectory.set_source(h.source);
    r.alignment = align(runs[i].window(h, window), pos0, opt.alignment, ref_att);
    NavState s;
    s.t_s = r.alignment.samples > 0 ? window.t_s[r.alignment.samples - 1] : t_first;
    s.q_bn = r.alignment.q_bn;
    s.pos = pos0;
    if (opt.alignment.method == AlignmentMethod::reference) {
      if (ref != nullptr && ref->has_velocity() && ref->size() > 1) {
        s.vel_enu_mps = ref->velocity_at(t_first);
      } else if (h.vel0_enu) {
        s.vel_enu_mps = *h.vel0_enu;
      }
    }
    r.error_reference =
        ref != nullptr ? (ref->source().empty() ? "reference" : ref->source()) : "start position";
    begin[i] = r.alignment.samples;
    runs[i].start(std::move(r), s, opt, ref, every, limit, i, &sink);
  });

  // Navigation: the rest of the window, then the stream chunk by chunk.
  tbb::parallel_for(std::size_t{0}, sets.size(), [&](std::size_t i) {
    for (std::size_t k = begin[i]; k < window.size(); ++k) {
      const auto c = static_cast<Eigen::Index>(k);
      runs[i].step(k > 0 ? window.t_s[k - 1] : t_first, window.t_s[k], window.gyro.col(c),
                   window.accel.col(c), h.dt_s, k == 0);
    }
  });
  double t_last = window.t_s.back();
  auto all_done = [&] {
    return std::all_of(runs.begin(), runs.end(), [](const SetRun& r) { return r.done(); });
  };
  auto feed = [&](std::size_t from) {
    const double t0 = t_last;
    gaps.check(chunk.t_s, from, t0);
    tbb::parallel_for(std::size_t{0}, runs.size(), [&](std::size_t i) {
      double tp = t0;
      for (std::size_t k = from; k < chunk.size(); ++k) {
        const auto c = static_cast<Eigen::Index>(k);
        runs[i].step(tp, chunk.t_s[k], chunk.gyro.col(c), chunk.accel.col(c), h.dt_s, false);
        tp = chunk.t_s[k];
      }
    });
    if (chunk.size() > from) t_last = chunk.t_s.back();
  };
  if (more && in_chunk < chunk.size()) feed(in_chunk);
  while (more && !all_done() && (more = reader.read(chunk, kImuChunkSamples))) {
    feed(0);
    if (progress) progress(reader.fraction_read());
  }
  if (progress) progress(1.0);

  std::vector<NavigateResult> out;
  out.reserve(runs.size());
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  for (auto& r : runs) {
    out.push_back(r.finish());
    out.back().wall_s = wall;
    gaps.fill(out.back());
    if (out.back().samples == 0) {
      // "final error 0.00 m" after navigating nothing would be a silent wrong answer.
      throw_input_error(h.source, 0,
                        fmt::format("no samples are left to navigate after the {} s alignment "
                                    "(shorten --align or give a longer log)",
                                    opt.alignment.align_s));
    }
  }
  return out;
}

NavigateResult navigate(const RawImuLog& log, const Coefficients* gyro,
                        const NavigateOptions& options, const TrajectoryLog* reference) {
  const auto reader = memory_imu_reader(log);
  std::optional<ImuCoefficients> c;
  if (gyro != nullptr) c = ImuCoefficients{*gyro, std::nullopt};
  return std::move(navigate_stream(*reader, {c ? &*c : nullptr}, options, reference).front());
}

NavigateResult navigate(const ImuLog& log, const NavigateOptions& options,
                        const TrajectoryLog* reference) {
  if (!log.has_accel()) throw_input_error(log.source, 0, "navigation needs accelerometer data");
  return navigate(raw_from_imu_log(log), nullptr, options, reference);
}

std::vector<NavigateResult> navigate_each(const RawImuLog& log,
                                          const std::vector<ImuCoefficients>& sets,
                                          const NavigateOptions& options,
                                          const TrajectoryLog* reference) {
  std::vector<const ImuCoefficients*> p;
  for (const auto& c : sets) p.push_back(&c);
  const auto reader = memory_imu_reader(log);
  return navigate_stream(*reader, p, options, reference);
}

std::vector<NavigateResult> navigate_each(const RawImuLog& log,
                                          const std::vector<Coefficients>& sets,
                                          const NavigateOptions& options,
                                          const TrajectoryLog* reference) {
  std::vector<ImuCoefficients> imu;
  for (const auto& c : sets) imu.push_back({c, std::nullopt});
  return navigate_each(log, imu, options, reference);
}

}  // namespace fogcal::nav
