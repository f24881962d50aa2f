#include "fogcal/calib/imu_calibration.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "fogcal/core/error.hpp"
#include "fogcal/core/numbers.hpp"
#include "fogcal/geo/earth.hpp"
#include "fogcal/geo/units.hpp"

#include "calib/detail/fit_check.hpp"
namespace fogcal::calib {

namespace {

constexpr double kOutlierSigma = 5.0;

nlohmann::ordered_json num(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

template <std::size_t N, typename Names>
nlohmann::ordered_json object_of(const std::array<double, N>& v, const Names& names) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (std::size_t i = 0; i < N; ++i) j[std::string(names[i])] = num(v[i]);
  return j;
}

constexpr std::array<std::string_view, 3> kSumNames = {"Egxy+Egyx", "Egxz+Egzx", "Egyz+Egzy"};

nlohmann::ordered_json spread_json(const CoefficientSpread& s, bool accel) {
  nlohmann::ordered_json j;
  j["gyro"] = object_of(s.gyro, kCoefficientNames);
  j["gyro_sums"] = object_of(s.gyro_sums, kSumNames);
  j["accel"] = accel ? object_of(s.accel, kAccelCoefficientNames) : nlohmann::ordered_json(nullptr);
  return j;
}

std::string names_of(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& n : v) {
    if (!s.empty()) s.push_back(' ');
    s.append(n);
  }
  return s;
}

double coefficient_at(const ImuCoefficients& c, int index) {
  if (index < kNumCoefficients) return c.gyro[index];
  return c.accel ? (*c.accel)[index - kNumCoefficients] : kNaN;
}

std::string coefficient_name(int index) {
  return std::string(
      index < kNumCoefficients
          ? kCoefficientNames[static_cast<std::size_t>(index)]
          : kAccelCoefficientNames[static_cast<std::size_t>(index - kNumCoefficients)]);
}

double spread_at(const CoefficientSpread& s, int index) {
  return index < kNumCoefficients ? s.gyro[static_cast<std::size_t>(index)]
                                  : s.accel[static_cast<std::size_t>(index - kNumCoefficients)];
}

// The unit a coefficient has in the coefficients file (gyro scale factors per the data's unit).
std::string raw_unit(int index, GyroUnit unit) {
  if (index < kNumCoefficients) {
    return index <= Kgz ? fmt::format("{}/(deg/h)", to_string(unit))
                        : std::string(coefficient_unit(index));
  }
  return std::string(accel_coefficient_unit(index - kNumCoefficients));
}

// A table cell " value |" ("—" when not determined).
std::string cell(double v) {
  return std::isfinite(v) ? fmt::format(" {:.3g} |", v) : std::string(" — |");
}

// Notes on what was held, and why.
void explain_held(const SourceSetAnalysis& a, bool has_accel, std::vector<std::string>& notes) {
  std::vector<std::string> anti, accel_e, quad, other;
  for (int i = 0; i < kNumImuParameters; ++i) {
    if (a.estimated[static_cast<std::size_t>(i)]) continue;
    const std::string n(imu_parameter_name(i));
    if (i >= 9 && i < 12) {
      anti.push_back(n);
    } else if (i >= kAccelOffset + Eayx && i <= kAccelOffset + Eazy) {
      accel_e.push_back(n);
    } else if (i >= kAccelOffset + K2ax) {
      quad.push_back(n);
    } else if (i < kAccelOffset || has_accel) {
      other.push_back(n);
    }
  }
  if (!anti.empty()) {
    notes.push_back(fmt::format(
        "{} held at the preset: {} cannot see a rotation of the gyro triad (only the sums "
        "Egij+Egji are estimated); the vertical or rotation sources reference the gyro to the "
        "accelerometer frame",
        names_of(anti), a.sources.name()));
  }
  if (!accel_e.empty() && has_accel) {
    notes.push_back(fmt::format(
        "{} held at the preset: the gravity norm alone does not determine the accelerometer "
        "misalignments on this schedule (gravity along body axes only moves |f| to second "
        "order); the vertical and rotation sources do",
        names_of(accel_e)));
  }
  if (!quad.empty() && has_accel) {
    notes.push_back(fmt::format(
        "{} held at the preset: these sources do not determine the quadratic terms on this "
        "schedule (with gravity +-g along an axis, K2 g^2 acts as one more bias; the rotation "
        "source separates them through the tilts the biases cause when the axis is horizontal)",
        names_of(quad)));
  }
  if (!other.empty()) {
    notes.push_back(
        fmt::format("{} held at the preset: the data determine them less well than "
                    "the prior does",
                    names_of(other)));
  }
}

// The span of the dwells' mean temperatures (when every dwell has one), and the warning when it
// exceeds `span_warn_c`: the model has no temperature terms.
void report_temperatures(double span_warn_c, ImuCalibrationReport& r) {
  if (r.dwells.empty()) return;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const DwellDiagnostics& d : r.dwells) {
    if (!d.temp_c) return;
    lo = std::min(lo, *d.temp_c);
    hi = std::max(hi, *d.temp_c);
  }
  r.temp_range_c = std::make_pair(lo, hi);
  if (hi - lo > span_warn_c) {
    r.warnings.push_back(fmt::format(
        "the dwells span {:.3g} °C ({:.4g} .. {:.4g} °C, more than --temp-span-warn {:g} °C): the "
        "coefficients are a mixture over that range (fogcal does not model temperature terms "
        "yet)",
        hi - lo, lo, hi, span_warn_c));
  }
}

void check_units(const ImuDwellData& d, const ImuCoefficients& p, double gravity, double tol) {
  double gyro = 0.0, accel = 0.0;
  for (const ImuDwell& w : d.dwells) {
    gyro += w.gyro.norm();
    accel += w.accel.norm();
  }
  gyro /= d.size();
  accel /= d.size();
  const double k = (p.gyro[Kgx] + p.gyro[Kgy] + p.gyro[Kgz]) / 3.0;
  const double ratio = gyro / (k * wgs84::kEarthRateDph);
  if (std::abs(ratio - 1.0) > tol) {
    throw_input_error(
        d.source, 0,
        fmt::format("the gyro outputs' mean norm at the dwells, {:.6g} {}, is {:.4g} x K w_ie for "
                    "the preset's K = {:.6g}: expected 1 +- {} (a preset in other units, or "
                    "outputs in other units than declared: --gyro-unit); the data imply K = {:.6g}",
                    gyro, to_string(d.gyro_unit), ratio, k, tol, gyro / wgs84::kEarthRateDph));
  }
  if (d.has_accel && p.accel) {
    const double ka = ((*p.accel)[Kax] + (*p.accel)[Kay] + (*p.accel)[Kaz]) / 3.0;
    const double ra = accel / (ka * gravity);
    if (std::abs(ra - 1.0) > tol) {
      const double g_ratio = accel / (ka * gravity / units::kStandardGravity);
      throw_input_error(
          d.source, 0,
          fmt::format("the accelerometers' mean norm at the dwells, {:.6g}, is {:.4g} x gravity "
                      "({:.6g} m/s^2) for K_a = {:.6g}: expected 1 +- {}{}",
                      accel, ra, gravity, ka, tol,
                      std::abs(g_ratio - 1.0) <= tol
                          ? " (the outputs look like g: give --accel-unit g)"
                          : " (outputs in m/s^2 expected, or g with --accel-unit g)"));
    }
  }
}

// What the log offers a calibration, in words, for the message that refuses it: the dwells, the
// directions their verticals span, the turns between them.
std::string describe_geometry(const ImuProblem& problem, const ImuParameters& z0) {
  const ImuDwellData& d = problem.data();
  std::string s = fmt::format("{} dwell(s)", d.size());
  if (d.has_accel && d.size() > 0) {
    Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
    double widest = 0.0;
    const Eigen::Vector3d first = d.dwells.front().accel.normalized();
    for (const ImuDwell& w : d.dwells) {
      const Eigen::Vector3d u = w.accel.normalized();
      scatter += u * u.transpose();
      widest = std::max(widest, std::acos(std::clamp(u.dot(first), -1.0, 1.0)));
    }
    const Eigen::Vector3d ev =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter / d.size()).eigenvalues();
    // A direction counts when the verticals spread along it by more than ~5 degrees rms.
    const int spanned =
        static_cast<int>((ev.array() > std::pow(std::sin(5.0 * units::kDeg), 2)).count());
    s += fmt::format(
        " whose verticals span {} of 3 directions (at most {:.3g} deg from the "
        "first dwell's)",
        spanned, widest / units::kDeg);
  }
  double largest = 0.0;
  for (int k = 0; k < static_cast<int>(d.transitions.size()); ++k) {
    largest = std::max(largest, Eigen::AngleAxisd(problem.measured_turn(k, z0)).angle());
  }
  s += d.transitions.empty() ? std::string(", no turns between them")
                             : fmt::format(", {} turn(s) between them, the largest {:.3g} deg",
                                           d.transitions.size(), largest / units::kDeg);
  return s;
}

// A source set as --sources takes it: "norm,vertical,rotation".
std::string flag_list(const SourceSet& s) {
  std::string n = s.name();
  std::replace(n.begin(), n.end(), '+', ',');
  return n;
}

}  // namespace

ImuParameterFlags required_parameters(const SourceSet& s, bool has_accel) {
  ImuParameterFlags r{};
  for (int i = 0; i < kNumObservable; ++i) r[static_cast<std::size_t>(i)] = true;
  for (int i = kNumObservable; i < kNumCoefficients; ++i)
    r[static_cast<std::size_t>(i)] = s.needs_accel();
  if (has_accel) {
    for (int a = Kax; a <= azo; ++a) r[static_cast<std::size_t>(kAccelOffset + a)] = true;
    for (int a = Eayx; a <= Eazy; ++a)
      r[static_cast<std::size_t>(kAccelOffset + a)] = s.needs_accel();
  }
  return r;
}

void ImuCalibrationOptions::validate() const {
  if (sources.empty()) throw_option_error("sources", "no source: norm | vertical | rotation");
  if (site) require_in_range("site.lat_deg", site->lat_deg(), -90.0, 90.0);
  if (site) require_in_range("site.h_m", site->h_m, -1e4, 1e5);
  if (height_m) require_in_range("height_m", *height_m, -1e4, 1e5);
  if (preset) {
    preset->gyro.validate("preset");
    if (preset->accel) preset->accel->validate("preset");
  }
  solve.validate();
  dwells.validate();
  input.validate();
  require_in_range("units_tolerance", units_tolerance, 1e-3, 0.9);
  if (gravity_mps2) require_in_range("gravity", *gravity_mps2, 9.7, 9.9);
  require_in_range("horizon_h", horizon_h, 1e-3, 1e5);
  require_in_range("temp_span_warn", temp_span_warn_c, 0.0, 1e3);
}

ImuCoefficients default_imu_preset(const ImuDwellData& d) {
  ImuCoefficients c;
  double k = 1.0;
  if (d.gyro_unit == GyroUnit::counts) {
    double norm = 0.0;
    for (const ImuDwell& w : d.dwells) norm += w.gyro.norm();
    k = norm / d.size() / wgs84::kEarthRateDph;
  }
  c.gyro = Coefficients::ideal(k);
  if (d.has_accel) c.accel = AccelCoefficients::ideal();
  return c;
}

double display_value(int i, double v, double reference) {
  if (i < kNumCoefficients) {
    if (i <= Kgz) return 1e6 * v / reference;
    if (i <= wzo) return v;
    return v / units::kArcsec;
  }
  const int a = i - kNumCoefficients;
  if (a <= Kaz) return 1e6 * v / reference;
  if (a <= azo) return v / units::kMicroG;
  if (a <= Eazy) return v / units::kArcsec;
  return v * units::kStandardGravity * units::kStandardGravity / units::kMicroG;
}

std::string_view display_unit(int i) {
  if (i < kNumCoefficients) return i <= Kgz ? "ppm" : i <= wzo ? "deg/h" : "arcsec";
  const int a = i - kNumCoefficients;
  return a <= Kaz ? "ppm" : a <= azo ? "ug" : a <= Eazy ? "arcsec" : "ug/g^2";
}

ImuCalibrationReport calibrate_imu(const ImuDwellData& data, const ImuCalibrationOptions& o,
                                   const CalibrationProgress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  auto report = [&](double f) {
    if (progress) progress(f);
  };
  o.validate();
  data.check_consistent();
  ImuCalibrationReport r;
  r.source = data.source;
  r.unit = data.gyro_unit;
  r.has_accel = data.has_accel;
  r.sources = o.sources;
  r.dwells_count = data.size();
  r.transitions_count = static_cast<int>(data.transitions.size());
  // What the cutting dropped or split; dropped turns matter only to the rotation source.
  r.warnings = data.warnings;
  if (o.sources.rotation) {
    r.warnings.insert(r.warnings.end(), data.transition_warnings.begin(),
                      data.transition_warnings.end());
  }
  if (data.size() < o.dwells.min_dwells) {
    throw_input_error(
        data.source, 0,
        fmt::format("{} dwells; at least {} are needed", data.size(), o.dwells.min_dwells));
  }
  if (!data.has_accel && o.sources.needs_accel()) {
    throw_input_error(
        data.source, 0,
        fmt::format("no accelerometer data (the columns ax,ay,az): the sources {} need the "
                    "accelerometers' verticals; without them only the gyro's Earth-rate norm can "
                    "be used — give --sources norm for a gyro-only calibration (9 combinations)",
                    o.sources.name()));
  }
  if (o.sources.rotation && data.transitions.empty()) {
    throw_input_error(
        data.source, 0,
        data.transition_warnings.empty()
            ? std::string("the rotation source needs the samples of the transitions between "
                          "the dwells, and these data have none")
            : fmt::format("the rotation source has no turn left ({}); --sources norm,vertical "
                          "needs none",
                          data.transition_warnings.front()));
  }
  if (!o.site && !data.site) {
    throw_option_error("site", "the latitude of the site is needed (--lat): the log states none");
  }
  r.site = o.site.value_or(*data.site);
  if (o.height_m) r.site.h_m = *o.height_m;
  r.gravity_mps2 = o.gravity_mps2.value_or(normal_gravity(r.site));
  r.gravity_source =
      o.gravity_mps2 ? "measured (--gravity)" : "normal gravity (WGS84, Somigliana) at the site";
  r.preset_given = o.preset.has_value();
  r.preset = o.preset.value_or(default_imu_preset(data));
  if (data.has_accel && !r.preset.accel) r.preset.accel = AccelCoefficients::ideal();
  if (!data.has_accel) r.preset.accel.reset();
  if (!r.preset_given) {
    r.notes.push_back(
        fmt::format("no preset: started from ideal triads (gyro K = {:.6g} per "
                    "deg/h, no bias, no misalignment{})",
                    r.preset.gyro[Kgx], data.has_accel ? "; accelerometer K = 1" : ""));
    if (data.gyro_unit == GyroUnit::counts) {
      if (auto w = physical_rates_as_counts(r.preset.gyro[Kgx]))
        r.warnings.push_back(std::move(*w));
    }
  }
  check_units(data, r.preset, r.gravity_mps2, o.units_tolerance);
  const AccelCoefficients accel0 = r.preset.accel.value_or(AccelCoefficients::ideal());
  const ImuParameters z0 = imu_parameters(r.preset.gyro, accel0);
  const ImuProblem problem(data, r.site, z0, r.gravity_mps2);
  const ImuParameters half = o.solve.prior.half_widths(r.preset.gyro, accel0);
  report(0.05);

  // What the sources determine; the fit.
  r.observability = analyse_sources(problem, o.sources, z0, half, o.solve);
  const ImuParameterFlags required = required_parameters(o.sources, data.has_accel);
  r.partial = o.partial;
  // Refuses (or, with --partial, warns) when a required parameter is not determined; `at` is
  // the point of the analysis.
  std::size_t partial_warning = std::string::npos;
  auto judge_determination = [&](const ImuParameters& at) {
    r.undetermined.clear();
    for (int i = 0; i < kNumImuParameters; ++i) {
      const auto u = static_cast<std::size_t>(i);
      if (required[u] && !r.observability.estimated[u])
        r.undetermined.emplace_back(imu_parameter_name(i));
    }
    if (r.undetermined.empty()) return;
    const int n_required = static_cast<int>(std::count(required.begin(), required.end(), true));
    const std::string what = fmt::format(
        "the sources {} cannot determine {} of the {} parameters they must on these data ({}; "
        "rank {} of 24): {} has {}",
        o.sources.name(), r.undetermined.size(), n_required, names_of(r.undetermined),
        r.observability.rank, data.source.empty() ? std::string("the log") : std::string("it"),
        describe_geometry(problem, at));
    if (!o.partial) {
      // The sources' fault or the log's: would the richest sources these data allow do?
      SourceSet richest = SourceSet::only_norm();
      if (data.has_accel) richest = SourceSet::norm_vertical();
      if (data.has_accel && !data.transitions.empty()) richest = SourceSet::all();
      const SourceSetAnalysis best = analyse_sources(problem, richest, at, half, o.solve);
      bool richer_helps = !(richest == o.sources);
      for (int i = 0; i < kNumImuParameters && richer_helps; ++i) {
        const auto u = static_cast<std::size_t>(i);
        richer_helps = !(required[u] && !r.observability.estimated[u]) || best.estimated[u];
      }
      const std::string cure =
          richer_helps ? fmt::format(
                             ". On this log --sources {} determines them (a source sees only some "
                             "coefficients: docs/calibration.md)",
                             flag_list(richest))
                       : std::string(
                             ". A calibration needs the unit set down in attitudes that point "
                             "each axis up and down, with the turns between them logged "
                             "(docs/calibration.md)");
      throw_input_error(data.source, 0,
                        what + cure +
                            "; --partial estimates only what these data determine and holds the "
                            "rest at the preset");
    }
    std::string w = "--partial: " + what + "; these are held at the preset (" +
                    (r.preset_given ? "the --preset file" : "ideal triads") + ")";
    if (partial_warning == std::string::npos) {
      partial_warning = r.warnings.size();
      r.warnings.push_back(std::move(w));
    } else {
      r.warnings[partial_warning] = std::move(w);
    }
  };
  judge_determination(z0);
  report(0.1);
  auto solve = [&] {
    r.solution = solve_imu(problem, o.sources, z0, r.observability.estimated, o.solve, [&](int it) {
      report(0.1 + 0.6 * std::min(1.0, (it + 1.0) / o.solve.lm.max_iterations));
    });
  };
  solve();
  // What the data determine, judged again at the solution: the Jacobian moves with the estimate,
  // and a log that looks informative at the preset may not be at its own solution (a junk fit
  // far from the preset). What the solution's analysis does not determine is held, the fit
  // redone, and the verdict taken again, so that estimate, rank and ladder agree.
  for (int pass = 0; pass < 3; ++pass) {
    SourceSetAnalysis at = analyse_sources(problem, o.sources, r.solution.z, half, o.solve,
                                           &r.observability.estimated);
    if (at.estimated == r.observability.estimated) break;
    r.observability = std::move(at);
    judge_determination(r.solution.z);
    solve();
  }
  explain_held(r.observability, data.has_accel, r.notes);
  r.std = r.solution.std;
  if (r.observability.estimated[3] && r.observability.estimated[4] &&
      r.observability.estimated[5]) {
    r.gyro_bias = gyro_bias_figures(problem, o.sources, z0, r.solution, r.observability.estimated,
                                    o.solve, o.horizon_h);
  }
  r.estimate.gyro = r.solution.gyro;
  if (data.has_accel) r.estimate.accel = r.solution.accel;
  report(0.7);

  // The information ladder at the estimate.
  if (o.ladder) {
    std::vector<SourceSet> sets{SourceSet::only_norm()};
    if (data.has_accel) sets.push_back(SourceSet::norm_vertical());
    if (data.has_accel && !data.transitions.empty()) sets.push_back(SourceSet::all());
    // One parameter set for every rung: what the richest source set determines on these data.
    try {
      // (The fit's own selection when it used the richest set: the ladder then agrees with it.)
      r.ladder_parameters =
          analyse_sources(problem, sets.back(), r.solution.z, half, o.solve,
                          sets.back() == o.sources ? &r.observability.estimated : nullptr)
              .estimated;
      for (const SourceSet& s : sets) {
        r.ladder.push_back(
            ladder_rung(problem, s, r.solution.z, half, r.ladder_parameters, o.solve));
      }
    } catch (const InputError& e) {
      r.ladder.clear();
      r.warnings.push_back(fmt::format("no information ladder: {}", e.what()));
    }
  }
  report(0.9);

  // Diagnostics: every dwell and transition against its own noise, at the estimate.
  const SourceSet diag = data.has_accel ? SourceSet::all() : SourceSet::only_norm();
  Eigen::VectorXd res;
  problem.evaluate(diag, r.solution.z, res);
  const Eigen::MatrixXd cov =
      problem.residual_covariance(diag, r.solution.z, o.solve.lm.noise, o.solve.accel_noise);
  const int m = data.size();
  const int rows_accel = data.has_accel ? m : 0;
  for (int k = 0; k < m; ++k) {
    const ImuDwell& w = data.dwells[static_cast<std::size_t>(k)];
    DwellDiagnostics d;
    d.label = w.label;
    d.start_s = w.start_s;
    d.dwell_s = w.dwell_s;
    d.norm_dph = res[rows_accel + k];
    d.temp_c = w.temp_c;
    if (data.has_accel) {
      d.up = compensate_accel(r.solution.accel, w.accel).normalized();
      d.accel_norm_ug = res[k] / units::kMicroG;
      d.accel_norm_sigma = std::sqrt(cov(k, k)) / units::kMicroG;
      d.vertical_dph = res[rows_accel + m + k];
      if (std::abs(d.accel_norm_ug) > kOutlierSigma * d.accel_norm_sigma) {
        r.warnings.push_back(fmt::format(
            "dwell {} (t = {:.1f} s): the accelerometers' norm misses gravity by {:.3g} ug, "
            "{:.1f} sigma: did the unit move or settle during the dwell?",
            d.label, d.start_s, d.accel_norm_ug, std::abs(d.accel_norm_ug) / d.accel_norm_sigma));
      }
    }
    r.dwells.push_back(d);
  }
  for (int k = 0; k < r.transitions_count && data.has_accel; ++k) {
    const ImuTransition& t = data.transitions[static_cast<std::size_t>(k)];
    TransitionDiagnostics d;
    d.from = data.dwells[static_cast<std::size_t>(t.from)].label;
    d.to = data.dwells[static_cast<std::size_t>(t.from + 1)].label;
    d.start_s = t.start_s;
    d.duration_s = t.duration_s();
    const Eigen::AngleAxisd aa(problem.measured_turn(k, r.solution.z));
    d.angle_deg = aa.angle() / units::kDeg;
    d.axis = aa.axis();
    const int row = 3 * m + 2 * k;
    const Eigen::Vector2d e = res.segment<2>(row);
    const Eigen::Matrix2d c = cov.block<2, 2>(row, row);
    d.tilt_arcsec = e.norm() / units::kArcsec;
    d.sigma_arcsec = std::sqrt(c.trace()) / units::kArcsec;
    const double d2 = e.dot(c.ldlt().solve(e));
    // Only a source the fit uses can be judged: without the rotation source no turn is used.
    if (o.sources.rotation && d2 > kOutlierSigma * kOutlierSigma) {
      r.warnings.push_back(fmt::format(
          "transition {} -> {} (t = {:.1f} s): the carried vertical misses the measured one by "
          "{:.3g} arcsec, {:.1f} sigma: motion lost (a gap, a shock, a spike) or a dwell that "
          "was not static",
          d.from, d.to, d.start_s, d.tilt_arcsec, std::sqrt(d2)));
    }
    r.transitions.push_back(d);
  }
  report_temperatures(o.temp_span_warn_c, r);

  // The answer's checks.
  r.termination = Termination::converged;
  if (auto w = detail::poor_fit_warning(r.solution.reduced_chi2,
                                        "give the sensors' noise: --noise N.json from `fogcal "
                                        "allan`, or the datasheet flags")) {
    r.termination = Termination::poor_fit;
    r.warnings.push_back(std::move(*w));
  }
  if (auto w = detail::pessimistic_noise_advice(r.solution.reduced_chi2,
                                                "give the sensors' measured noise: --noise "
                                                "N.json from `fogcal allan`")) {
    r.advisories.push_back(std::move(*w));
  }
  if (!r.solution.converged) {
    r.termination = Termination::not_converged;
    r.warnings.push_back("least squares did not converge (" + r.solution.termination + ")");
  }
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  report(1.0);
  return r;
}

ImuCalibrationReport calibrate_imu_file(const std::filesystem::path& path,
                                        const ImuCalibrationOptions& o,
                                        const CalibrationProgress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  o.validate();
  if (progress) progress(0.0);
  const ImuSamples log = load_imu_samples(path, o.input);
  if (progress) progress(0.4);
  const ImuDwellData data = extract_imu_dwells(log, o.dwells);
  ImuCalibrationReport r = calibrate_imu(data, o, [&](double f) {
    if (progress) progress(0.45 + 0.55 * f);
  });
  r.format = log.format;
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

nlohmann::ordered_json ImuCalibrationReport::to_json() const {
  nlohmann::ordered_json j;
  j["input"] = source;
  j["format"] = format;
  j["gyro_unit"] = std::string(to_string(unit));
  j["sources"] = nlohmann::ordered_json::array();
  if (sources.norm) j["sources"].push_back("norm");
  if (sources.vertical) j["sources"].push_back("vertical");
  if (sources.rotation) j["sources"].push_back("rotation");
  j["termination"] = std::string(enum_name(kTerminationNames, termination));
  j["warnings"] = warnings;
  j["advisories"] = advisories;
  j["notes"] = notes;
  j["partial"] = partial;
  j["undetermined"] = undetermined;
  j["gyro"] = estimate.gyro;
  j["accel"] =
      estimate.accel ? nlohmann::ordered_json(*estimate.accel) : nlohmann::ordered_json(nullptr);
  j["std"] = spread_json(std, has_accel);
  if (gyro_bias) j["gyro_bias"] = gyro_bias_json(*gyro_bias);
  auto analysis_json = [&](const SourceSetAnalysis& a) {
    nlohmann::ordered_json o;
    o["rank"] = a.rank;
    o["gyro_rank"] = a.gyro_rank;
    o["accel_rank"] =
        has_accel ? nlohmann::ordered_json(a.accel_rank) : nlohmann::ordered_json(nullptr);
    o["residuals"] = a.residuals;
    o["held"] = a.held();
    std::vector<double> sv(a.singular_values.data(),
                           a.singular_values.data() + a.singular_values.size());
    o["singular_values"] = sv;
    return o;
  };
  nlohmann::ordered_json obs = analysis_json(observability);
  obs["sources"] = sources.name();
  obs["parameters"] = nlohmann::ordered_json::array();
  for (int i = 0; i < kNumImuParameters; ++i)
    obs["parameters"].push_back(std::string(imu_parameter_name(i)));
  obs["threshold"] =
      "a parameter is estimated when a change of one prior half-width moves the "
      "whitened residuals by >= determination_threshold standard deviations; the "
      "rank counts the singular values of that scaled Jacobian above it";
  nlohmann::ordered_json by_set = nlohmann::ordered_json::object();
  nlohmann::ordered_json crlb = nlohmann::ordered_json::object();
  for (const SourceSetAnalysis& a : ladder) {
    by_set[a.sources.name()] = analysis_json(a);
    crlb[a.sources.name()] = spread_json(a.bound, has_accel);
  }
  obs["by_sources"] = by_set;
  j["observable"] = obs;
  crlb["parameters"] = nlohmann::ordered_json::array();
  for (int i = 0; i < kNumImuParameters; ++i) {
    if (ladder_parameters[static_cast<std::size_t>(i)])
      crlb["parameters"].push_back(std::string(imu_parameter_name(i)));
  }
  crlb["footnote"] = ladder_footnote();
  crlb["note"] =
      "Cramér-Rao bound (1 sigma) of each source set on these data at the estimate, "
      "for the same parameter set (crlb.parameters) in every set; null: not determined by that set "
      "(individual Egij under the norm: only the "
      "sums)";
  j["crlb"] = crlb;
  nlohmann::ordered_json units_j;
  for (int i = 0; i < kNumImuParameters; ++i)
    units_j[i < kNumCoefficients ? "gyro" : "accel"][coefficient_name(i)] = raw_unit(i, unit);
  j["coefficient_units"] = units_j;
  j["site"] = {{"lat_deg", site.lat_deg()},
               {"h_m", site.h_m},
               {"gravity_mps2", gravity_mps2},
               {"gravity_source", gravity_source}};
  j["preset"] = fogcal::to_json(preset);
  j["preset_given"] = preset_given;
  j["lm"] = {{"iterations", solution.iterations},     {"evaluations", solution.evaluations},
             {"initial_cost", solution.initial_cost}, {"final_cost", solution.final_cost},
             {"reduced_chi2", solution.reduced_chi2}, {"converged", solution.converged},
             {"termination", solution.termination}};
  nlohmann::ordered_json dj = nlohmann::ordered_json::array();
  for (const DwellDiagnostics& d : dwells) {
    nlohmann::ordered_json o = {{"label", d.label},
                                {"start_s", d.start_s},
                                {"dwell_s", d.dwell_s},
                                {"norm_residual_dph", d.norm_dph}};
    o["temp_c"] = d.temp_c ? nlohmann::ordered_json(*d.temp_c) : nlohmann::ordered_json(nullptr);
    if (has_accel) {
      o["up"] = {d.up[0], d.up[1], d.up[2]};
      o["accel_norm_residual_ug"] = d.accel_norm_ug;
      o["accel_norm_sigma_ug"] = d.accel_norm_sigma;
      o["vertical_residual_dph"] = d.vertical_dph;
    }
    dj.push_back(o);
  }
  j["dwells"] = dj;
  j["temp_range_c"] = temp_range_c
                          ? nlohmann::ordered_json{temp_range_c->first, temp_range_c->second}
                          : nlohmann::ordered_json(nullptr);
  nlohmann::ordered_json tj = nlohmann::ordered_json::array();
  for (const TransitionDiagnostics& t : transitions) {
    tj.push_back({{"from", t.from},
                  {"to", t.to},
                  {"start_s", t.start_s},
                  {"duration_s", t.duration_s},
                  {"angle_deg", t.angle_deg},
                  {"axis", {t.axis[0], t.axis[1], t.axis[2]}},
                  {"tilt_arcsec", t.tilt_arcsec},
                  {"sigma_arcsec", t.sigma_arcsec}});
  }
  j["transitions"] = tj;
  j["wall_s"] = wall_s;
  return j;
}

std::string ImuCalibrationReport::ladder_table() const {
  if (ladder.empty()) return {};
  std::string s = "| coefficient | unit |";
  for (const auto& a : ladder) s += fmt::format(" {} |", a.sources.name());
  s += "\n|---|---|";
  for (std::size_t i = 0; i < ladder.size(); ++i) s += "---|";
  s += "\n";
  const int n = has_accel ? kNumImuParameters : kNumCoefficients;
  for (int i = 0; i < n; ++i) {
    const double ref = coefficient_at(estimate, i);
    s += fmt::format("| {} | {} |", coefficient_name(i), display_unit(i));
    for (const auto& a : ladder) s += cell(display_value(i, spread_at(a.bound, i), ref));
    s += "\n";
    if (i == Egzy) {
      for (std::size_t p = 0; p < 3; ++p) {
        s += fmt::format("| {} | arcsec |", kSumNames[p]);
        for (const auto& a : ladder) s += cell(a.bound.gyro_sums[p] / units::kArcsec);
        s += "\n";
      }
    }
  }
  return s;
}

std::string ImuCalibrationReport::ladder_footnote() const {
  if (ladder.empty()) return {};
  std::vector<std::string> fixed, outside;
  for (int i = 0; i < kNumImuParameters; ++i) {
    if (i >= kAccelOffset && !has_accel) continue;
    (ladder_parameters[static_cast<std::size_t>(i)] ? fixed : outside)
        .emplace_back(imu_parameter_name(i));
  }
  std::string s = fmt::format(
      "Every rung estimates the same {} parameters — those {} determines on these data{} — so "
      "the rungs differ in information, not in model. — : not determined by that source set "
      "(its bound is beyond the prior, or only a combination with another parameter is seen).\n",
      fixed.size(), ladder.back().sources.name(),
      outside.empty() ? std::string()
                      : fmt::format(" (held at the preset: {})", names_of(outside)));
  for (const SourceSetAnalysis& a : ladder) {
    std::vector<std::string> undetermined;
    for (int i = 0; i < kNumImuParameters; ++i) {
      const auto u = static_cast<std::size_t>(i);
      if (ladder_parameters[u] && !a.estimated[u]) undetermined.emplace_back(imu_parameter_name(i));
    }
    s += fmt::format(
        "- {}: determines {} of {}{}\n", a.sources.name(), fixed.size() - undetermined.size(),
        fixed.size(),
        undetermined.empty() ? std::string() : fmt::format("; not: {}", names_of(undetermined)));
  }
  if (has_accel) {
    s += "The gravity norm gives each accelerometer axis its scale factor and (K2 held) its "
         "offset; the "
         "misalignments Eayx Eazx Eazy only when gravity takes directions off the body axes (at "
         "the cube's 24 attitudes |f| moves by them to second order only), and K2 only when an "
         "axis sees more than one size of |f_i| (at +-g, K2 g^2 is one more bias, so with K2 in "
         "the set the norm sees a_0 + K2 g^2, not a_0). The gyro's Earth-rate norm gives Kg, w0 "
         "and the sums Egij+Egji; the vertical references the gyro triad to the accelerometer "
         "frame (all 12) and fixes the accelerometer misalignments; the rotations add the scale "
         "factors' and misalignments' information of the 90 degree turns and separate K2 from "
         "the biases (a bias tilts the measured vertical when its axis is horizontal).\n";
  }
  return s;
}

std::string ImuCalibrationReport::brief_report() const {
  std::string s = fmt::format(
      "fogcal calibrate {} — sources {} ({} dwells, {} transitions, {:.4f} deg N, gravity "
      "{:.6f} m/s^2)\n\n",
      source, sources.name(), dwells_count, transitions_count, site.lat_deg(), gravity_mps2);
  s += "| coef | preset | estimate | raw unit | change | std | bound | unit |\n"
       "|---|---|---|---|---|---|---|---|\n";
  const int n = has_accel ? kNumImuParameters : kNumCoefficients;
  const SourceSetAnalysis* used = nullptr;
  for (const auto& a : ladder) {
    if (a.sources == sources) used = &a;
  }
  for (int i = 0; i < n; ++i) {
    const double p = coefficient_at(preset, i), e = coefficient_at(estimate, i);
    const double change = (i <= Kgz || (i >= kNumCoefficients && i - kNumCoefficients <= Kaz))
                              ? 1e6 * (e / p - 1.0)
                              : display_value(i, e - p, p);
    const double sd =
        i < kNumCoefficients ? std.gyro_gauge[static_cast<std::size_t>(i)] : spread_at(std, i);
    const double bound = used ? spread_at(used->bound, i) : kNaN;
    s += fmt::format("| {} | {:.10g} | {:.10g} | {} | {:+.4g} |{}{} {} |\n", coefficient_name(i), p,
                     e, raw_unit(i, unit), change, cell(display_value(i, sd, e)),
                     cell(display_value(i, bound, e)), display_unit(i));
  }
  if (gyro_bias) {
    const GyroBiasFigures& b = *gyro_bias;
    s += fmt::format(
        "\nGyro bias, 1 sigma, deg/h (wxo / wyo / wzo):\n"
        "- against the bias averaged over this {:.3g} h experiment (what the calibration "
        "achieved): {:.2g} / {:.2g} / {:.2g}\n"
        "- wander: the bias averaged over the {:g} h after the experiment, against that "
        "average (noise model; flicker band {:g} .. {:g} s): {:.2g} / {:.2g} / {:.2g}\n"
        "- against one constant bias for ever (the table's std; under flicker it depends on "
        "the band's {:g} s): {:.2g} / {:.2g} / {:.2g}\n",
        b.experiment_h, b.vs_experiment_dph[0], b.vs_experiment_dph[1], b.vs_experiment_dph[2],
        b.horizon_h, b.band.tau_min_s, b.band.tau_max_s, b.wander_dph[0], b.wander_dph[1],
        b.wander_dph[2], b.band.tau_max_s, b.vs_constant_dph[0], b.vs_constant_dph[1],
        b.vs_constant_dph[2]);
  }
  s += "\n(preset and estimate in the raw unit, as in the coefficients file; change, std and bound "
       "in the unit column (a scale factor's change as ppm of the preset, its std and bound as ppm "
       "of the estimate); std from (J^T C^-1 J)^-1 at the "
       "solution, bound: Cramér-Rao of the sources used; — : held or not determined)\n";
  if (!ladder.empty()) {
    s += "\nInformation ladder — Cramér-Rao bound (1 sigma) per source set on these data:\n\n";
    s += ladder_table();
    s += '\n';
    s += ladder_footnote();
  }
  s += fmt::format(
      "\nobservability ({}): rank {} of 24 (gyro {} of 12{}); {}\n", sources.name(),
      observability.rank, observability.gyro_rank,
      has_accel ? fmt::format(", accelerometer {} of 12", observability.accel_rank) : std::string(),
      observability.held().empty() ? std::string("every coefficient estimated")
                                   : "held: " + names_of(observability.held()));
  s += fmt::format("{}; {:.3f} s\n", solution.summary(), wall_s);
  s += fmt::format("termination: {}\n", enum_name(kTerminationNames, termination));
  if (temp_range_c) {
    s += fmt::format("temperature: {:.1f} .. {:.1f} °C over the dwells (span {:.2g} °C)\n",
                     temp_range_c->first, temp_range_c->second,
                     temp_range_c->second - temp_range_c->first);
  }
  for (const auto& note : notes) s += "note: " + note + "\n";
  return s;
}

}  // namespace fogcal::calib
