// The delimited CSV reader (io/delimited_csv.hpp) and the format table (io/log_format.hpp):
// header names and column maps, delimiters, skipped rows, time units and rates, units and
// increments, the checks naming file:line:column, and the detection of every format.
#include "fogcal/io/delimited_csv.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "fogcal/core/error.hpp"
#include "fogcal/geo/earth.hpp"
#include "fogcal/io/imu_samples.hpp"
#include "fogcal/io/log_format.hpp"
#include "io_test_util.hpp"

// A namespace of its own: the tests are compiled in unity batches.
namespace fogcal::delimited_csv_test {
namespace {

using testing::write_scratch;

// `n` rows at 100 Hz, at rest: gyro (deg/h) the Earth rate along z, accelerometers 1 g on z,
// in the column order t,gx,gy,gz,ax,ay,az, each value scaled by the given factors.
std::string rest_rows(int n, char sep = ',', double t_scale = 1.0, double g_scale = 1.0,
                      double a_scale = 1.0) {
  std::string out;
  for (int k = 1; k <= n; ++k) {
    out += fmt::format("{:.17g}{}{:.17g}{}{:.17g}{}{:.17g}{}{:.17g}{}{:.17g}{}{:.17g}\n",
                       0.01 * k * t_scale, sep, 0.01 * k * g_scale, sep, -0.02 * g_scale, sep,
                       wgs84::kEarthRateDph * g_scale, sep, 0.001 * a_scale, sep, -0.002 * a_scale,
                       sep, 9.80665 * a_scale);
  }
  return out;
}

std::string input_error(const std::filesystem::path& p, const DelimitedCsvOptions& o = {}) {
  try {
    (void)read_delimited_csv(p, o);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError for " << p;
  return "";
}

TEST(DelimitedCsv, NamesMatchTheUsualSpellings) {
  EXPECT_EQ(csv_column_of_name("Time"), CsvColumn::t);
  EXPECT_EQ(csv_column_of_name("timestamp"), CsvColumn::t);
  EXPECT_EQ(csv_column_of_name("t_s"), CsvColumn::t);
  EXPECT_EQ(csv_column_of_name("Time [ms]"), CsvColumn::t);
  EXPECT_EQ(csv_column_of_name("SEC"), CsvColumn::t);
  EXPECT_EQ(csv_column_of_name("gyro_x"), CsvColumn::gx);
  EXPECT_EQ(csv_column_of_name("Gyro Y (deg/s)"), CsvColumn::gy);
  EXPECT_EQ(csv_column_of_name("omega_z"), CsvColumn::gz);
  EXPECT_EQ(csv_column_of_name("wx"), CsvColumn::gx);
  EXPECT_EQ(csv_column_of_name("Ngy"), CsvColumn::gy);
  EXPECT_EQ(csv_column_of_name("gyro_z_dps"), CsvColumn::gz);
  EXPECT_EQ(csv_column_of_name("acc_x"), CsvColumn::ax);
  EXPECT_EQ(csv_column_of_name("fy"), CsvColumn::ay);
  EXPECT_EQ(csv_column_of_name("accel-z_m_s2"), CsvColumn::az);
  EXPECT_EQ(csv_column_of_name("Temperature"), CsvColumn::temp);
  EXPECT_EQ(csv_column_of_name("label"), CsvColumn::position);
  EXPECT_EQ(csv_column_of_name("status"), CsvColumn::skip);
  EXPECT_EQ(csv_column_of_name("gyro_q"), CsvColumn::skip);
  EXPECT_EQ(csv_column_of_name("mag_x"), CsvColumn::skip);
}

TEST(DelimitedCsv, ColumnMapsAreChecked) {
  EXPECT_EQ(parse_csv_columns("t,-,gx,gy,gz", "columns").size(), 5u);
  EXPECT_THROW(parse_csv_columns("t,gx,gy", "columns"), OptionError);
  EXPECT_THROW(parse_csv_columns("t,gx,gy,gz,ax", "columns"), OptionError);
  EXPECT_THROW(parse_csv_columns("t,gx,gy,gz,gx", "columns"), OptionError);
  try {
    parse_csv_columns("t,gx,gy,gz,bogus", "columns");
    ADD_FAILURE();
  } catch (const OptionError& e) {
    EXPECT_NE(std::string(e.what()).find("bogus"), std::string::npos) << e.what();
  }
}

TEST(DelimitedCsv, ReadsAHeaderInAnyOrderWithExtraColumns) {
  std::string text =
      "\xEF\xBB\xBF# vendor export\r\nstatus;Temp;acc_z;acc_y;acc_x;gyro_z;gyro_y;"
      "gyro_x;Timestamp;Position\r\n";
  for (int k = 1; k <= 5; ++k) {
    text += fmt::format("ok;{};9.8;0.2;0.1;{};20;10;{};P{}\r\n", 20 + k, 30 + k, 0.01 * k,
                        k < 3 ? 1 : 2);
  }
  DelimitedCsvOptions o;
  o.gyro_unit = GyroUnit::dph;
  const DelimitedLog d = read_delimited_csv(write_scratch("vendor.csv", text), o);
  ASSERT_EQ(d.log.size(), 5u);
  EXPECT_DOUBLE_EQ(d.log.t_s[2], 0.03);
  EXPECT_DOUBLE_EQ(d.log.gyro(0, 2), 10.0);
  EXPECT_DOUBLE_EQ(d.log.gyro(2, 2), 33.0);
  EXPECT_DOUBLE_EQ(d.log.accel(0, 2), 0.1);
  EXPECT_DOUBLE_EQ(d.log.accel(2, 2), 9.8);
  EXPECT_EQ(d.log.gyro_unit, GyroUnit::dph);
  EXPECT_EQ(d.log.kind, ImuKind::rate);
  EXPECT_NEAR(d.log.dt_s, 0.01, 1e-15);
  ASSERT_TRUE(d.labels && d.temp_c);
  EXPECT_EQ((*d.labels)[3], "P2");
  EXPECT_DOUBLE_EQ((*d.temp_c)[4], 25.0);
}

TEST(DelimitedCsv, HeaderlessWithAMapDelimitersAndSkippedRows) {
  const std::string body = rest_rows(3, '\t');
  DelimitedCsvOptions o;
  o.columns = "t,gx,gy,gz,ax,ay,az";
  o.skip_rows = 2;
  o.gyro_unit = GyroUnit::dph;
  const auto p = write_scratch("tab.txt", "logger v2\nstarted 12:00\n" + body);
  const DelimitedLog d = read_delimited_csv(p, o);
  ASSERT_EQ(d.log.size(), 3u);
  EXPECT_DOUBLE_EQ(d.log.gyro(0, 1), 0.02);
  EXPECT_FALSE(d.labels);
  // Spaces, and a header row under a map (skipped: its fields are not numbers).
  std::string spaced = "time  a  b  c\n";
  for (int k = 1; k <= 3; ++k) spaced += fmt::format("  {}   {}  2  3\n", 0.5 * k, k);
  o = {};
  o.columns = "t,gx,gy,gz";
  o.delimiter = CsvDelimiter::space;
  const DelimitedLog s = read_delimited_csv(write_scratch("spaces.txt", spaced), o);
  ASSERT_EQ(s.log.size(), 3u);
  EXPECT_FALSE(s.log.has_accel);
  EXPECT_DOUBLE_EQ(s.log.gyro(0, 2), 3.0);
  EXPECT_DOUBLE_EQ(s.log.dt_s, 0.5);
}

TEST(DelimitedCsv, TimeUnitsAndRates) {
  DelimitedCsvOptions o;
  o.columns = "t,gx,gy,gz";
  o.time_unit = TimeUnit::ms;
  const DelimitedLog ms = read_delimited_csv(write_scratch("ms.csv", "10,1,2,3\n20,1,2,3\n"), o);
  EXPECT_DOUBLE_EQ(ms.log.t_s[1], 0.02);
  o.time_unit = TimeUnit::ns;
  const DelimitedLog ns =
      read_delimited_csv(write_scratch("ns.csv", "1000000,1,2,3\n2000000,1,2,3\n"), o);
  EXPECT_DOUBLE_EQ(ns.log.t_s[1], 0.002);
  o = {};
  o.columns = "gx,gy,gz";
  o.rate_hz = 200.0;
  const DelimitedLog r = read_delimited_csv(write_scratch("rate.csv", "1,2,3\n1,2,3\n1,2,3\n"), o);
  EXPECT_DOUBLE_EQ(r.log.t_s[0], 0.005);
  EXPECT_DOUBLE_EQ(r.log.t_s[2], 0.015);
  EXPECT_DOUBLE_EQ(r.log.dt_s, 0.005);
  // No time column and no rate; a rate and a time column.
  o.rate_hz = 0.0;
  EXPECT_NE(input_error(write_scratch("norate.csv", "1,2,3\n1,2,3\n"), o).find("--rate"),
            std::string::npos);
  o.columns = "t,gx,gy,gz";
  o.rate_hz = 100.0;
  EXPECT_THROW(read_delimited_csv(write_scratch("both.csv", "1,1,2,3\n2,1,2,3\n"), o), OptionError);
}

TEST(DelimitedCsv, TimesInMillisecondsDeclaredSecondsAreCaught) {
  const auto p = write_scratch(
      "msdefault.csv", "t,gx,gy,gz\n" + [] {
        std::string s;
        for (int k = 1; k <= 200; ++k) s += fmt::format("{},1,2,3\n", 10 * k);
        return s;
      }());
  EXPECT_NE(input_error(p).find("--time-unit ms"), std::string::npos);
  DelimitedCsvOptions o;
  o.time_unit = TimeUnit::s;  // stated: believed
  EXPECT_DOUBLE_EQ(read_delimited_csv(p, o).log.dt_s, 10.0);
  o.time_unit = TimeUnit::ms;
  EXPECT_DOUBLE_EQ(read_delimited_csv(p, o).log.dt_s, 0.01);
}

TEST(DelimitedCsv, ADeclaredTimeUnitIsBelieved) {
  // 1 Hz in ms: steps of 1000 ms = 1 s, a slow log but the unit was given.
  std::string rows = "t,gx,gy,gz\n";
  for (int k = 1; k <= 200; ++k) rows += fmt::format("{},1,2,3\n", 1000 * k);
  const auto p = write_scratch("onehz_ms.csv", rows);
  DelimitedCsvOptions o;
  o.time_unit = TimeUnit::ms;
  EXPECT_DOUBLE_EQ(read_delimited_csv(p, o).log.dt_s, 1.0);
  // Not declared: the 1000 s steps are refused, with the hint.
  EXPECT_NE(input_error(p).find("are the times in ms (--time-unit ms"), std::string::npos);
  // Under 1 us undeclared: refused; declared ns, believed.
  std::string fast = "t,gx,gy,gz\n";
  for (int k = 1; k <= 200; ++k) fast += fmt::format("{:.17g},1,2,3\n", 1e-7 * k);
  const auto f = write_scratch("fast.csv", fast);
  EXPECT_NE(input_error(f).find("over 1 MHz"), std::string::npos);
  o.time_unit = TimeUnit::ns;
  EXPECT_NEAR(read_delimited_csv(f, o).log.dt_s, 1e-16, 1e-22);
}

TEST(DelimitedCsv, ASamplesCsvInMillisecondsGetsTheSameMessage) {
  std::string rows = "t,Ngx,Ngy,Ngz\n";
  for (int k = 1; k <= 200; ++k) rows += fmt::format("{},1,2,3\n", 10 * k);
  const auto p = write_scratch("samples_ms.csv", rows);
  std::string message;
  try {
    (void)load_imu_samples(p, {});
  } catch (const InputError& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("the time steps of the first 200 samples are 10 s: an IMU log samples "
                         "faster; are the times in ms (--time-unit ms"),
            std::string::npos)
      << message;
  // The hint works: --time-unit reads it as delimited text in that unit.
  ImuSamplesOptions o;
  o.csv.time_unit = TimeUnit::ms;
  const ImuSamples s = load_imu_samples(p, o);
  EXPECT_EQ(s.format, "csv");
  EXPECT_DOUBLE_EQ(s.dt_s, 0.01);
}

TEST(DelimitedCsv, UnitMistakesAtRestAreCaught) {
  const std::string h = "t,gx,gy,gz,ax,ay,az\n";
  DelimitedCsvOptions o;
  o.gyro_unit = GyroUnit::dph;
  // Right units: read.
  EXPECT_EQ(read_delimited_csv(write_scratch("ok.csv", h + rest_rows(200)), o).log.size(), 200u);
  // Accelerometers in g declared m/s^2.
  std::string e =
      input_error(write_scratch("g.csv", h + rest_rows(200, ',', 1, 1, 1 / 9.80665)), o);
  EXPECT_NE(e.find("--accel-unit g"), std::string::npos) << e;
  // Gyro rates in rad/s declared deg/s, deg/s declared deg/h.
  o.gyro_unit = GyroUnit::dps;
  const double rad_per_dph = M_PI / 180.0 / 3600.0;
  e = input_error(write_scratch("rad.csv", h + rest_rows(200, ',', 1, rad_per_dph)), o);
  EXPECT_NE(e.find("--gyro-unit rad/s"), std::string::npos) << e;
  o.gyro_unit = GyroUnit::dph;
  e = input_error(write_scratch("dps.csv", h + rest_rows(200, ',', 1, 1 / 3600.0)), o);
  EXPECT_NE(e.find("--gyro-unit deg/s"), std::string::npos) << e;
  // Rad increments (rate x 0.01 s) declared rad/s: say --increments.
  o.gyro_unit = GyroUnit::rad_s;
  e = input_error(write_scratch("inc.csv", h + rest_rows(200, ',', 1, 0.01 * rad_per_dph)), o);
  EXPECT_NE(e.find("--increments"), std::string::npos) << e;
  // Raw counts are not judged (their scale factor is unknown).
  o.gyro_unit = GyroUnit::counts;
  EXPECT_NO_THROW(
      read_delimited_csv(write_scratch("counts.csv", h + rest_rows(200, ',', 1, 645)), o));
}

TEST(DelimitedCsv, IncrementsAreIncrementKind) {
  DelimitedCsvOptions o;
  o.columns = "t,gx,gy,gz,ax,ay,az";
  o.increments = true;
  o.gyro_unit = GyroUnit::rad;
  const DelimitedLog d =
      read_delimited_csv(write_scratch("incr.csv", "0.1,1,2,3,4,5,6\n0.2,1,2,3,4,5,6\n"), o);
  EXPECT_EQ(d.log.kind, ImuKind::increment);
  EXPECT_EQ(d.log.accel_unit, AccelUnit::mps);
  o.gyro_unit = GyroUnit::dps;
  EXPECT_THROW(o.validate(), OptionError);
  o.gyro_unit = GyroUnit::rad;
  o.accel_unit = AccelUnit::g;
  EXPECT_THROW(o.validate(), OptionError);
}

TEST(DelimitedCsv, BadValuesNameFileLineAndColumn) {
  const std::string h = "time,gx,gy,gz\n";
  std::string e = input_error(write_scratch("inf.csv", h + "0.01,1,2,3\n0.02,1,inf,3\n"));
  EXPECT_NE(e.find("inf.csv:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("column 3 'gy'"), std::string::npos) << e;
  e = input_error(write_scratch("nan.csv", h + "0.01,1,2,nan\n0.02,1,2,3\n"));
  EXPECT_NE(e.find("nan.csv:2:"), std::string::npos) << e;
  e = input_error(write_scratch("huge.csv", h + "0.01,1,2,3\n0.02,1e999,2,3\n"));
  EXPECT_NE(e.find("huge.csv:3:"), std::string::npos) << e;
  e = input_error(write_scratch("big.csv", h + "0.01,1,2,3\n0.02,1e300,2,3\n"));
  EXPECT_NE(e.find("out of range"), std::string::npos) << e;
  e = input_error(write_scratch("short.csv", h + "0.01,1,2,3\n0.02,1,2\n"));
  EXPECT_NE(e.find("short.csv:3"), std::string::npos) << e;
  e = input_error(write_scratch("back.csv", h + "0.02,1,2,3\n0.01,1,2,3\n"));
  EXPECT_NE(e.find("does not increase"), std::string::npos) << e;
  e = input_error(write_scratch("nogyro.csv", "time,gx,gy,speed\n0.01,1,2,3\n"));
  EXPECT_NE(e.find("--columns"), std::string::npos) << e;
  e = input_error(write_scratch("empty.csv", "time,gx,gy,gz\n"));
  EXPECT_NE(e.find("no samples"), std::string::npos) << e;
}

TEST(DelimitedCsv, StreamsInChunks) {
  const auto p = write_scratch(
      "stream.csv", "t,gx,gy,gz\n" + [] {
        std::string s;
        for (int k = 1; k <= 10000; ++k) s += fmt::format("{:.17g},{},2,3\n", 0.01 * k, k);
        return s;
      }());
  const auto reader = open_delimited_csv(p, {});
  ImuChunk chunk;
  std::size_t n = 0;
  double last = 0.0;
  while (reader->read(chunk, 3000)) {
    EXPECT_LE(chunk.size(), 3000u);
    for (std::size_t k = 0; k < chunk.size(); ++k, ++n) {
      EXPECT_DOUBLE_EQ(chunk.gyro(0, static_cast<Eigen::Index>(k)), static_cast<double>(n + 1));
      last = chunk.t_s[k];
    }
  }
  EXPECT_EQ(n, 10000u);
  EXPECT_EQ(reader->samples_read(), 10000u);
  EXPECT_DOUBLE_EQ(last, 100.0);
}

TEST(LogFormat, DetectsEveryFormat) {
  EXPECT_EQ(detect_format(write_scratch("f1.csv", "position,dwell_s,Ngx,Ngy,Ngz\n")),
            LogFormat::positions_csv);
  EXPECT_EQ(detect_format(write_scratch("f2.csv", "t,Ngx,Ngy,Ngz,ax,ay,az\n")),
            LogFormat::samples_csv);
  EXPECT_EQ(detect_format(write_scratch("f3.csv", "\xEF\xBB\xBF# fogcal-imu version=1\n")),
            LogFormat::imu_csv);
  EXPECT_EQ(detect_format(write_scratch("f4.csv", "time;gyro_x;gyro_y;gyro_z\n")), LogFormat::csv);
  EXPECT_EQ(detect_format(write_scratch("f5.csv", "\xEF\xBB\xBFTimestamp,gx,gy,gz,ax,ay,az\n")),
            LogFormat::csv);
  EXPECT_EQ(detect_format(write_scratch("f6.txt", "% psins\n0 0 0 0 0 0\n")), LogFormat::psins);
  EXPECT_EQ(detect_format(write_scratch("f7.txt", "# frd\n0.01 0 0 0 0 0 0\n")),
            LogFormat::increments);
  EXPECT_EQ(detect_format(write_scratch("f8.imu", "")), LogFormat::psins);
  EXPECT_EQ(detect_format(write_scratch("f9.bin32", "")), LogFormat::psins_bin32);
  EXPECT_THROW(detect_format(write_scratch("f10.csv", "a,b\n1,2\n")), InputError);
  // A delimited layout flag makes any file csv (header-less ones cannot be recognised) but one
  // that states its own layout.
  const auto headerless = write_scratch("f11.csv", "0.01,1,2,3,4,5,6\n");
  EXPECT_EQ(detect_format(headerless), LogFormat::increments);
  EXPECT_EQ(resolve_format(headerless, LogFormat::automatic, true), LogFormat::csv);
  EXPECT_EQ(resolve_format(headerless, LogFormat::psins, true), LogFormat::psins);
  EXPECT_THROW(resolve_format(write_scratch("f12.imu", "% x\n"), LogFormat::automatic, true),
               OptionError);
  EXPECT_THROW(resolve_format(write_scratch("f13.csv", "# fogcal-imu version=1\n"),
                              LogFormat::automatic, true),
               OptionError);
  // Every row of the table has a name and a summary, in kLogFormatNames order.
  ASSERT_EQ(log_formats().size() + 1, kLogFormatNames.size());
  for (std::size_t i = 0; i < log_formats().size(); ++i) {
    EXPECT_EQ(log_formats()[i].name, kLogFormatNames[i + 1].name);
    EXPECT_FALSE(log_formats()[i].summary.empty());
  }
}

TEST(LogFormat, EveryFormatHasItsSectionInTheDocs) {
  // FOGCAL_SHARED_DIR is "<source>/../shared": docs/formats.md is under <source>.
  const std::filesystem::path docs =
      std::filesystem::path(FOGCAL_SHARED_DIR).parent_path().parent_path() / "docs" / "formats.md";
  std::ifstream in(docs);
  ASSERT_TRUE(in) << docs;
  std::vector<std::string> headings;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("## ", 0) == 0) headings.push_back(line);
  }
  for (const LogFormatInfo& f : log_formats()) {
    const std::string tag = fmt::format("`--format {}`", f.name);
    const bool found = std::any_of(headings.begin(), headings.end(), [&](const std::string& h) {
      return h.find(tag) != std::string::npos;
    });
    EXPECT_TRUE(found) << "docs/formats.md has no '## ...' heading with " << tag;
  }
}

TEST(LogFormat, ImuSamplesOfACsvEqualThoseOfTheSamplesCsv) {
  std::string samples = "t,Ngx,Ngy,Ngz,ax,ay,az,position\n";
  std::string vendor = "gyro_z;gyro_y;gyro_x;sec;acc_x;acc_y;acc_z;label\n";
  for (int k = 1; k <= 300; ++k) {
    const double t = 0.01 * k, g = 9000.0 + k, a = 9.8 + 1e-4 * k;
    const std::string label = k <= 150 ? "A" : "B";
    samples += fmt::format("{:.17g},{},{},{},{},{},{},{}\n", t, g, -g, 2 * g, 0.1, 0.2, a, label);
    vendor += fmt::format("{};{};{};{:.17g};{};{};{};{}\n", 2 * g, -g, g, t, 0.1, 0.2, a, label);
  }
  const ImuSamples a = load_imu_samples(write_scratch("same1.csv", samples), {});
  const ImuSamples b = load_imu_samples(write_scratch("same2.csv", vendor), {});
  EXPECT_EQ(a.format, "samples-csv");
  EXPECT_EQ(b.format, "csv");
  EXPECT_EQ(a.t_s, b.t_s);
  EXPECT_EQ(a.dt_s, b.dt_s);
  EXPECT_TRUE(a.gyro == b.gyro);
  EXPECT_TRUE(a.accel == b.accel);
  ASSERT_TRUE(a.labels && b.labels);
  EXPECT_EQ(*a.labels, *b.labels);
}

}  // namespace
}  // namespace fogcal::delimited_csv_test
