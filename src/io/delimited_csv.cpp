#include "fogcal/io/delimited_csv.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <system_error>

#include <fmt/format.h>

#include "fogcal/core/error.hpp"
#include "fogcal/geo/earth.hpp"
#include "fogcal/geo/units.hpp"
#include "fogcal/io/imu_samples.hpp"
#include "io/detail/line_scanner.hpp"

namespace fogcal {

namespace {

// Rows the unit and time checks look at, and the rows read ahead to learn the interval.
constexpr std::size_t kCsvLookahead = 4096;
constexpr std::size_t kCsvStaticRows = 512;
constexpr std::size_t kCsvMinCheckRows = 100;
// Largest sensor value and temperature read: beyond, what is computed from them overflows.
constexpr double kCsvMaxSensor = 1e12;
constexpr double kCsvMaxTempC = 1000.0;

struct CsvNameRule {
  std::string_view name;
  CsvColumn column;
};

// Exact names (after normalisation) that are not of the "<prefix><axis>" shape.
constexpr CsvNameRule kCsvExactNames[] = {
    {"t", CsvColumn::t},
    {"time", CsvColumn::t},
    {"timestamp", CsvColumn::t},
    {"time_stamp", CsvColumn::t},
    {"stamp", CsvColumn::t},
    {"ts", CsvColumn::t},
    {"sec", CsvColumn::t},
    {"secs", CsvColumn::t},
    {"seconds", CsvColumn::t},
    {"gps_time", CsvColumn::t},
    {"temp", CsvColumn::temp},
    {"temperature", CsvColumn::temp},
    {"tmp", CsvColumn::temp},
    {"imu_temp", CsvColumn::temp},
    {"position", CsvColumn::position},
    {"pos", CsvColumn::position},
    {"label", CsvColumn::position},
    {"dwell", CsvColumn::position},
    {"position_label", CsvColumn::position},
};

// Gyro and accelerometer names: one of these, an optional '_', then x, y or z.
constexpr std::string_view kCsvGyroPrefixes[] = {
    "g",    "gyro",     "gyr",          "gyroscope",        "w",      "omega", "ng",
    "rate", "ang_rate", "angular_rate", "angular_velocity", "dtheta", "dth",   "dang"};
constexpr std::string_view kCsvAccelPrefixes[] = {
    "a", "acc", "accel",          "acceleration", "accelerometer",
    "f", "sf",  "specific_force", "dv",           "dvel"};

// Unit words a name may end with ("gyro_x_dps", "time_s", "acc_z_m_s2").
constexpr std::string_view kCsvUnitWords[] = {"s",   "ms",   "us",   "ns",  "deg", "dps",   "dph",
                                              "rad", "rads", "mps2", "ms2", "m",   "s2",    "g",
                                              "h",   "c",    "degc", "k",   "raw", "counts"};

std::string csv_normalised(std::string_view name) {
  std::string s;
  for (const char c : name) {
    if (c == '[' || c == '(') break;  // a unit in brackets
    if (c == ' ' || c == '-' || c == '.') {
      s += '_';
    } else {
      s += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
  }
  while (!s.empty() && s.back() == '_') s.pop_back();
  while (!s.empty() && s.front() == '_') s.erase(0, 1);
  return s;
}

CsvColumn csv_axis_name(std::string_view s) {
  if (s.empty()) return CsvColumn::skip;
  const char axis = s.back();
  if (axis != 'x' && axis != 'y' && axis != 'z') return CsvColumn::skip;
  std::string_view prefix = s.substr(0, s.size() - 1);
  if (!prefix.empty() && prefix.back() == '_') prefix.remove_suffix(1);
  const int k = axis - 'x';
  for (const std::string_view p : kCsvGyroPrefixes) {
    if (prefix == p) return static_cast<CsvColumn>(static_cast<int>(CsvColumn::gx) + k);
  }
  for (const std::string_view p : kCsvAccelPrefixes) {
    if (prefix == p) return static_cast<CsvColumn>(static_cast<int>(CsvColumn::ax) + k);
  }
  return CsvColumn::skip;
}

CsvColumn csv_lookup(std::string_view s) {
  for (const CsvNameRule& r : kCsvExactNames) {
    if (s == r.name) return r.column;
  }
  return csv_axis_name(s);
}

bool csv_is_gyro(CsvColumn c) {
  return c == CsvColumn::gx || c == CsvColumn::gy || c == CsvColumn::gz;
}
bool csv_is_accel(CsvColumn c) {
  return c == CsvColumn::ax || c == CsvColumn::ay || c == CsvColumn::az;
}

// The roles of a column list: -1 for absent, else the column index.
struct CsvRoles {
  int t = -1, temp = -1, position = -1;
  std::array<int, 3> g{-1, -1, -1}, a{-1, -1, -1};
  int width = 0;  // fields a row needs
  bool has_accel() const { return a[0] >= 0; }
};

// Checks a column list; `fail` throws with the message (OptionError or InputError).
template <typename Fail>
CsvRoles csv_roles(const std::vector<CsvColumn>& cols, std::string_view origin, Fail fail) {
  CsvRoles r;
  for (std::size_t i = 0; i < cols.size(); ++i) {
    const CsvColumn c = cols[i];
    if (c == CsvColumn::skip) continue;
    int* slot = nullptr;
    if (c == CsvColumn::t) slot = &r.t;
    if (c == CsvColumn::temp) slot = &r.temp;
    if (c == CsvColumn::position) slot = &r.position;
    if (csv_is_gyro(c)) slot = &r.g[static_cast<std::size_t>(static_cast<int>(c) - 2)];
    if (csv_is_accel(c)) slot = &r.a[static_cast<std::size_t>(static_cast<int>(c) - 5)];
    if (*slot >= 0) {
      fail(fmt::format("{}: '{}' given twice (columns {} and {})", origin,
                       enum_name(kCsvColumnNames, c), *slot + 1, i + 1));
    }
    *slot = static_cast<int>(i);
    r.width = static_cast<int>(i) + 1;
  }
  if (r.g[0] < 0 || r.g[1] < 0 || r.g[2] < 0) {
    fail(fmt::format("{}: needs the three gyro columns gx,gy,gz", origin));
  }
  const int na = (r.a[0] >= 0) + (r.a[1] >= 0) + (r.a[2] >= 0);
  if (na != 0 && na != 3) fail(fmt::format("{}: give all of ax,ay,az or none", origin));
  return r;
}

char csv_delimiter_char(CsvDelimiter d) {
  switch (d) {
    case CsvDelimiter::comma:
      return ',';
    case CsvDelimiter::semicolon:
      return ';';
    case CsvDelimiter::tab:
      return '\t';
    case CsvDelimiter::space:
    case CsvDelimiter::automatic:
      break;
  }
  return ' ';
}

// The delimiter of a line: ';' (so that decimal commas are not split), ',', tab, else spaces.
char csv_sniff_delimiter(std::string_view line) {
  for (const char c : {';', ',', '\t'}) {
    if (line.find(c) != std::string_view::npos) return c;
  }
  return ' ';
}

void csv_split(std::string_view line, char sep, std::vector<std::string_view>& out) {
  if (sep == ' ') {
    io::detail::split_whitespace(line, out);
  } else {
    io::detail::split(line, sep, out);
  }
}

bool csv_skip_line(std::string_view line) {
  const std::string_view t = io::detail::trim(line);
  return t.empty() || t.front() == '#';
}

double csv_time_divisor(TimeUnit u) {
  switch (u) {
    case TimeUnit::s:
      return 1.0;
    case TimeUnit::ms:
      return 1e3;
    case TimeUnit::us:
      return 1e6;
    case TimeUnit::ns:
      return 1e9;
  }
  return 1.0;
}

// One reading of the units: the header's kind and units.
struct CsvUnitGuess {
  ImuKind kind;
  GyroUnit gyro;
  AccelUnit accel;
  std::string_view flags;  // what to give instead
};

constexpr CsvUnitGuess kCsvGyroGuesses[] = {
    {ImuKind::rate, GyroUnit::dph, AccelUnit::mps2, "--gyro-unit deg/h"},
    {ImuKind::rate, GyroUnit::dps, AccelUnit::mps2, "--gyro-unit deg/s"},
    {ImuKind::rate, GyroUnit::rad_s, AccelUnit::mps2, "--gyro-unit rad/s"},
    {ImuKind::increment, GyroUnit::rad, AccelUnit::mps, "--increments --gyro-unit rad"},
};
constexpr CsvUnitGuess kCsvAccelGuesses[] = {
    {ImuKind::rate, GyroUnit::counts, AccelUnit::mps2, "--accel-unit m/s^2"},
    {ImuKind::rate, GyroUnit::counts, AccelUnit::g, "--accel-unit g"},
    {ImuKind::increment, GyroUnit::counts, AccelUnit::mps, "--increments --accel-unit m/s"},
};

class DelimitedCsvReader : public ImuReader {
 public:
  DelimitedCsvReader(const std::filesystem::path& path, const DelimitedCsvOptions& o)
      : o_(o), scan_(path) {
    o_.validate();
    header_.source = scan_.source();
    const bool increments =
        o_.increments || o_.gyro_unit == GyroUnit::rad || o_.accel_unit == AccelUnit::mps;
    header_.kind = increments ? ImuKind::increment : ImuKind::rate;
    header_.gyro_unit = o_.gyro_unit;
    header_.accel_unit = increments ? AccelUnit::mps : o_.accel_unit;
    if (o_.time_unit) time_divisor_ = csv_time_divisor(*o_.time_unit);
    open_layout();
    lookahead();
  }

  double fraction_read() const override { return scan_.fraction_read(); }

  bool read(ImuChunk& chunk, std::size_t max_samples) override {
    chunk.reset(max_samples);
    while (chunk.size() < max_samples && ahead_next_ < ahead_.size()) {
      const auto c = static_cast<Eigen::Index>(ahead_next_);
      chunk.push(ahead_.t_s[ahead_next_], ahead_.gyro.col(c), ahead_.accel.col(c));
      ++ahead_next_;
    }
    if (ahead_next_ == ahead_.size() && ahead_.size() > 0) ahead_ = ImuChunk();  // free it
    while (chunk.size() < max_samples && next_row()) {
      chunk.push(t_, g_, a_);
    }
    samples_ += chunk.size();
    return chunk.size() > 0;
  }

  std::vector<std::string>& labels() { return labels_; }
  std::vector<double>& temperatures() { return temps_; }
  bool has_labels() const { return roles_.position >= 0; }
  bool has_temperatures() const { return roles_.temp >= 0; }

 private:
  // Skips the leading rows, finds the delimiter and the columns; leaves a data row in `fields_`
  // when the first line is one (`pending_row_`).
  void open_layout() {
    std::string_view line;
    for (int k = 0; k < o_.skip_rows; ++k) {
      if (!scan_.next(line)) scan_.fail(fmt::format("fewer than {} lines to skip", o_.skip_rows));
    }
    bool got = false;
    while ((got = scan_.next(line)) && csv_skip_line(line)) {
    }
    if (!got) throw_input_error(header_.source, scan_.line_number(), "no header and no samples");
    sep_ = o_.delimiter == CsvDelimiter::automatic ? csv_sniff_delimiter(line)
                                                   : csv_delimiter_char(o_.delimiter);
    csv_split(io::detail::trim(line), sep_, fields_);
    std::vector<CsvColumn> cols;
    if (!o_.columns.empty()) {
      cols = parse_csv_columns(o_.columns, "columns");
      roles_ = csv_roles(cols, "columns",
                         [](const std::string& m) { throw_option_error("columns", m); });
      // A header row is a first line with a mapped field that is not a number (a short first
      // row of numbers is data, and refused as such).
      pending_row_ = true;
      for (std::size_t i = 0; i < cols.size() && pending_row_ && i < fields_.size(); ++i) {
        double v = 0.0;
        if (cols[i] != CsvColumn::skip && cols[i] != CsvColumn::position &&
            !io::detail::parse_double(fields_[i], v)) {
          pending_row_ = false;
        }
      }
      for (std::size_t i = 0; i < cols.size(); ++i)
        names_.push_back(std::string(kCsvColumnNames[static_cast<std::size_t>(cols[i])].name));
    } else {
      for (const std::string_view f : fields_) {
        cols.push_back(csv_column_of_name(f));
        names_.emplace_back(f);
      }
      roles_ = csv_roles(cols, "header", [this, line](const std::string& m) {
        scan_.fail(
            fmt::format("{} (found '{}'; name the columns with --columns, e.g. "
                        "t,gx,gy,gz,ax,ay,az, '-' to skip one)",
                        m, io::detail::trim(line)));
      });
    }
    if (roles_.t < 0 && !(o_.rate_hz > 0.0)) {
      throw_input_error(header_.source, scan_.line_number(),
                        "no time column: name one (t in --columns) or give the sample rate "
                        "(--rate HZ)");
    }
    if (roles_.t >= 0 && o_.rate_hz > 0.0) {
      throw_option_error("rate", fmt::format("'{}' has a time column (column {}); --rate is "
                                             "for logs without one",
                                             header_.source, roles_.t + 1));
    }
    header_.has_accel = roles_.has_accel();
    for (std::size_t i = 0; i < names_.size(); ++i) {
      what_.push_back(fmt::format("column {} '{}'", i + 1, names_[i]));
    }
  }

  // The next data row into t_, g_, a_; false at the end of the file.
  bool next_row() {
    if (pending_row_) {
      pending_row_ = false;
    } else {
      std::string_view line;
      bool got = false;
      while ((got = scan_.next(line)) && csv_skip_line(line)) {
      }
      if (!got) return false;
      csv_split(line, sep_, fields_);
    }
    if (static_cast<int>(fields_.size()) < roles_.width) {
      scan_.fail(fmt::format("expected at least {} fields, found {}{}", roles_.width,
                             fields_.size(), scan_.unterminated() ? " (truncated last line)" : ""));
    }
    const double t = roles_.t >= 0 ? number(roles_.t) / time_divisor_
                                   : static_cast<double>(rows_ + 1) / o_.rate_hz;
    if (rows_ > 0 && !(t > t_)) {
      scan_.fail_at(field(roles_.t), fmt::format("{}: time {} does not increase (previous {})",
                                                 what_[static_cast<std::size_t>(roles_.t)], t, t_));
    }
    t_ = t;
    for (int k = 0; k < 3; ++k) {
      g_[k] = number(roles_.g[static_cast<std::size_t>(k)], kCsvMaxSensor);
    }
    if (roles_.has_accel()) {
      for (int k = 0; k < 3; ++k) {
        a_[k] = number(roles_.a[static_cast<std::size_t>(k)], kCsvMaxSensor);
      }
    }
    if (roles_.temp >= 0) {
      const double temp = number(roles_.temp, kCsvMaxTempC);  // checked even when not kept
      if (o_.keep_labels) temps_.push_back(temp);
    }
    if (o_.keep_labels && roles_.position >= 0) labels_.emplace_back(field(roles_.position));
    ++rows_;
    return true;
  }

  std::string_view field(int c) const { return fields_[static_cast<std::size_t>(c)]; }
  double number(int c) const { return scan_.number(field(c), what_[static_cast<std::size_t>(c)]); }
  double number(int c, double max_abs) const {
    return scan_.number(field(c), what_[static_cast<std::size_t>(c)], max_abs);
  }

  // Reads the first rows ahead: the nominal interval for the header, and the usual mistakes.
  void lookahead() {
    ahead_.reset(kCsvLookahead);
    while (ahead_.size() < kCsvLookahead && next_row()) ahead_.push(t_, g_, a_);
    if (ahead_.size() < 2) {
      throw_input_error(header_.source, scan_.line_number(),
                        ahead_.size() == 0 ? "no samples" : "fewer than 2 samples");
    }
    header_.dt_s = nominal_interval(ahead_.t_s, header_.source);
    if (roles_.t >= 0) check_time_step(ahead_.t_s, o_.time_unit, header_.source);
    header_.validate();
    check_units();
  }

  // Mean of the first rows under a reading of the units: the accelerometer norm over g, the
  // gyro norm over the Earth rate.
  Eigen::Vector3d mean_of(const Eigen::Matrix3Xd& m, std::size_t n) const {
    return m.leftCols(static_cast<Eigen::Index>(n)).rowwise().mean();
  }
  double accel_ratio(const ImuHeader& h, const Eigen::Vector3d& mean) const {
    return (accel_increment_mps(h, mean, h.dt_s) / h.dt_s).norm() / units::kStandardGravity;
  }
  double gyro_ratio(const ImuHeader& h, const Eigen::Vector3d& mean) const {
    return gyro_model_rate(h, mean, h.dt_s).norm() / wgs84::kEarthRateDph;
  }

  static std::string_view unit_text(const ImuHeader& h, bool gyro) {
    return gyro ? to_string(h.gyro_unit) : to_string(h.accel_unit);
  }

  template <std::size_t N, typename Ratio>
  void suggest(const CsvUnitGuess (&guesses)[N], const Eigen::Vector3d& mean, double tol, bool gyro,
               std::string_view reference, Ratio ratio) const {
    const double declared = ratio(header_, mean);
    if (std::abs(declared - 1.0) <= tol) return;
    for (const CsvUnitGuess& guess : guesses) {
      ImuHeader h = header_;
      h.kind = guess.kind;
      if (gyro) {
        h.gyro_unit = guess.gyro;
      } else {
        h.accel_unit = guess.accel;
      }
      if (h.kind == header_.kind && h.gyro_unit == header_.gyro_unit &&
          h.accel_unit == header_.accel_unit) {
        continue;
      }
      if (std::abs(ratio(h, mean) - 1.0) <= tol) {
        throw_input_error(
            header_.source, 0,
            fmt::format("at rest (the first {} samples) the {} norm is {:.4g} x {} read as {} "
                        "{}, {:.4g} x read as {} {}: give {}",
                        std::min(ahead_.size(), kCsvStaticRows), gyro ? "gyro" : "accelerometer",
                        declared, reference, unit_text(header_, gyro), to_string(header_.kind),
                        ratio(h, mean), unit_text(h, gyro), to_string(h.kind), guess.flags));
      }
    }
  }

  void check_units() const {
    if (!roles_.has_accel() || ahead_.size() < kCsvMinCheckRows) return;
    const std::size_t n = std::min(ahead_.size(), kCsvStaticRows);
    const Eigen::Vector3d acc = mean_of(ahead_.accel, n);
    const auto accel = [this](const ImuHeader& h, const Eigen::Vector3d& m) {
      return accel_ratio(h, m);
    };
    suggest(kCsvAccelGuesses, acc, 0.03, false, "g", accel);
    // At rest (the accelerometers read 1 g) the gyros read the Earth rate.
    if (std::abs(accel_ratio(header_, acc) - 1.0) > 0.03) return;
    if (header_.gyro_unit == GyroUnit::counts) return;  // needs the scale factors
    const auto gyro = [this](const ImuHeader& h, const Eigen::Vector3d& m) {
      return gyro_ratio(h, m);
    };
    suggest(kCsvGyroGuesses, mean_of(ahead_.gyro, n), 0.3, true, "the Earth rate", gyro);
  }

  DelimitedCsvOptions o_;
  io::detail::LineScanner scan_;
  char sep_ = ',';
  CsvRoles roles_;
  std::vector<std::string> names_, what_;
  std::vector<std::string_view> fields_;
  bool pending_row_ = false;
  double time_divisor_ = 1.0;
  std::size_t rows_ = 0;
  double t_ = 0.0;
  Eigen::Vector3d g_ = Eigen::Vector3d::Zero(), a_ = Eigen::Vector3d::Zero();
  ImuChunk ahead_;
  std::size_t ahead_next_ = 0;
  std::vector<std::string> labels_;
  std::vector<double> temps_;
};

}  // namespace

void DelimitedCsvOptions::validate() const {
  if (!columns.empty()) (void)parse_csv_columns(columns, "columns");
  if (skip_rows < 0)
    throw_option_error("skip_rows", fmt::format("must be >= 0, got {}", skip_rows));
  if (!(rate_hz >= 0.0) || !std::isfinite(rate_hz)) {
    throw_option_error("rate", fmt::format("must be a sample rate > 0 Hz, got {}", rate_hz));
  }
  const bool inc = increments || gyro_unit == GyroUnit::rad || accel_unit == AccelUnit::mps;
  if (inc && gyro_unit != GyroUnit::counts && gyro_unit != GyroUnit::rad) {
    throw_option_error("gyro_unit", fmt::format("increments are counts or rad, not {} (rates: drop "
                                                "--increments)",
                                                to_string(gyro_unit)));
  }
  if (inc && accel_unit == AccelUnit::g) {
    throw_option_error("accel_unit", "increments are m/s (velocity increments), not g");
  }
}

bool DelimitedCsvOptions::layout_given() const {
  return !columns.empty() || delimiter != CsvDelimiter::automatic || skip_rows != 0 ||
         time_unit.has_value() || rate_hz > 0.0;
}

DelimitedCsvOptions with_units(DelimitedCsvOptions layout, GyroUnit gyro_unit, AccelUnit accel_unit,
                               bool increments) {
  layout.gyro_unit = gyro_unit;
  layout.accel_unit = accel_unit;
  layout.increments = increments;
  return layout;
}

CsvColumn csv_column_of_name(std::string_view name) {
  std::string s = csv_normalised(io::detail::trim(name));
  while (true) {
    const CsvColumn c = csv_lookup(s);
    if (c != CsvColumn::skip) return c;
    const std::size_t us = s.rfind('_');
    if (us == std::string::npos) return CsvColumn::skip;
    const std::string_view word = std::string_view(s).substr(us + 1);
    if (std::find(std::begin(kCsvUnitWords), std::end(kCsvUnitWords), word) ==
        std::end(kCsvUnitWords)) {
      return CsvColumn::skip;
    }
    s.resize(us);
  }
}

std::vector<CsvColumn> parse_csv_columns(std::string_view map, std::string_view field) {
  std::vector<CsvColumn> cols;
  std::vector<std::string_view> parts;
  io::detail::split(map, ',', parts);
  for (const std::string_view p : parts) {
    bool found = false;
    for (const auto& e : kCsvColumnNames) {
      if (p == e.name) {
        cols.push_back(e.value);
        found = true;
      }
    }
    if (!found) {
      throw_option_error(field, fmt::format("unknown column '{}' in '{}'; expected names from {} "
                                            "('-' skips a column)",
                                            p, map, enum_choices(kCsvColumnNames)));
    }
  }
  (void)csv_roles(cols, fmt::format("'{}'", map),
                  [field](const std::string& m) { throw_option_error(field, m); });
  return cols;
}

bool is_delimited_header(std::string_view line) {
  std::vector<std::string_view> fields;
  csv_split(io::detail::trim(line), csv_sniff_delimiter(line), fields);
  bool t = false;
  std::array<bool, 3> g{};
  for (const std::string_view f : fields) {
    const CsvColumn c = csv_column_of_name(f);
    if (c == CsvColumn::t) t = true;
    if (csv_is_gyro(c)) g[static_cast<std::size_t>(static_cast<int>(c) - 2)] = true;
  }
  return t && g[0] && g[1] && g[2];
}

std::unique_ptr<ImuReader> open_delimited_csv(const std::filesystem::path& path,
                                              const DelimitedCsvOptions& options) {
  return std::make_unique<DelimitedCsvReader>(path, options);
}

DelimitedLog read_delimited_csv(const std::filesystem::path& path, DelimitedCsvOptions options) {
  options.keep_labels = true;
  DelimitedCsvReader reader(path, options);
  DelimitedLog out;
  // Room for every row at once, as the samples CSV reader makes (a row is some 40 bytes or more;
  // untouched reserved pages cost nothing).
  std::error_code ec;
  const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
  const std::size_t rows = ec ? 0 : static_cast<std::size_t>(bytes / 40);
  if (options.keep_labels && reader.has_labels()) reader.labels().reserve(rows);
  out.log = read_all(reader, rows);
  if (reader.has_labels()) out.labels = std::move(reader.labels());
  if (reader.has_temperatures()) out.temp_c = std::move(reader.temperatures());
  return out;
}

}  // namespace fogcal
