// Option binding shared by the sub-commands: enum flags whose choices come from the library's
// own tables, the gyro noise flags (one set of defaults: GyroNoiseOptions) and the exit code a
// command asks main to return.
#pragma once

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "fogcal/core/enum_names.hpp"
#include "fogcal/geo/geodetic.hpp"
#include "fogcal/io/static_data.hpp"
#include "fogcal/sim/gyro_noise.hpp"

namespace fogcal::cli {

/// The process exit code a command sets (0 unless it says otherwise; errors are main's).
int& exit_code();

/// Prints each warning on stderr as one `warning: ...` line (advisories too: advice that does not
/// fail --strict), after the progress line and apart from the results on stdout.
void print_warnings(const std::vector<std::string>& warnings,
                    const std::vector<std::string>& advisories = {});

/// Before any work, every output a command will write: plain files and figures (each figure
/// also writes its .csv and .gp). Each is checked (exists without --force, is an input, folder
/// missing), two naming one file are refused, a figure needs gnuplot. Empty names are skipped.
void declare_outputs(const std::vector<std::string>& files, const std::vector<std::string>& figures,
                     bool force);

/// InputError unless gnuplot is on PATH (every figure needs it).
void require_gnuplot();

/// An option bound to an enum, parsed and listed through the library's name table.
template <typename E, std::size_t N>
CLI::Option* add_enum(CLI::App& app, const std::string& name, E& target,
                      const EnumTable<E, N>& table, const std::string& help) {
  // Through a string: CLI11 2.1 would find the library's to_string(E) (a string_view) by ADL.
  return app
      .add_option_function<std::string>(
          name,
          [&target, &table, name](const std::string& s) { target = parse_enum(table, s, name); },
          help)
      ->check(CLI::IsMember(enum_names(table)))
      ->default_str(std::string(enum_name(table, target)));
}

/// A position option LAT_DEG LON_DEG H_M, converted once into `target`.
CLI::Option* add_position_option(CLI::App& app, const std::string& name,
                                 std::optional<Geodetic>& target, const std::string& help);

/// The gyro noise flags: --noise FILE (a noise model, e.g. from `fogcal allan`) or the
/// datasheet figures, defaults the paper's Table 4 sensor (GyroNoiseOptions).
struct NoiseFlags {
  std::string file;
  double arw_deg_rth = GyroNoiseOptions{}.arw_deg_rth();
  double bias_instability_dph = GyroNoiseOptions{}.bias_instability_dph();
  BiasModel bias_model = GyroNoiseOptions{}.bias_model();
  double bias_corr_s = 100.0;
  double rrw_dph_rth = 0.0;
  double sf_jitter_ppm = GyroNoiseOptions{}.sf_jitter_ppm;
  /// Registers the flags on `app`; `what` says what the noise is for in the help texts.
  void add(CLI::App& app, const std::string& what);
  /// The model the flags describe (InputError for a bad file, OptionError for bad values).
  GyroNoiseOptions options(const CLI::App& app) const;
  /// True when any of the noise flags was given on the command line.
  bool given(const CLI::App& app) const;
};

}  // namespace fogcal::cli
