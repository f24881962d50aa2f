#include "fogcal/core/output_file.hpp"

#include <fstream>
#include <sstream>
#include <system_error>

#include <fmt/format.h>

#include "fogcal/core/error.hpp"

namespace fogcal {

namespace fs = std::filesystem;

namespace {
constexpr std::size_t kFlushBytes = 1u << 20;
}

void check_output_path(const fs::path& path, bool force) {
  if (path.empty()) throw InputError("output path is empty");
  std::error_code ec;
  if (fs::exists(path, ec) && !force) {
    throw_input_error(path.string(), 0, "exists already; pass --force to overwrite it");
  }
  if (fs::is_directory(path, ec)) throw_input_error(path.string(), 0, "is a directory");
  const fs::path parent = path.parent_path();
  if (!parent.empty() && !fs::is_directory(parent, ec)) {
    throw_input_error(path.string(), 0, fmt::format("folder '{}' does not exist", parent.string()));
  }
}

AtomicOutputFile::AtomicOutputFile(fs::path path, bool force) : path_(std::move(path)) {
  check_output_path(path_, force);
  tmp_ = path_;
  tmp_ += ".tmp-fogcal";
  file_ = std::fopen(tmp_.c_str(), "wb");
  if (file_ == nullptr) throw_input_error(path_.string(), 0, "cannot be written");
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
  std::error_code ec;
  fs::rename(tmp_, path_, ec);
  if (ec) throw_input_error(path_.string(), 0, "cannot be renamed into place");
  committed_ = true;
}

void write_text_file(const fs::path& path, std::string_view content, bool force) {
  AtomicOutputFile out(path, force);
  out.write(content);
  out.commit();
}

std::string read_text_file(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw_input_error(path.string(), 0, "no such file");
  if (fs::is_directory(path, ec)) throw_input_error(path.string(), 0, "is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw_input_error(path.string(), 0, "cannot be opened for reading");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace fogcal
