#include "fogcal/core/output_file.hpp"

#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <mutex>
#include <sstream>
#include <system_error>
#include <thread>

#include <fmt/format.h>

#include "fogcal/core/error.hpp"
#include "fogcal/core/input_file.hpp"

extern char** environ;

namespace fogcal {

namespace fs = std::filesystem;

namespace {

constexpr std::size_t kFlushBytes = 1u << 20;

/// What a signal must clean up, whatever transaction (or none) is open. One lock guards it and
/// the open transaction; the signal thread takes it and never gives it back, so once it has
/// begun no other thread publishes, stages or creates anything.
struct OutputRegistry {
  std::recursive_mutex mutex;
  OutputTransaction* active = nullptr;
  std::vector<fs::path> temps;  ///< every live temporary file (make_temp_beside)
  std::vector<pid_t> children;  ///< programs writing outputs (run_output_program)
};

OutputRegistry& output_registry() {
  static OutputRegistry* r =
      new OutputRegistry;  // never destroyed: the signal thread may outlive main
  return *r;
}

using Lock = std::lock_guard<std::recursive_mutex>;

void forget_temp(const fs::path& p) {
  const Lock lock(output_registry().mutex);
  auto& t = output_registry().temps;
  t.erase(std::remove(t.begin(), t.end(), p), t.end());
}

void remove_temp(const fs::path& p) {
  std::error_code ec;
  fs::remove(p, ec);
  forget_temp(p);
}

std::string reason(int err) {
  return std::error_code(err, std::generic_category()).message();
}

fs::path normal(const fs::path& p) {
  std::error_code ec;
  return fs::absolute(p, ec).lexically_normal();
}

/// `p` relative to `root` when `p` is `root` or lies inside it (both normal), else empty.
fs::path inside(const fs::path& p, const fs::path& root) {
  const fs::path rel = p.lexically_relative(root);
  if (rel.empty() || *rel.begin() == "..") return {};
  return rel;
}

/// True when a and b name the same file: equal normal paths, or equivalent existing files.
bool same_file(const fs::path& a, const fs::path& b) {
  if (normal(a) == normal(b)) return true;
  std::error_code ec;
  return fs::exists(a, ec) && fs::exists(b, ec) && fs::equivalent(a, b, ec);
}

mode_t umask_now() {
  static const mode_t mask = [] {
    const mode_t m = ::umask(0);
    ::umask(m);
    return m;
  }();
  return mask;
}

mode_t file_mode() {
  return static_cast<mode_t>(0666 & ~umask_now());
}

bool unsupported(int err) {
  return err == EINVAL || err == ENOSYS || err == ENOTSUP;
}

/// Renames `from` to `to` unless `to` exists (then EEXIST); 0 or the errno.
int rename_noreplace(const fs::path& from, const fs::path& to, bool folder) {
  if (::renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), RENAME_NOREPLACE) == 0) return 0;
  const int err = errno;
  if (!unsupported(err)) return err;
  // A filesystem without renameat2 flags: link() refuses an existing name just as atomically.
  if (!folder) {
    if (::link(from.c_str(), to.c_str()) != 0) return errno;
    ::unlink(from.c_str());
    return 0;
  }
  struct stat st {};
  if (::lstat(to.c_str(), &st) == 0) return EEXIST;
  return ::rename(from.c_str(), to.c_str()) == 0 ? 0 : errno;
}

/// Swaps the two names; 0 or the errno (ENOENT when one is missing).
int rename_exchange(const fs::path& a, const fs::path& b) {
  if (::renameat2(AT_FDCWD, a.c_str(), AT_FDCWD, b.c_str(), RENAME_EXCHANGE) == 0) return 0;
  return errno;
}

[[noreturn]] void throw_exists_meanwhile(const fs::path& final) {
  throw_input_error(final.string(), 0,
                    "exists already (another run wrote it meanwhile); pass --force to "
                    "overwrite it");
}

[[noreturn]] void throw_not_renamed(const fs::path& final, int err) {
  throw_input_error(final.string(), 0,
                    fmt::format("cannot be renamed into place ({})", reason(err)));
}

/// Publishes the finished temporary file `tmp` as `final`. Without `force` an existing `final`
/// (another run's) is an error. With `force` an existing file is swapped out to `tmp`, and
/// `old` is set to `tmp` (delete it once every output is in place). `undo` puts things back.
void publish_file(const fs::path& tmp, const fs::path& final, bool force,
                  std::function<void()>& undo, fs::path& old) {
  if (is_input_file(final)) {
    throw_input_error(final.string(), 0, "is an input of this run; it is not replaced");
  }
  for (int attempt = 0; attempt < 3; ++attempt) {
    if (force) {
      const int err = rename_exchange(tmp, final);
      if (err == 0) {
        old = tmp;
        undo = [tmp, final] { rename_exchange(tmp, final); };
        return;
      }
      if (unsupported(err)) {
        // No exchange here: a plain rename (the old file cannot be put back on failure).
        if (::rename(tmp.c_str(), final.c_str()) != 0) throw_not_renamed(final, errno);
        forget_temp(tmp);
        undo = [] {};
        return;
      }
      if (err != ENOENT) throw_not_renamed(final, err);
    }
    const int err = rename_noreplace(tmp, final, false);
    if (err == 0) {
      forget_temp(tmp);
      undo = [tmp, final] {
        if (::rename(final.c_str(), tmp.c_str()) == 0) {
          const Lock lock(output_registry().mutex);
          output_registry().temps.push_back(tmp);
        }
      };
      return;
    }
    if (err != EEXIST) throw_not_renamed(final, err);
    if (!force) throw_exists_meanwhile(final);
    // --force and the file appeared between the two renames: swap again.
  }
  throw_not_renamed(final, EEXIST);
}

/// The names in `dir` are all among `outputs` (a folder holding only a report).
bool holds_only(const fs::path& dir, const std::vector<std::string>& outputs) {
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    if (std::find(outputs.begin(), outputs.end(), it->path().filename().string()) ==
        outputs.end()) {
      return false;
    }
  }
  return !ec;
}

/// A fresh hidden folder beside `root`: `.<name>.fogcal-XXXXXX`.
fs::path make_folder_beside(const fs::path& root, const fs::path& shown) {
  std::string tmpl =
      (root.parent_path() / fmt::format(".{}.fogcal-XXXXXX", root.filename().string())).string();
  if (::mkdtemp(tmpl.data()) == nullptr) {
    throw_input_error(shown.string(), 0,
                      fmt::format("cannot create the output folder ({})", reason(errno)));
  }
  ::chmod(tmpl.c_str(), static_cast<mode_t>(0777 & ~umask_now()));  // mkdtemp made it 0700
  return tmpl;
}

/// A finished temporary file: staged in the open transaction, else published now.
void stage_or_publish(const fs::path& tmp, const fs::path& final, bool force) {
  if (OutputTransaction* tx = OutputTransaction::active()) {
    tx->stage(tmp, final, force);
    return;
  }
  std::function<void()> undo;
  fs::path old;
  publish_file(tmp, final, force, undo, old);
  if (!old.empty()) remove_temp(old);
}

/// Fault injection for the kill tests (tests/cli/kill_test.cpp): FOGCAL_TEST_COMMIT_PAUSE_S
/// holds a commit that long after its first publishing step, so that a test can send a signal
/// while the commit is half done.
void pause_in_commit_for_tests() {
  static const double pause_s = [] {
    const char* v = std::getenv("FOGCAL_TEST_COMMIT_PAUSE_S");
    return v != nullptr ? std::atof(v) : 0.0;
  }();
  if (pause_s > 0.0) std::this_thread::sleep_for(std::chrono::duration<double>(pause_s));
}

void kill_children() {
  for (const pid_t pid : output_registry().children) {
    ::kill(pid, SIGKILL);
    ::waitpid(pid, nullptr, 0);
  }
  output_registry().children.clear();
}

}  // namespace

void check_output_path(const fs::path& path, bool force) {
  if (path.empty()) throw InputError("output path is empty");
  const OutputTransaction* tx = OutputTransaction::active();
  const fs::path where = tx != nullptr ? tx->location(path) : path;
  std::error_code ec;
  if (fs::is_directory(where, ec)) throw_input_error(path.string(), 0, "is a directory");
  if (is_input_file(path)) {
    throw_input_error(path.string(), 0,
                      "is an input of this run; write the output to another file");
  }
  if (fs::exists(fs::symlink_status(where, ec)) && !force) {
    throw_input_error(path.string(), 0, "exists already; pass --force to overwrite it");
  }
  const fs::path parent = path.parent_path();
  if (!parent.empty() && !fs::is_directory(where.parent_path(), ec)) {
    throw_input_error(path.string(), 0, fmt::format("folder '{}' does not exist", parent.string()));
  }
}

// --- OutputTransaction -----------------------------------------------------------------------

OutputTransaction::OutputTransaction() {
  const Lock lock(output_registry().mutex);
  if (output_registry().active != nullptr) {
    throw std::logic_error("an OutputTransaction is already open");
  }
  output_registry().active = this;
  record_input_files(true);
}

OutputTransaction::~OutputTransaction() {
  {
    const Lock lock(output_registry().mutex);
    if (output_registry().active == this) output_registry().active = nullptr;
    if (!committed_) discard_locked();
  }
  record_input_files(false);
}

void OutputTransaction::discard() {
  const Lock lock(output_registry().mutex);
  discard_locked();
}

void OutputTransaction::discard_locked() {
  if (committed_) return;  // published: nothing of it is staged any more
  std::error_code ec;
  for (const Staged& s : staged_) remove_temp(s.tmp);
  staged_.clear();
  in_folders_.clear();
  for (const Folder& f : folders_) fs::remove_all(f.staging, ec);
  folders_.clear();
}

OutputTransaction* OutputTransaction::active() {
  const Lock lock(output_registry().mutex);
  return output_registry().active;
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
  const Lock lock(output_registry().mutex);
  for (const fs::path& p : reserved_) {
    if (same_file(p, final)) {
      throw_input_error(final.string(), 0,
                        "would be written twice by this run; give each output its own file");
    }
  }
  reserved_.push_back(final);
}

fs::path OutputTransaction::location(const fs::path& final) const {
  const Lock lock(output_registry().mutex);
  if (folders_.empty()) return final;
  const fs::path n = normal(final);
  for (const Folder& f : folders_) {
    const fs::path rel = inside(n, f.root);
    if (!rel.empty()) return (f.staging / rel).lexically_normal();
  }
  return final;
}

void OutputTransaction::build_folder(const fs::path& root, const fs::path& staging, bool replace,
                                     std::vector<std::string> outputs) {
  const Lock lock(output_registry().mutex);
  folders_.push_back({root, staging, replace, std::move(outputs)});
}

void OutputTransaction::stage(const fs::path& tmp, const fs::path& final, bool force) {
  const Lock lock(output_registry().mutex);
  const fs::path where = location(final);
  if (where == final) {
    staged_.push_back({tmp, final, force});
    return;
  }
  // Inside a folder this job builds: under its name there now, published with the folder.
  std::error_code ec;
  fs::rename(tmp, where, ec);
  if (ec) throw_not_renamed(final, ec.value());
  forget_temp(tmp);
  in_folders_.push_back({where, final, force});
}

fs::path OutputTransaction::staged(const fs::path& final) const {
  const Lock lock(output_registry().mutex);
  for (const auto* list : {&staged_, &in_folders_}) {
    for (const Staged& s : *list) {
      if (same_file(s.final, final)) return s.tmp;
    }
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
  const Lock lock(output_registry().mutex);  // a signal waits for the whole commit
  std::vector<std::function<void()>> undo;
  std::vector<fs::path> old_files, old_folders;
  try {
    for (const Staged& s : staged_) {
      if (is_input_file(s.final)) {
        throw_input_error(s.final.string(), 0, "is an input of this run; it is not replaced");
      }
    }
    for (const Staged& s : staged_) {
      std::function<void()> back;
      fs::path old;
      publish_file(s.tmp, s.final, s.force, back, old);
      undo.push_back(std::move(back));
      if (!old.empty()) old_files.push_back(old);
      if (undo.size() == 1) pause_in_commit_for_tests();
    }
    for (const Folder& f : folders_) {
      if (!f.replace) {
        const int err = rename_noreplace(f.staging, f.root, true);
        if (err == EEXIST || err == ENOTEMPTY) throw_exists_meanwhile(f.root);
        if (err != 0) throw_not_renamed(f.root, err);
        undo.emplace_back([f] { ::rename(f.root.c_str(), f.staging.c_str()); });
        if (undo.size() == 1) pause_in_commit_for_tests();
        continue;
      }
      if (!holds_only(f.root, f.outputs)) {
        throw_input_error(f.root.string(), 0,
                          "now holds other files than a report (changed while this run "
                          "worked); nothing was replaced");
      }
      int err = rename_exchange(f.staging, f.root);
      if (unsupported(err)) {
        // Without an exchange: the old folder aside first, then the new one in.
        const fs::path aside = make_folder_beside(f.root, f.root);
        err = ::rename(f.root.c_str(), aside.c_str()) == 0 ? 0 : errno;
        if (err == 0 && ::rename(f.staging.c_str(), f.root.c_str()) != 0) {
          err = errno;
          ::rename(aside.c_str(), f.root.c_str());
        }
        if (err != 0) {
          ::rmdir(aside.c_str());
          throw_not_renamed(f.root, err);
        }
        undo.emplace_back([f, aside] {
          ::rename(f.root.c_str(), f.staging.c_str());
          ::rename(aside.c_str(), f.root.c_str());
        });
        old_folders.push_back(aside);
        continue;
      }
      if (err != 0) throw_not_renamed(f.root, err);
      undo.emplace_back([f] { rename_exchange(f.staging, f.root); });
      old_folders.push_back(f.staging);  // the old report, under the hidden name now
      if (undo.size() == 1) pause_in_commit_for_tests();
    }
  } catch (...) {
    for (auto it = undo.rbegin(); it != undo.rend(); ++it) (*it)();
    throw;
  }
  committed_ = true;
  std::error_code ec;
  for (const fs::path& p : old_files) remove_temp(p);
  for (const fs::path& p : old_folders) fs::remove_all(p, ec);
  staged_.clear();
}

// --- folders ---------------------------------------------------------------------------------

void create_output_folder(const fs::path& dir) {
  if (dir.empty()) throw InputError("output folder is empty");
  const Lock lock(output_registry().mutex);  // no folder made again after a signal's cleanup
  std::error_code ec;
  OutputTransaction* tx = OutputTransaction::active();
  const fs::path where = tx != nullptr ? tx->location(dir) : dir;
  if (fs::exists(fs::symlink_status(where, ec))) {
    if (!fs::is_directory(where, ec)) throw_input_error(dir.string(), 0, "is not a folder");
    return;
  }
  if (tx == nullptr || where != dir) {
    // No transaction (a library caller), or inside a folder this job builds already.
    fs::create_directories(where, ec);
    if (ec || !fs::is_directory(where, ec)) {
      throw_input_error(dir.string(), 0,
                        fmt::format("cannot create the output folder ({})",
                                    ec ? ec.message() : "a file is in the way"));
    }
    return;
  }
  // The outermost missing folder is built as a hidden sibling, published at commit.
  fs::path root = normal(dir);
  while (root.has_parent_path() && root.parent_path() != root &&
         !fs::exists(fs::symlink_status(root.parent_path(), ec))) {
    root = root.parent_path();
  }
  if (!fs::is_directory(root.parent_path(), ec)) {
    throw_input_error(dir.string(), 0,
                      fmt::format("cannot create the output folder ('{}' is not a folder)",
                                  root.parent_path().string()));
  }
  const fs::path staging = make_folder_beside(root, dir);
  tx->build_folder(root, staging, false);
  fs::create_directories(tx->location(dir), ec);
  if (ec) {
    throw_input_error(dir.string(), 0,
                      fmt::format("cannot create the output folder ({})", ec.message()));
  }
}

void create_report_folder(const fs::path& dir, const std::vector<fs::path>& outputs, bool force) {
  OutputTransaction* tx = OutputTransaction::active();
  std::error_code ec;
  if (tx != nullptr && force && tx->location(dir) == dir && fs::is_directory(dir, ec)) {
    std::vector<std::string> names;
    for (const fs::path& p : outputs) names.push_back(p.filename().string());
    if (holds_only(dir, names)) {
      const fs::path root = normal(dir);
      tx->build_folder(root, make_folder_beside(root, dir), true, std::move(names));
    }
  }
  create_output_folder(dir);
  for (const fs::path& p : outputs) check_output_path(p, force);
}

// --- signals and child programs --------------------------------------------------------------

void remove_outputs_on_signals() {
  static std::once_flag once;
  std::call_once(once, [] {
    sigset_t set;
    sigemptyset(&set);
    for (const int sig : {SIGINT, SIGTERM, SIGHUP}) {
      struct sigaction old {};
      // A signal ignored at start (a background job's SIGINT, nohup's SIGHUP) stays ignored.
      if (::sigaction(sig, nullptr, &old) == 0 && old.sa_handler != SIG_IGN) sigaddset(&set, sig);
    }
    ::pthread_sigmask(SIG_BLOCK, &set, nullptr);
    std::thread([set] {
      int sig = 0;
      while (::sigwait(&set, &sig) != 0) {
      }
      // Taken for good: a commit in progress ends first, nothing is staged after.
      output_registry().mutex.lock();
      kill_children();
      if (OutputTransaction* tx = output_registry().active) tx->discard();
      std::error_code ec;
      for (const fs::path& p : output_registry().temps) fs::remove(p, ec);
      ::signal(sig, SIG_DFL);
      sigset_t one;
      sigemptyset(&one);
      sigaddset(&one, sig);
      ::pthread_sigmask(SIG_UNBLOCK, &one, nullptr);
      ::raise(sig);
      ::_exit(128 + sig);
    }).detach();
  });
}

int run_output_program(const std::vector<std::string>& argv, const fs::path& stderr_file,
                       std::string& why) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t files;
  posix_spawnattr_t attr;
  ::posix_spawn_file_actions_init(&files);
  ::posix_spawn_file_actions_addopen(&files, 0, "/dev/null", O_RDONLY, 0);
  ::posix_spawn_file_actions_addopen(&files, 1, "/dev/null", O_WRONLY, 0);
  ::posix_spawn_file_actions_addopen(&files, 2, stderr_file.c_str(), O_WRONLY | O_TRUNC, 0);
  ::posix_spawnattr_init(&attr);
  sigset_t none, defaults;
  sigemptyset(&none);
  sigemptyset(&defaults);
  for (const int sig : {SIGINT, SIGTERM, SIGHUP, SIGPIPE}) sigaddset(&defaults, sig);
  ::posix_spawnattr_setsigmask(&attr, &none);
  ::posix_spawnattr_setsigdefault(&attr, &defaults);
  ::posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  pid_t pid = -1;
  int err = 0;
  {
    const Lock lock(output_registry().mutex);
    err = ::posix_spawnp(&pid, args[0], &files, &attr, args.data(), environ);
    if (err == 0) output_registry().children.push_back(pid);
  }
  ::posix_spawn_file_actions_destroy(&files);
  ::posix_spawnattr_destroy(&attr);
  if (err != 0) {
    why = fmt::format("cannot run {} ({})", argv[0], reason(err));
    return -1;
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  const Lock lock(output_registry().mutex);
  auto& c = output_registry().children;
  c.erase(std::remove(c.begin(), c.end(), pid), c.end());
  return status;
}

// --- temporary files -------------------------------------------------------------------------

namespace {

/// make_temp_beside, the file left open (the caller writes through `fd`, so no name is ever
/// created again after a signal removed it).
fs::path make_temp_open(const fs::path& final, int& fd) {
  const OutputTransaction* tx = OutputTransaction::active();
  const fs::path where = tx != nullptr ? tx->location(final) : final;
  const fs::path dir = where.parent_path();
  const std::string ext = final.extension().string();
  const fs::path name = fmt::format(".{}.fogcal-XXXXXX{}", final.filename().string(), ext);
  std::string tmpl = (dir.empty() ? name : dir / name).string();
  const Lock lock(output_registry().mutex);  // registered before a signal could miss it
  fd = ::mkstemps(tmpl.data(), static_cast<int>(ext.size()));
  if (fd < 0) {
    throw_input_error(final.string(), 0,
                      fmt::format("cannot be written (temporary file: {})", reason(errno)));
  }
  output_registry().temps.emplace_back(tmpl);
  ::fchmod(fd, file_mode());
  return tmpl;
}

}  // namespace

fs::path make_temp_beside(const fs::path& final) {
  int fd = -1;
  fs::path p = make_temp_open(final, fd);
  ::close(fd);
  return p;
}

void write_whole_file(const fs::path& path, std::string_view content, const fs::path& shown) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
  int err = fd < 0 ? errno : 0;
  for (std::size_t done = 0; err == 0 && done < content.size();) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) err = n < 0 ? errno : EIO;
    done += n > 0 ? static_cast<std::size_t>(n) : 0;
  }
  if (fd >= 0 && ::close(fd) != 0 && err == 0) err = errno;
  if (err != 0) {
    throw_input_error(shown.string(), 0, fmt::format("cannot be written ({})", reason(err)));
  }
}

TempFile::TempFile(const fs::path& near) : path_(make_temp_beside(near)) {}

TempFile::~TempFile() {
  remove_temp(path_);
}

// --- AtomicOutputFile ------------------------------------------------------------------------

AtomicOutputFile::AtomicOutputFile(fs::path path, bool force)
    : path_(std::move(path)), force_(force) {
  check_output_path(path_, force);
  if (OutputTransaction* tx = OutputTransaction::active()) tx->reserve(path_);
  int fd = -1;
  tmp_ = make_temp_open(path_, fd);  // created by mkstemp (O_EXCL), written through its fd
  file_ = ::fdopen(fd, "wb");
  if (file_ == nullptr) {
    const int err = errno;
    ::close(fd);
    remove_temp(tmp_);
    throw_input_error(path_.string(), 0, fmt::format("cannot be written ({})", reason(err)));
  }
  buffer_.reserve(kFlushBytes + 4096);
}

AtomicOutputFile::~AtomicOutputFile() {
  if (file_ != nullptr) std::fclose(file_);
  if (!committed_) remove_temp(tmp_);
}

void AtomicOutputFile::flush() {
  if (!buffer_.empty()) {
    errno = 0;
    if (errno_ == 0 && std::fwrite(buffer_.data(), 1, buffer_.size(), file_) != buffer_.size()) {
      errno_ = errno != 0 ? errno : EIO;
    }
    buffer_.clear();
  }
}

void AtomicOutputFile::write(std::string_view text) {
  buffer_.append(text);
  if (buffer_.size() >= kFlushBytes) flush();
}

void AtomicOutputFile::commit() {
  flush();
  errno = 0;
  if (std::fflush(file_) != 0 && errno_ == 0) errno_ = errno != 0 ? errno : EIO;
  if (std::fclose(file_) != 0 && errno_ == 0) errno_ = errno != 0 ? errno : EIO;
  file_ = nullptr;
  if (errno_ != 0) {
    throw_input_error(path_.string(), 0, fmt::format("write failed ({})", reason(errno_)));
  }
  stage_or_publish(tmp_, path_, force_);
  committed_ = true;
}

// --- ExternalOutputFile ----------------------------------------------------------------------

ExternalOutputFile::ExternalOutputFile(fs::path path, bool force)
    : path_(std::move(path)), force_(force) {
  check_output_path(path_, force);
  if (OutputTransaction* tx = OutputTransaction::active()) tx->reserve(path_);
  tmp_ = make_temp_beside(path_);
}

ExternalOutputFile::~ExternalOutputFile() {
  if (!committed_) remove_temp(tmp_);
}

void ExternalOutputFile::commit() {
  std::error_code ec;
  if (!fs::is_regular_file(tmp_, ec) || fs::file_size(tmp_, ec) == 0) {
    throw_input_error(path_.string(), 0, "was not produced");
  }
  stage_or_publish(tmp_, path_, force_);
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
