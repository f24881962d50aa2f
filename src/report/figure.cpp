#include "fogcal/report/figure.hpp"

#include <sys/resource.h>
#include <sys/statvfs.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <memory>

#include <fmt/format.h>

#include "fogcal/core/error.hpp"
#include "fogcal/core/output_file.hpp"
#include "fogcal/core/quantile.hpp"

namespace fogcal::report {

namespace fs = std::filesystem;

BoxSummary box_summary(std::vector<double> v) {
  BoxSummary b;
  if (v.empty()) return b;
  std::sort(v.begin(), v.end());
  b.q1 = sorted_quantile(v, 0.25);
  b.median = sorted_quantile(v, 0.5);
  b.q3 = sorted_quantile(v, 0.75);
  const double reach = 1.5 * (b.q3 - b.q1);
  b.whisker_low = b.q1;
  b.whisker_high = b.q3;
  for (double x : v) {
    if (x >= b.q1 - reach) b.whisker_low = std::min(b.whisker_low, x);
    if (x <= b.q3 + reach) b.whisker_high = std::max(b.whisker_high, x);
    if (x < b.q1 - reach || x > b.q3 + reach) b.outliers.push_back(x);
  }
  return b;
}

namespace {

/// Why a file may have been cut short: the disk is full, or the file reached the process's
/// file size limit (`ulimit -f`); "" when neither.
std::string write_limit(const fs::path& p) {
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(p, ec);
  struct statvfs v {};
  if (::statvfs(fs::absolute(p).parent_path().c_str(), &v) == 0 && v.f_bavail == 0) {
    return "the disk is full";
  }
  struct rlimit limit {};
  if (!ec && ::getrlimit(RLIMIT_FSIZE, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY &&
      size >= limit.rlim_cur) {
    return fmt::format("the file size limit (ulimit -f) is {} bytes", limit.rlim_cur);
  }
  return "";
}

/// A whole image: a PNG ends with its IEND chunk, an SVG with </svg>. (gnuplot exits 0 with
/// a truncated file when its writes fail.)
bool image_complete(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), {});
  if (p.extension() == ".svg") {
    const std::size_t end = bytes.find_last_not_of(" \t\r\n");
    return end != std::string::npos && end >= 5 && bytes.compare(end - 5, 6, "</svg>") == 0;
  }
  static const std::string kIend("\0\0\0\0IEND\xae\x42\x60\x82", 12);
  return bytes.size() > 8 + kIend.size() && bytes.compare(0, 4, "\x89PNG") == 0 &&
         bytes.compare(bytes.size() - kIend.size(), kIend.size(), kIend) == 0;
}

}  // namespace

bool gnuplot_available() {
  std::string why;
  return run_output_program({"gnuplot", "--version"}, "/dev/null", why) == 0;
}

std::string gnuplot_literal(std::string_view s) {
  std::string out;
  for (char c : s) {
    if (c == '_' || c == '^' || c == '{' || c == '}' || c == '@' || c == '&' || c == '~' ||
        c == '\\') {
      out += '\\';
    }
    out += c;
  }
  return out;
}

std::string gnuplot_string(std::string_view s) {
  // Single quotes: gnuplot substitutes `command` and expands escapes only inside double
  // quotes; in single quotes the one special character is the quote itself, written twice.
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') out += '\'';
    out += c == '\n' || c == '\r' ? ' ' : c;  // a line break would end the command
  }
  return out + "'";
}

namespace {

bool is_image_extension(const fs::path& p) {
  return p.extension() == ".png" || p.extension() == ".svg";
}

std::string csv_number(double v) {
  return std::isfinite(v) ? fmt::format("{:.10g}", v) : std::string();
}

// The CSV columns of one panel: appends the header names and returns, per series, its first
// 1-based column.
struct PanelColumns {
  std::vector<int> first;
};

void check_series(const Figure& fig, const Series& s) {
  if (s.is_box()) {
    if (s.boxes.size() != s.x.size()) {
      throw InputError(fmt::format("figure '{}': box plot '{}' has {} x and {} boxes", fig.title,
                                   s.name, s.x.size(), s.boxes.size()));
    }
  } else if (s.is_band()) {
    if (s.y_low.size() != s.x.size() || s.y_high.size() != s.x.size()) {
      throw InputError(fmt::format("figure '{}': band '{}' has {} x, {} y_low and {} y_high values",
                                   fig.title, s.name, s.x.size(), s.y_low.size(), s.y_high.size()));
    }
  } else if (s.x.size() != s.y.size()) {
    throw InputError(fmt::format("figure '{}': series '{}' has {} x and {} y values", fig.title,
                                 s.name, s.x.size(), s.y.size()));
  }
}

// One CSV for all panels: per series its columns, rows padded with empty fields.
std::string csv_text(const std::vector<const Figure*>& panels, bool prefix,
                     std::vector<PanelColumns>* columns) {
  struct Column {
    const std::vector<double>* values;
  };
  std::vector<Column> cols;
  std::vector<std::unique_ptr<std::vector<double>>> box_columns;  // owned box statistics
  std::string header;
  for (std::size_t p = 0; p < panels.size(); ++p) {
    const Figure& fig = *panels[p];
    PanelColumns pc;
    for (const Series& s : fig.series) {
      check_series(fig, s);
      const std::string name = prefix ? fmt::format("p{}.{}", p + 1, s.name) : s.name;
      pc.first.push_back(static_cast<int>(cols.size()) + 1);
      auto add = [&](const std::vector<double>& v, const char* suffix) {
        header += fmt::format("{}{}:{}", cols.empty() ? "" : ",", name, suffix);
        cols.push_back({&v});
      };
      add(s.x, "x");
      if (s.is_box()) {
        // whisker_low, q1, median, q3, whisker_high (the candlesticks' order).
        using Member = double BoxSummary::*;
        const std::pair<Member, const char*> stats[] = {
            {&BoxSummary::whisker_low, "whisker_low"},
            {&BoxSummary::q1, "q1"},
            {&BoxSummary::median, "median"},
            {&BoxSummary::q3, "q3"},
            {&BoxSummary::whisker_high, "whisker_high"}};
        for (const auto& [member, label] : stats) {
          auto v = std::make_unique<std::vector<double>>();
          for (const BoxSummary& b : s.boxes) v->push_back(b.*member);
          add(*v, label);
          box_columns.push_back(std::move(v));
        }
      } else if (s.is_band()) {
        add(s.y_low, "y_low");
        add(s.y_high, "y_high");
      } else {
        add(s.y, "y");
      }
    }
    columns->push_back(std::move(pc));
  }
  std::size_t rows = 0;
  for (const Column& c : cols) rows = std::max(rows, c.values->size());
  std::string text = header + "\n";
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t c = 0; c < cols.size(); ++c) {
      if (c) text += ",";
      if (r < cols[c].values->size()) text += csv_number((*cols[c].values)[r]);
    }
    text += "\n";
  }
  return text;
}

std::string range(double lo, double hi) {
  return fmt::format("[{}:{}]", std::isfinite(lo) ? fmt::format("{:.10g}", lo) : "*",
                     std::isfinite(hi) ? fmt::format("{:.10g}", hi) : "*");
}

// The settings and the plot command of one panel.
std::string panel_script(const Figure& fig, const PanelColumns& pc, const std::string& csv_name) {
  std::string script;
  script += fmt::format("set key {}\nset grid\n", fig.key);
  script += fmt::format("set title {}\nset xlabel {}\nset ylabel {}\n", gnuplot_string(fig.title),
                        gnuplot_string(fig.xlabel), gnuplot_string(fig.ylabel));
  if (fig.log_x) script += "set logscale x\nset format x '10^{%L}'\n";
  if (fig.log_y) script += "set logscale y\nset format y '10^{%L}'\n";
  if (fig.equal_axes) script += "set size ratio -1\n";
  if (std::isfinite(fig.x_min) || std::isfinite(fig.x_max)) {
    script += fmt::format("set xrange {}\n", range(fig.x_min, fig.x_max));
  }
  if (std::isfinite(fig.y_min) || std::isfinite(fig.y_max)) {
    script += fmt::format("set yrange {}\n", range(fig.y_min, fig.y_max));
  }
  for (std::size_t i = 0; i < fig.labels.size(); ++i) {
    const Label& l = fig.labels[i];
    if (!std::isfinite(l.x) || !std::isfinite(l.y)) continue;
    script += fmt::format(
        "set label {} {} at {}{:.10g},{}{:.10g} {}{}{} offset {:.3g},{:.3g} front\n", i + 1,
        gnuplot_string(l.text), l.graph ? "graph " : "", l.x, l.graph ? "graph " : "", l.y, l.align,
        l.color.empty() ? "" : fmt::format(" tc rgb '{}'", l.color),
        l.font_size > 0.0 ? fmt::format(" font ',{:.3g}'", l.font_size) : "", l.dx_char, l.dy_char);
  }
  for (const LineSegment& l : fig.lines) {
    script += fmt::format(
        "set arrow from {:.10g},{:.10g} to {:.10g},{:.10g} nohead lw {:.3g} dt {} lc rgb '{}' "
        "back\n",
        l.x1, l.y1, l.x2, l.y2, l.width, l.dash > 0 ? l.dash : 1,
        l.color.empty() ? "#999999" : l.color);
  }
  if (!fig.xtics.empty()) {
    std::string tics;
    for (const Tic& t : fig.xtics) {
      tics += fmt::format("{}{} {:.10g}", tics.empty() ? "" : ", ", gnuplot_string(t.label), t.at);
    }
    script += fmt::format("set xtics ({})\nset grid noxtics ytics\n", tics);
  }
  script += "plot ";
  for (std::size_t s = 0; s < fig.series.size(); ++s) {
    const Series& ser = fig.series[s];
    const int c = pc.first[s];
    const std::string colour = ser.color.empty() ? "" : fmt::format(" lc rgb '{}'", ser.color);
    const std::string title =
        ser.in_key ? "title " + gnuplot_string(ser.name) : std::string("notitle");
    std::string with;
    if (ser.is_box()) {
      // Box and whiskers, then the median as a thick flat candlestick.
      with = fmt::format(
          "{0}:{2}:{1}:{5}:{4}:({6:.10g}) skip 1 with candlesticks whiskerbars 0.6 lw {7:.3g}{8} "
          "fs solid 0.2 border{8} {9}, \\\n     {10} using {0}:{3}:{3}:{3}:{3}:({6:.10g}) skip 1 "
          "with candlesticks lw {11:.3g}{8} fs empty border{8} notitle",
          c, c + 1, c + 2, c + 3, c + 4, c + 5, ser.box_width, ser.line_width, colour, title,
          gnuplot_string(csv_name), 2.0 * ser.line_width);
      script +=
          fmt::format("{}{} using {}", s ? ", \\\n     " : "", gnuplot_string(csv_name), with);
      continue;
    }
    if (ser.is_band()) {
      with = fmt::format("{}:{}:{} skip 1 with filledcurves fs transparent solid {:.3g} noborder{}",
                         c, c + 1, c + 2, ser.fill_opacity, colour);
    } else {
      with = fmt::format("{}:{} skip 1 with {} lw {:.3g}", c, c + 1, ser.style, ser.line_width);
      if (ser.dash > 0) with += fmt::format(" dt {}", ser.dash);
      if (ser.point_type > 0) with += fmt::format(" pt {}", ser.point_type);
      if (ser.point_size > 0.0) with += fmt::format(" ps {:.3g}", ser.point_size);
      with += colour;
    }
    script += fmt::format("{}{} using {} {}", s ? ", \\\n     " : "", gnuplot_string(csv_name),
                          with, title);
  }
  script += "\n";
  return script;
}

void write_panels(const std::vector<const Figure*>& panels, const std::string& page_title,
                  int columns, int width_px, int height_px, const fs::path& path, bool force) {
  const FigureFiles files = figure_files(path);
  check_output_path(files.csv, force);
  check_output_path(files.script, force);
  check_output_path(files.image, force);
  for (const Figure* f : panels) {
    if (f->series.empty()) throw InputError(fmt::format("figure '{}': no series", f->title));
  }
  const bool multiplot = panels.size() > 1;
  std::vector<PanelColumns> cols;
  const std::string csv = csv_text(panels, multiplot, &cols);

  // The script, reading `csv_name` and writing `image_name` (both beside it).
  auto script_for = [&](const std::string& csv_name, const std::string& image_name) {
    std::string script;
    const bool svg = files.image.extension() == ".svg";
    script += fmt::format("set terminal {} size {},{} enhanced font 'Sans,10'{}\n",
                          svg ? "svg" : "pngcairo", width_px, height_px,
                          svg ? " background rgb 'white'" : "");
    script += fmt::format("set output {}\n", gnuplot_string(image_name));
    script += "set datafile separator ','\n";
    if (multiplot) {
      const int c = std::max(1, columns);
      const int r = (static_cast<int>(panels.size()) + c - 1) / c;
      script += fmt::format("set multiplot layout {},{}{}\n", r, c,
                            page_title.empty() ? "" : " title " + gnuplot_string(page_title));
    }
    for (std::size_t p = 0; p < panels.size(); ++p) {
      if (p > 0) {
        // Back to the defaults between panels (reset keeps the terminal and the output).
        script += "reset\nset datafile separator ','\n";
      }
      script += panel_script(*panels[p], cols[p], csv_name);
    }
    if (multiplot) script += "unset multiplot\n";
    return script;
  };

  // gnuplot runs on private copies of the data and the script and draws into a fresh temporary
  // image; the three files appear under their names only when all succeeded (and, inside a
  // command, only when the whole command did).
  ExternalOutputFile image(files.image, force);
  const TempFile run_csv(files.csv), run_script(files.script);
  // gnuplot reads and writes by absolute names (it runs in this process's folder).
  write_whole_file(run_csv.path(), csv, files.csv);
  write_whole_file(
      run_script.path(),
      script_for(fs::absolute(run_csv.path()).string(), fs::absolute(image.temp()).string()),
      files.script);
  const TempFile err(fs::path(files.image) += ".err");
  std::string why;
  const int status =
      run_output_program({"gnuplot", fs::absolute(run_script.path()).string()}, err.path(), why);
  if (status == -1) {
    throw InputError(fmt::format("{}: {}{}", files.image.string(), why,
                                 why.find("No such file") != std::string::npos
                                     ? " (gnuplot is not on PATH; `make deps` installs it)"
                                     : ""));
  }
  std::string err_text;
  {
    std::ifstream in(err.path());
    std::getline(in, err_text, '\0');
  }
  while (!err_text.empty() && (err_text.back() == '\n' || err_text.back() == '\r')) {
    err_text.pop_back();
  }
  std::error_code ec;
  const bool drawn = fs::exists(image.temp(), ec) && fs::file_size(image.temp(), ec) > 0;
  if (status != 0 || !drawn) {
    std::string what = WIFSIGNALED(status) ? fmt::format("killed by signal {}", WTERMSIG(status))
                       : status != 0       ? fmt::format("exit {}", WEXITSTATUS(status))
                                           : "no image written";
    if (!err_text.empty()) what += ": " + printable(err_text, 400);
    const std::string limit = drawn ? write_limit(image.temp()) : "";
    throw InputError(fmt::format("{}: gnuplot failed ({}){}", files.image.string(), what,
                                 limit.empty() ? "" : "; " + limit));
  }
  if (!image_complete(image.temp())) {
    const std::string limit = write_limit(image.temp());
    throw InputError(fmt::format("{}: gnuplot wrote an incomplete image ({} bytes){}{}",
                                 files.image.string(), fs::file_size(image.temp(), ec),
                                 limit.empty() ? "" : ": " + limit,
                                 err_text.empty() ? "" : "; gnuplot: " + printable(err_text, 400)));
  }
  image.commit();
  write_text_file(files.csv, csv, force);
  write_text_file(files.script,
                  script_for(files.csv.filename().string(), files.image.filename().string()),
                  force);
}

}  // namespace

std::string FigureFiles::written() const {
  return fmt::format("wrote {} (data {}, script {})\n", image.string(), csv.string(),
                     script.string());
}

FigureFiles figure_files(const fs::path& path) {
  FigureFiles f;
  if (path.empty()) return f;
  if (!is_image_extension(path)) {
    throw InputError(
        fmt::format("figure '{}': the name must end in .png or .svg (the format "
                    "follows the extension)",
                    path.string()));
  }
  fs::path stem = path;
  stem.replace_extension();
  f.image = path;
  f.csv = stem;
  f.csv += ".csv";
  f.script = stem;
  f.script += ".gp";
  return f;
}

void write_figure(const Figure& fig, const fs::path& path, bool force) {
  write_panels({&fig}, "", 1, fig.width_px, fig.height_px, path, force);
}

void write_figure(const FigurePage& page, const fs::path& path, bool force) {
  if (page.panels.empty()) throw InputError(fmt::format("figure page '{}': no panels", page.title));
  std::vector<const Figure*> panels;
  for (const Figure& f : page.panels) panels.push_back(&f);
  const int columns = std::max(1, page.columns);
  const int rows = (static_cast<int>(panels.size()) + columns - 1) / columns;
  int width = page.width_px, height = page.height_px;
  if (width <= 0) width = page.panels.front().width_px * columns;
  if (height <= 0) height = page.panels.front().height_px * rows;
  write_panels(panels, page.title, columns, width, height, path, force);
}

}  // namespace fogcal::report
