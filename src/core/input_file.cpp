#include "fogcal/core/input_file.hpp"

#include <atomic>
#include <cstdio>
#include <mutex>
#include <vector>

#include <fmt/format.h>

#include "fogcal/core/error.hpp"

namespace fogcal {

namespace fs = std::filesystem;

namespace {

std::atomic<std::uintmax_t> g_max_bytes{kDefaultMaxInputBytes};

struct InputRegistry {
  std::mutex mutex;
  bool recording = false;
  std::vector<fs::path> paths;
};

InputRegistry& registry() {
  static InputRegistry r;
  return r;
}

const char* kind_of(const fs::file_status& s) {
  switch (s.type()) {
    case fs::file_type::directory:
      return "a directory";
    case fs::file_type::fifo:
      return "a FIFO (pipe)";
    case fs::file_type::block:
      return "a block device";
    case fs::file_type::character:
      return "a character device";
    case fs::file_type::socket:
      return "a socket";
    default:
      return "not a regular file";
  }
}

}  // namespace

std::uintmax_t max_input_bytes() {
  return g_max_bytes.load();
}

void set_max_input_bytes(std::uintmax_t bytes) {
  if (bytes == 0) throw_option_error("max_input_bytes", "must be positive");
  g_max_bytes.store(bytes);
}

std::uintmax_t check_input_file(const fs::path& path) {
  std::error_code ec;
  const fs::file_status s = fs::status(path, ec);
  if (ec || s.type() == fs::file_type::not_found) {
    throw_input_error(path.string(), 0, "no such file");
  }
  if (s.type() != fs::file_type::regular) {
    throw_input_error(path.string(), 0,
                      fmt::format("is {}; fogcal reads regular files only", kind_of(s)));
  }
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw_input_error(path.string(), 0, "cannot be read (size unknown)");
  if (size > max_input_bytes()) {
    throw_input_error(path.string(), 0,
                      fmt::format("is {:.3g} GiB, above the input cap of {:.3g} GiB "
                                  "(raise it with --max-input-gib)",
                                  static_cast<double>(size) / (1u << 30),
                                  static_cast<double>(max_input_bytes()) / (1u << 30)));
  }
  InputRegistry& r = registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  if (r.recording) r.paths.push_back(fs::absolute(path, ec));
  return size;
}

std::string read_first_line(const fs::path& path, std::size_t max_bytes) {
  check_input_file(path);
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) throw_input_error(path.string(), 0, "cannot be opened for reading");
  std::string head(max_bytes, '\0');
  head.resize(std::fread(head.data(), 1, head.size(), f));
  std::fclose(f);
  const std::size_t nl = head.find('\n');
  if (nl != std::string::npos) head.resize(nl);
  if (!head.empty() && head.back() == '\r') head.pop_back();
  if (head.rfind("\xEF\xBB\xBF", 0) == 0) head.erase(0, 3);  // a UTF-8 byte-order mark
  return head;
}

bool is_input_file(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return false;
  InputRegistry& r = registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  for (const fs::path& p : r.paths) {
    if (fs::equivalent(p, path, ec)) return true;
  }
  return false;
}

void record_input_files(bool on) {
  InputRegistry& r = registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  r.recording = on;
  r.paths.clear();
}

void clear_input_files() {
  InputRegistry& r = registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  r.paths.clear();
}

}  // namespace fogcal
