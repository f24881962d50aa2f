#include "fogcal/io/samples_csv.hpp"

#include <cstdint>
#include <filesystem>
#include <system_error>

#include <fmt/format.h>

#include "fogcal/core/error.hpp"
#include "fogcal/core/output_file.hpp"
#include "fogcal/io/imu_samples.hpp"
#include "io/detail/csv_reader.hpp"

namespace fogcal {

SampleLog read_samples_csv(const std::filesystem::path& path) {
  io::detail::CsvReader t(path, {"t", "Ngx", "Ngy", "Ngz"}, {"ax", "ay", "az", "position"});
  SampleLog log;
  log.source = t.source();
  const int ct = t.column("t");
  const int cn[3] = {t.column("Ngx"), t.column("Ngy"), t.column("Ngz")};
  const int ca[3] = {t.column("ax"), t.column("ay"), t.column("az")};
  const int acc_cols = (ca[0] >= 0) + (ca[1] >= 0) + (ca[2] >= 0);
  if (acc_cols != 0 && acc_cols != 3) t.fail("give all of ax,ay,az or none");
  const int cp = t.column("position");
  std::vector<double> gyro, accel;
  if (cp >= 0) log.position.emplace();
  // Room for every row at once (a row is at least ~40 bytes): growing vectors of a 2-h 100 Hz
  // log would copy and page in hundreds of MB; untouched reserved pages cost nothing.
  std::error_code ec;
  const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
  const std::size_t rows = ec ? 0 : static_cast<std::size_t>(bytes / 40);
  log.t_s.reserve(rows);
  gyro.reserve(3 * rows);
  if (acc_cols == 3) accel.reserve(3 * rows);
  if (cp >= 0) log.position->reserve(rows);
  while (t.next()) {
    const double time = t.number(ct);
    if (!log.t_s.empty() && !(time > log.t_s.back())) {
      t.fail_at(ct, fmt::format("column 't': time {} does not increase (previous {})", time,
                                log.t_s.back()));
    }
    log.t_s.push_back(time);
    for (int a = 0; a < 3; ++a) gyro.push_back(t.number(cn[a]));
    if (acc_cols == 3) {
      for (int a = 0; a < 3; ++a) accel.push_back(t.number(ca[a]));
    }
    if (cp >= 0) log.position->emplace_back(t.field(cp));
  }
  if (log.size() < 2) throw_input_error(t.source(), 0, "fewer than 2 samples");
  // Times in ms would give dwells of hours (the samples CSV has seconds; --time-unit reads the
  // file as delimited text with that unit).
  check_time_step(log.t_s, std::nullopt, t.source());
  const auto n = static_cast<Eigen::Index>(log.t_s.size());
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
  log.N = Eigen::Map<const RowMajor>(gyro.data(), n, 3);
  if (acc_cols == 3) log.accel = Eigen::Map<const RowMajor>(accel.data(), n, 3);
  return log;
}

std::string samples_csv_text(const SampleLog& log) {
  std::string out = "t,Ngx,Ngy,Ngz";
  if (log.accel) out += ",ax,ay,az";
  if (log.position) out += ",position";
  out += "\n";
  out.reserve(out.size() + log.size() * 64);
  for (std::size_t r = 0; r < log.size(); ++r) {
    const auto k = static_cast<Eigen::Index>(r);
    fmt::format_to(std::back_inserter(out), "{:.10g},{:.12g},{:.12g},{:.12g}", log.t_s[r],
                   log.N(k, 0), log.N(k, 1), log.N(k, 2));
    if (log.accel) {
      fmt::format_to(std::back_inserter(out), ",{:.10g},{:.10g},{:.10g}", (*log.accel)(k, 0),
                     (*log.accel)(k, 1), (*log.accel)(k, 2));
    }
    if (log.position) out += "," + (*log.position)[r];
    out += "\n";
  }
  return out;
}

void write_samples_csv(const std::filesystem::path& path, const SampleLog& log, bool force) {
  write_text_file(path, samples_csv_text(log), force);
}

}  // namespace fogcal
