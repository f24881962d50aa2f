#include "fogcal/report/figure.hpp"

#include <cstdlib>
#include <fstream>

#include <fmt/format.h>

#include "fogcal/core/error.hpp"
#include "fogcal/core/output_file.hpp"

namespace fogcal::report {

namespace fs = std::filesystem;

bool gnuplot_available() {
  return std::system("gnuplot --version > /dev/null 2>&1") == 0;
}

namespace {

std::string quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'')
      out += "'\\''";
    else
      out += c;
  }
  return out + "'";
}

}  // namespace

void write_figure(const Figure& fig, const fs::path& stem, bool force) {
  fs::path csv = stem, gp = stem, png = stem;
  csv += ".csv";
  gp += ".gp";
  png += ".png";
  check_output_path(csv, force);
  check_output_path(gp, force);
  check_output_path(png, force);
  if (fig.series.empty()) throw InputError(fmt::format("figure '{}': no series", fig.title));

  // CSV: one x,y column pair per series, rows padded with empty fields.
  std::size_t rows = 0;
  std::string text;
  for (std::size_t s = 0; s < fig.series.size(); ++s) {
    const Series& ser = fig.series[s];
    if (ser.x.size() != ser.y.size()) {
      throw InputError(fmt::format("figure '{}': series '{}' has {} x and {} y values", fig.title,
                                   ser.name, ser.x.size(), ser.y.size()));
    }
    rows = std::max(rows, ser.x.size());
    text += fmt::format("{}{}:x,{}:y", s ? "," : "", ser.name, ser.name);
  }
  text += "\n";
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t s = 0; s < fig.series.size(); ++s) {
      const Series& ser = fig.series[s];
      if (s) text += ",";
      if (r < ser.x.size())
        text += fmt::format("{:.10g},{:.10g}", ser.x[r], ser.y[r]);
      else
        text += ",";
    }
    text += "\n";
  }
  write_text_file(csv, text, force);

  std::string script;
  script += fmt::format("set terminal pngcairo size {},{} enhanced font 'Sans,10'\n", fig.width_px,
                        fig.height_px);
  script += fmt::format("set output {}\n", quote(png.filename().string()));
  script += "set datafile separator ','\nset key outside right top\nset grid\n";
  script += fmt::format("set title {}\nset xlabel {}\nset ylabel {}\n", quote(fig.title),
                        quote(fig.xlabel), quote(fig.ylabel));
  if (fig.log_y) script += "set logscale y\nset format y '10^{%L}'\n";
  if (fig.equal_axes) script += "set size ratio -1\n";
  for (const auto& c : fig.extra_commands) script += c + "\n";
  script += "plot ";
  for (std::size_t s = 0; s < fig.series.size(); ++s) {
    script += fmt::format("{}{} using {}:{} skip 1 with {} lw 1.5 title {}", s ? ", \\\n     " : "",
                          quote(csv.filename().string()), 2 * s + 1, 2 * s + 2, fig.series[s].style,
                          quote(fig.series[s].name));
  }
  script += "\n";
  write_text_file(gp, script, force);

  const fs::path dir = stem.parent_path().empty() ? fs::path(".") : stem.parent_path();
  const std::string cmd =
      fmt::format("cd {} && gnuplot {} 2> {}.err", shell_quote(dir.string()),
                  shell_quote(gp.filename().string()), shell_quote(png.filename().string()));
  const int rc = std::system(cmd.c_str());
  fs::path err = png;
  err += ".err";
  std::string err_text;
  std::error_code ec;
  if (fs::exists(err, ec)) {
    std::ifstream in(err);
    std::getline(in, err_text, '\0');
    fs::remove(err, ec);
  }
  if (rc != 0 || !fs::exists(png, ec)) {
    throw InputError(fmt::format("{}: gnuplot failed (is gnuplot installed? `make deps`): {}",
                                 png.string(), err_text));
  }
}

}  // namespace fogcal::report
