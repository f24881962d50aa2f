#include "fogcal/core/output_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <sstream>
#include <system_error>

#include <fmt/format.h>

#include "fogcal/core/error.hpp"
#include "fogcal/core/input_file.hpp"

namespace fogcal {

namespace fs = std::filesystem;

namespace {

constexpr std::size_t kFlushBytes = 1u << 20;

OutputTransaction* g_active = nullptr;
std::mutex g_active_mutex;

fs::path normal(const fs::path& p) {
  std::error_code ec;
  return fs::absolute(p, ec).lexically_normal();
}

/// True when a and b name the same file: equal normal paths, or equivalent existing files.
bool same_file(const fs::path& a, const fs::path& b) {
  if (normal(a) == normal(b)) return true;
  std::error_code ec;
  return fs::exists(a, ec) && fs::exists(b, ec) && fs::equivalent(a, b, ec);
}

mode_t file_mode() {
  static const mode_t mode = [] {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    return static_cast<mode_t>(0666 & ~mask);
  }();
  return mode;
}

void rename_into_place(const fs::path& tmp, const fs::path& final) {
  if (is_input_file(final)) {
    throw_input_error(final.string(), 0, "is an input of this run; it is not replaced");
  }
  std::error_code ec;
  fs::rename(tmp, final, ec);
  if (ec) {
    throw_input_error(final.string(), 0,
                      fmt::format("cannot be renamed into place ({})", ec.message()));
  }
}

}  // namespace

void check_output_path(const fs::path& path, bool force) {
  if (path.empty()) throw InputError("output path is empty");
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw_input_error(path.string(), 0, "is a directory");
  if (is_input_file(path)) {
    throw_input_error(path.string(), 0,
                      "is an input of this run; write the output to another file");
  }
  if (fs::exists(fs::symlink_status(path, ec)) && !force) {
    throw_input_error(path.string(), 0, "exists already; pass --force to overwrite it");
  }
  const fs::path parent = path.parent_path();
  if (!parent.empty() && !fs::is_directory(parent, ec)) {
    throw_input_error(path.string(), 0, fmt::format("folder '{}' does not exist", parent.string()));
  }
}

// --- OutputTransaction -----------------------------------------------------------------------

OutputTransaction::OutputTransaction() {
  const std::lock_guard<std::mutex> lock(g_active_mutex);
  if (g_active != nullptr) throw std::logic_error("an OutputTransaction is already open");
  g_active = this;
  record_input_files(true);
}

OutputTransaction::~OutputTransaction() {
  {
    const std::lock_guard<std::mutex> lock(g_active_mutex);
    if (g_active == this) g_active = nullptr;
  }
  record_input_files(false);
  if (!committed_) {
    std::error_code ec;
    for (const Staged& s : staged_) fs::remove(s.tmp, ec);
    // Deepest first; a folder that holds anything (another program's file) stays.
    for (auto it = created_folders_.rbegin(); it != created_folders_.rend(); ++it) {
      fs::remove(*it, ec);
    }
  }
}

void OutputTransaction::created_folder(const fs::path& dir) {
  created_folders_.push_back(dir);
}

void create_output_folder(const fs::path& dir) {
  if (dir.empty()) throw InputError("output folder is empty");
  std::vector<fs::path> missing;  // outermost last
  std::error_code ec;
  for (fs::path p = fs::absolute(dir, ec); !p.empty() && !fs::exists(fs::symlink_status(p, ec));
       p = p.parent_path()) {
    missing.push_back(p);
    if (p == p.parent_path()) break;
  }
  for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
    if (!fs::create_directory(*it, ec) && ec) {
      throw_input_error(dir.string(), 0,
                        fmt::format("cannot create the output folder ({})", ec.message()));
    }
    if (OutputTransaction* tx = OutputTransaction::active()) tx->created_folder(*it);
  }
  if (!fs::is_directory(dir, ec)) throw_input_error(dir.string(), 0, "is not a folder");
}

OutputTransaction* OutputTransaction::active() {
  const std::lock_guard<std::mutex> lock(g_active_mutex);
  return g_active;
}

void OutputTransaction::declare(const std::vector<fs::path>& paths, bool force,
                                std::string_view what) {
  for (std::size_t i = 0; i < paths.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (same_file(paths[i], paths[j])) {
        throw_input_error(paths[i].string(), 0,
                          fmt::format("is named twice among the {}; every output needs its own "
                                      "file",
                                      what));
      }
    }
    check_output_path(paths[i], force);
  }
}

void OutputTransaction::reserve(const fs::path& final) {
  for (const fs::path& p : reserved_) {
    if (same_file(p, final)) {
      throw_input_error(final.string(), 0,
                        "would be written twice by this run; give each output its own file");
    }
  }
  reserved_.push_back(final);
}

void OutputTransaction::stage(const fs::path& tmp, const fs::path& final) {
  staged_.push_back({tmp, final});
}

fs::path OutputTransaction::staged(const fs::path& final) const {
  for (const Staged& s : staged_) {
    if (!s.tmp.empty() && same_file(s.final, final)) return s.tmp;
  }
  return {};
}

fs::path written_output(const fs::path& final) {
  if (const OutputTransaction* tx = OutputTransaction::active()) {
    fs::path p = tx->staged(final);
    if (!p.empty()) return p;
  }
  return final;
}

void OutputTransaction::commit() {
  for (const Staged& s : staged_) {
    if (is_input_file(s.final)) {
      throw_input_error(s.final.string(), 0, "is an input of this run; it is not replaced");
    }
  }
  for (std::size_t i = 0; i < staged_.size(); ++i) {
    rename_into_place(staged_[i].tmp, staged_[i].final);
    staged_[i].tmp.clear();
  }
  committed_ = true;
}

// --- temporary files -------------------------------------------------------------------------

fs::path make_temp_beside(const fs::path& final) {
  const fs::path dir = final.parent_path();
  const std::string ext = final.extension().string();
  const fs::path name = fmt::format(".{}.fogcal-XXXXXX{}", final.filename().string(), ext);
  std::string tmpl = (dir.empty() ? name : dir / name).string();
  const int fd = ::mkstemps(tmpl.data(), static_cast<int>(ext.size()));
  if (fd < 0) {
    throw_input_error(final.string(), 0,
                      fmt::format("cannot be written (temporary file: {})",
                                  std::error_code(errno, std::generic_category()).message()));
  }
  ::fchmod(fd, file_mode());
  ::close(fd);
  return tmpl;
}

TempFile::TempFile(const fs::path& near) : path_(make_temp_beside(near)) {}

TempFile::~TempFile() {
  std::error_code ec;
  fs::remove(path_, ec);
}

// --- AtomicOutputFile ------------------------------------------------------------------------

AtomicOutputFile::AtomicOutputFile(fs::path path, bool force) : path_(std::move(path)) {
  check_output_path(path_, force);
  if (OutputTransaction* tx = OutputTransaction::active()) tx->reserve(path_);
  tmp_ = make_temp_beside(path_);
  // The temporary file was created by mkstemp (O_EXCL); reopening it by name truncates that
  // same file.
  file_ = std::fopen(tmp_.c_str(), "wb");
  if (file_ == nullptr) {
    std::error_code ec;
    fs::remove(tmp_, ec);
    throw_input_error(path_.string(), 0, "cannot be written");
  }
  buffer_.reserve(kFlushBytes + 4096);
}

AtomicOutputFile::~AtomicOutputFile() {
  if (file_ != nullptr) std::fclose(file_);
  if (!committed_) {
    std::error_code ec;
    fs::remove(tmp_, ec);
  }
}

void AtomicOutputFile::flush() {
  if (!buffer_.empty()) {
    ok_ = ok_ && std::fwrite(buffer_.data(), 1, buffer_.size(), file_) == buffer_.size();
    buffer_.clear();
  }
}

void AtomicOutputFile::write(std::string_view text) {
  buffer_.append(text);
  if (buffer_.size() >= kFlushBytes) flush();
}

void AtomicOutputFile::commit() {
  flush();
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!ok_ || !closed) throw_input_error(path_.string(), 0, "write failed (disk full?)");
  if (OutputTransaction* tx = OutputTransaction::active()) {
    tx->stage(tmp_, path_);
  } else {
    rename_into_place(tmp_, path_);
  }
  committed_ = true;
}

// --- ExternalOutputFile ----------------------------------------------------------------------

ExternalOutputFile::ExternalOutputFile(fs::path path, bool force) : path_(std::move(path)) {
  check_output_path(path_, force);
  if (OutputTransaction* tx = OutputTransaction::active()) tx->reserve(path_);
  tmp_ = make_temp_beside(path_);
}

ExternalOutputFile::~ExternalOutputFile() {
  if (!committed_) {
    std::error_code ec;
    fs::remove(tmp_, ec);
  }
}

void ExternalOutputFile::commit() {
  std::error_code ec;
  if (!fs::is_regular_file(tmp_, ec) || fs::file_size(tmp_, ec) == 0) {
    throw_input_error(path_.string(), 0, "was not produced");
  }
  if (OutputTransaction* tx = OutputTransaction::active()) {
    tx->stage(tmp_, path_);
  } else {
    rename_into_place(tmp_, path_);
  }
  committed_ = true;
}

// --- whole files -----------------------------------------------------------------------------

void write_text_file(const fs::path& path, std::string_view content, bool force) {
  AtomicOutputFile out(path, force);
  out.write(content);
  out.commit();
}

std::string read_text_file(const fs::path& path) {
  check_input_file(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw_input_error(path.string(), 0, "cannot be opened for reading");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw_input_error(path.string(), 0, "read error");
  return ss.str();
}

}  // namespace fogcal
