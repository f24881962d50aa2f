#include "cli_options.hpp"

#include <algorithm>
#include <array>
#include <cstdio>

#include <fmt/format.h>

#include "fogcal/core/error.hpp"
#include "fogcal/core/output_file.hpp"
#include "fogcal/noise/noise_model_file.hpp"
#include "fogcal/report/figure.hpp"

namespace fogcal::cli {

void require_gnuplot() {
  if (!report::gnuplot_available()) {
    throw InputError("a plot needs gnuplot on PATH (`make deps` installs gnuplot-nox)");
  }
}

void declare_outputs(const std::vector<std::string>& files, const std::vector<std::string>& figures,
                     bool force) {
  std::vector<std::filesystem::path> paths;
  for (const std::string& f : files) {
    if (!f.empty()) paths.emplace_back(f);
  }
  bool plots = false;
  for (const std::string& f : figures) {
    if (f.empty()) continue;
    const report::FigureFiles ff = report::figure_files(f);
    paths.insert(paths.end(), {ff.image, ff.csv, ff.script});
    plots = true;
  }
  if (plots) require_gnuplot();
  if (OutputTransaction* tx = OutputTransaction::active()) {
    tx->declare(paths, force, "outputs of this command");
  } else {
    for (const auto& p : paths) check_output_path(p, force);
  }
}

CLI::Option* add_position_option(CLI::App& app, const std::string& name,
                                 std::optional<Geodetic>& target, const std::string& help) {
  return app
      .add_option_function<std::vector<double>>(
          name,
          [&target](const std::vector<double>& v) {
            target = Geodetic::from_degrees(v.at(0), v.at(1), v.at(2));
          },
          help)
      ->delimiter(',')
      ->expected(3);
}

int& exit_code() {
  static int code = 0;
  return code;
}

void print_warnings(const std::vector<std::string>& warnings,
                    const std::vector<std::string>& advisories) {
  std::fflush(stdout);
  for (const std::string& w : warnings) fmt::print(stderr, "warning: {}\n", w);
  for (const std::string& w : advisories) fmt::print(stderr, "warning (advice): {}\n", w);
}

void NoiseFlags::add(CLI::App& app, const std::string& what) {
  app.add_option("--noise", file,
                 "Gyro noise model JSON (e.g. written by `fogcal allan --json`) " + what +
                     "; overrides the datasheet flags below")
      ->check(CLI::ExistingFile);
  app.add_option("--arw", arw_deg_rth, "Angle random walk, deg/sqrt(h), " + what)
      ->capture_default_str();
  app.add_option("--bias-instability", bias_instability_dph,
                 "Bias instability B, deg/h (flicker: Allan floor 0.664 B), " + what)
      ->capture_default_str();
  add_enum(app, "--bias-model", bias_model, kBiasModelNames,
           "Bias instability as flicker noise, or as one Gauss-Markov process of --bias-corr");
  app.add_option("--bias-corr", bias_corr_s,
                 "Correlation time of the Gauss-Markov bias (--bias-model gauss-markov), s")
      ->capture_default_str();
  app.add_option("--rrw", rrw_dph_rth, "Rate random walk, (deg/h)/sqrt(h)")->capture_default_str();
  app.add_option("--sf-jitter", sf_jitter_ppm, "Scale-factor jitter per position, ppm")
      ->capture_default_str();
}

namespace {

/// The flags that describe the noise without a file (--sf-jitter applies with a file too).
constexpr std::array<const char*, 5> kDatasheetNoiseFlags = {
    "--arw", "--bias-instability", "--bias-model", "--bias-corr", "--rrw"};

}  // namespace

GyroNoiseOptions NoiseFlags::options(const CLI::App& app) const {
  GyroNoiseOptions n;
  if (!file.empty()) {
    for (const char* f : kDatasheetNoiseFlags) {
      if (app.count(f) > 0) {
        throw_option_error(f, "give either --noise FILE or the datasheet flags, not both");
      }
    }
    n = GyroNoiseOptions::from_model(noise::read_noise_model(file));
  } else {
    n = GyroNoiseOptions::datasheet(arw_deg_rth, bias_instability_dph, bias_model, bias_corr_s,
                                    rrw_dph_rth);
  }
  n.sf_jitter_ppm = sf_jitter_ppm;
  n.validate();
  return n;
}

bool NoiseFlags::given(const CLI::App& app) const {
  if (app.count("--noise") > 0 || app.count("--sf-jitter") > 0) return true;
  return std::any_of(kDatasheetNoiseFlags.begin(), kDatasheetNoiseFlags.end(),
                     [&app](const char* f) { return app.count(f) > 0; });
}

}  // namespace fogcal::cli
