// Runs the fogcal CLI from tests: exit code and combined output.
#pragma once

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

namespace fogcal::testing {

struct CliRun {
  int exit_code = -1;
  std::string output;  ///< stdout and stderr
};

/// Runs shell command `cmd`, appends its stdout to `out`; its exit code (-1: did not exit).
inline int run_piped(const std::string& cmd, std::string& out) {
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (!pipe) return -1;
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) out.append(buf.data(), n);
  const int status = ::pclose(pipe);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

inline CliRun run_cli(const std::string& args) {
  CliRun r;
  // Appended, not `a + b + c`: GCC 12 at -O3 sees a false out-of-bounds copy in the chain of
  // temporaries once this is inlined into a unity batch (-Werror=array-bounds).
  std::string command = FOGCAL_CLI;
  command.append(" ").append(args).append(" 2>&1");
  r.exit_code = run_piped(command, r.output);
  return r;
}

struct CliStreams {
  int exit_code = -1;
  std::string out;  ///< stdout
  std::string err;  ///< stderr
};

/// Runs the CLI with stdout and stderr apart (stderr through a temporary file).
inline CliStreams run_cli_streams(const std::string& args) {
  char name[] = "/tmp/fogcal_stderr_XXXXXX";
  const int fd = ::mkstemp(name);
  if (fd >= 0) ::close(fd);
  CliStreams r;
  r.exit_code = run_piped(std::string(FOGCAL_CLI) + " " + args + " 2>" + name, r.out);
  std::ifstream in(name, std::ios::binary);
  r.err.assign(std::istreambuf_iterator<char>(in), {});
  std::filesystem::remove(name);
  return r;
}

inline std::filesystem::path cli_scratch(const std::string& name) {
  auto d = std::filesystem::temp_directory_path() /
           ("fogcal_cli_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

/// Whole file as a string (binary).
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

/// True when file `p` is a complete PNG image (signature and IEND chunk).
inline bool is_png(const std::filesystem::path& p) {
  const std::string s = slurp(p);
  return s.size() > 100 && s.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0 &&
         s.find("IEND") != std::string::npos;
}

/// Replaces the file's content by `text` (binary).
inline void spit(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary | std::ios::trunc) << text;
}

/// The JSON document in file `p`.
inline nlohmann::json read_json(const std::filesystem::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

}  // namespace fogcal::testing
