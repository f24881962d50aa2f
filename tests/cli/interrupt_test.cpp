// Outputs all or none (issue 21 item 5): a command interrupted by SIGINT or SIGTERM at any
// point, the commit included, leaves either nothing (or the old outputs, untouched) or all of
// its new outputs, and no temporary file; of concurrent runs writing one file without --force
// exactly one wins, the others exit 4 naming the file.
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../test_env.hpp"
#include "cli_test_util.hpp"

namespace fogcal {
namespace {

namespace fs = std::filesystem;
using testing::cli_scratch;
using testing::is_png;
using testing::slurp;

constexpr int kExitExists = 4;

/// Starts the CLI with `args` (no shell, so SIGINT is not ignored as in a background job),
/// stdout to /dev/null and stderr into `err` (or /dev/null); `pause_s` > 0 holds its commit.
pid_t start_cli(const std::vector<std::string>& args, const fs::path& err = {},
                double pause_s = 0.0) {
  const pid_t pid = ::fork();
  if (pid != 0) return pid;
  sigset_t none;
  sigemptyset(&none);
  ::sigprocmask(SIG_SETMASK, &none, nullptr);
  ::signal(SIGINT, SIG_DFL);
  ::signal(SIGTERM, SIG_DFL);
  const int out = ::open("/dev/null", O_WRONLY);
  const int e = err.empty() ? out : ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  ::dup2(out, 1);
  ::dup2(e, 2);
  if (pause_s > 0.0) ::setenv("FOGCAL_TEST_COMMIT_PAUSE_S", std::to_string(pause_s).c_str(), 1);
  std::vector<char*> argv{const_cast<char*>(FOGCAL_CLI)};
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  ::execv(FOGCAL_CLI, argv.data());
  ::_exit(127);
}

int wait_for(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}

/// The names of the temporary files and folders fogcal makes (`.<name>.fogcal-XXXXXX`) in
/// `dir`, one level down too.
std::vector<std::string> temporaries(const fs::path& dir) {
  std::vector<std::string> found;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.front() == '.' && name.find(".fogcal-") != std::string::npos) {
      found.push_back(e.path().string());
    }
  }
  return found;
}

ino_t inode(const fs::path& p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0 ? st.st_ino : 0;
}

/// Name -> content of every file in `dir`.
std::map<std::string, std::string> contents(const fs::path& dir) {
  std::map<std::string, std::string> m;
  for (const auto& e : fs::directory_iterator(dir)) m[e.path().filename().string()] = slurp(e);
  return m;
}

std::vector<std::string> reproduce_args(const fs::path& out, int seed, bool force) {
  std::vector<std::string> a = {
      "reproduce",          "--quick", "--quiet",        "--runs", "4",
      "--nav-runs",         "2",       "--static-hours", "1",      "--seed",
      std::to_string(seed), "--out",   out.string()};
  if (force) a.emplace_back("--force");
  return a;
}

/// A complete report of the run with `seed`: every file of the reference run's set, every
/// image whole, the JSON readable and of that seed.
::testing::AssertionResult complete_report(const fs::path& dir,
                                           const std::map<std::string, std::string>& reference,
                                           int seed) {
  const auto files = contents(dir);
  if (files.size() != reference.size()) {
    return ::testing::AssertionFailure()
           << dir << " holds " << files.size() << " files, a report " << reference.size();
  }
  for (const auto& [name, text] : files) {
    if (reference.count(name) == 0) return ::testing::AssertionFailure() << "stray " << name;
    if (fs::path(name).extension() == ".png" && !is_png(dir / name)) {
      return ::testing::AssertionFailure() << name << " is not a whole PNG";
    }
  }
  const auto j = nlohmann::json::parse(files.at("results.json"), nullptr, false);
  if (j.is_discarded() || j["seed"] != seed) {
    return ::testing::AssertionFailure() << "results.json is not that of seed " << seed;
  }
  if (files.at("report.html").find("</html>") == std::string::npos) {
    return ::testing::AssertionFailure() << "report.html is cut short";
  }
  return ::testing::AssertionSuccess();
}

// 20 interrupted reproductions: 16 at random moments of the run (fresh folder, or --force
// over an old report), 4 while the commit is held half done (FOGCAL_TEST_COMMIT_PAUSE_S).
TEST(CliInterruptReproduce, AKilledReproductionLeavesAWholeReportOrNoneAndNoTemporaries) {
  FOGCAL_RELEASE_ONLY("21 quick reproductions: tens of minutes under the sanitizers");
  const fs::path dir = cli_scratch("interrupt");
  const fs::path old = dir / "old";
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(wait_for(start_cli(reproduce_args(old, 1, false))), 0);
  const double run_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto old_files = contents(old);
  ASSERT_GT(old_files.size(), 30u);

  std::mt19937 rng(21);
  std::uniform_real_distribution<double> when(0.0, run_s);
  int nothing = 0, old_kept = 0, new_whole = 0, signalled = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const int sig = trial % 2 == 0 ? SIGINT : SIGTERM;
    const bool force = trial % 4 >= 2;
    const bool in_commit = trial >= 16;
    const fs::path work = dir / ("trial" + std::to_string(trial));
    fs::create_directories(work);
    const fs::path out = work / "report";
    if (force) fs::copy(old, out);
    const ino_t before = inode(out);
    const pid_t pid = start_cli(reproduce_args(out, 2, force), {}, in_commit ? 1.0 : 0.0);
    if (in_commit) {
      // The first publishing step is done (the folder appeared or was swapped): mid-commit.
      for (int i = 0; i < 4000 && inode(out) == before; ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      }
      ASSERT_NE(inode(out), before) << "trial " << trial << ": the commit never began";
    } else {
      std::this_thread::sleep_for(std::chrono::duration<double>(when(rng)));
    }
    ::kill(pid, sig);
    const int status = wait_for(pid);
    signalled += WIFSIGNALED(status) ? 1 : 0;
    EXPECT_TRUE(WIFSIGNALED(status) || (WIFEXITED(status) && WEXITSTATUS(status) == 0))
        << "trial " << trial << ": status " << status;
    EXPECT_EQ(temporaries(work), std::vector<std::string>{}) << "trial " << trial;
    if (!fs::exists(out)) {
      EXPECT_FALSE(force) << "trial " << trial << ": the old report vanished";
      ++nothing;
    } else if (inode(out) == before) {
      EXPECT_TRUE(force) << "trial " << trial;
      EXPECT_TRUE(contents(out) == old_files) << "trial " << trial << ": the old report changed";
      ++old_kept;
    } else {
      EXPECT_TRUE(complete_report(out, old_files, 2)) << "trial " << trial;
      ++new_whole;
    }
    if (in_commit) {
      EXPECT_NE(inode(out), before) << "trial " << trial << ": the commit undone";
    }
    fs::remove_all(work);
  }
  std::cout << "kill trials: 20 (" << signalled << " ended by the signal); no report " << nothing
            << ", old report untouched " << old_kept << ", new report whole " << new_whole
            << "; one run " << run_s << " s\n";
  EXPECT_GT(nothing + old_kept, 0) << "no kill landed before the commit: the test proved little";
}

// SIGKILL cannot be caught: it may leave the hidden folder, never a visible partial report.
TEST(CliInterruptReproduce, SigkillLeavesTheReportFolderHiddenUntilComplete) {
  FOGCAL_RELEASE_ONLY("a whole quick reproduction before its files: minutes under the sanitizers");
  const fs::path dir = cli_scratch("sigkill");
  const fs::path out = dir / "report";
  const pid_t pid = start_cli(reproduce_args(out, 3, false));
  // Killed once it has begun to stage its files (a file in the hidden folder).
  bool staging = false;
  for (int i = 0; i < 2400 && !staging; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
    for (const std::string& t : temporaries(dir)) staging = staging || fs::is_regular_file(t);
  }
  ::kill(pid, SIGKILL);
  wait_for(pid);
  ASSERT_TRUE(staging) << "no file was staged before the run ended";
  EXPECT_FALSE(fs::exists(out)) << "a partial report is visible";
}

// The cheap cases, in every build: a killed writer of one file leaves nothing.
TEST(CliInterrupt, AnInterruptedSimulationLeavesNoFile) {
  const fs::path dir = cli_scratch("interrupt_sim");
  for (const int sig : {SIGINT, SIGTERM, SIGHUP}) {
    const fs::path out = dir / "samples.csv";
    const pid_t pid =
        start_cli({"simulate", "static", "--samples", "--dwell", "500", "--out", out.string()});
    // Killed while it writes (its temporary file has appeared).
    for (int i = 0; i < 2000 && temporaries(dir).empty(); ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    ::kill(pid, sig);
    const int status = wait_for(pid);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == sig) << "status " << status;
    EXPECT_FALSE(fs::exists(out));
    EXPECT_EQ(temporaries(dir), std::vector<std::string>{});
  }
}

// Two loose files (no folder to rename whole): a signal that arrives after the first is in
// place waits for the second, so the pair is never seen half published.
TEST(CliInterrupt, ASignalInsideACommitOfTwoFilesWaitsForBoth) {
  const fs::path dir = cli_scratch("interrupt_pair");
  testing::spit(dir / "seg.json",
                R"({"rate_hz": 20, "segments": [{"type": "static", "duration_s": 60}]})");
  for (const int sig : {SIGINT, SIGTERM}) {
    const fs::path imu = dir / "imu.csv", truth = dir / "truth.csv";
    fs::remove(imu);
    fs::remove(truth);
    const pid_t pid =
        start_cli({"simulate", "trajectory", "--segments", (dir / "seg.json").string(), "--out",
                   imu.string(), "--truth", truth.string()},
                  {}, 0.5);
    for (int i = 0; i < 4000 && !fs::exists(imu) && !fs::exists(truth); ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    ASSERT_TRUE(fs::exists(imu) || fs::exists(truth)) << "the commit never began";
    ::kill(pid, sig);
    wait_for(pid);
    EXPECT_TRUE(fs::exists(imu) && fs::exists(truth)) << "half published";
    EXPECT_EQ(temporaries(dir), std::vector<std::string>{});
  }
}

// 8 runs at once writing one file without --force: one wins, 7 exit 4 with one error line
// naming the file; no temporary file is left.
void race(const fs::path& dir, const std::vector<std::string>& args, const fs::path& target) {
  constexpr int kRuns = 8;
  std::vector<pid_t> pids;
  for (int i = 0; i < kRuns; ++i) {
    pids.push_back(start_cli(args, dir / ("err" + std::to_string(i) + ".txt")));
  }
  int winners = 0, losers = 0;
  for (int i = 0; i < kRuns; ++i) {
    const int status = wait_for(pids[i]);
    ASSERT_TRUE(WIFEXITED(status)) << status;
    const std::string err = slurp(dir / ("err" + std::to_string(i) + ".txt"));
    if (WEXITSTATUS(status) == 0) {
      ++winners;
      continue;
    }
    EXPECT_EQ(WEXITSTATUS(status), kExitExists) << err;
    EXPECT_EQ(err.rfind("error: " + target.string() + ": exists already", 0), 0u) << err;
    EXPECT_NE(err.find("--force"), std::string::npos) << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    losers += WEXITSTATUS(status) == kExitExists ? 1 : 0;
  }
  std::cout << args[0] << ": " << winners << " of " << kRuns << " won, " << losers << " exited 4\n";
  EXPECT_EQ(winners, 1);
  EXPECT_EQ(losers, kRuns - 1);
  EXPECT_TRUE(fs::is_regular_file(target));
  EXPECT_EQ(temporaries(dir), std::vector<std::string>{});
}

TEST(CliInterrupt, OfEightRunsWritingOneFileWithoutForceExactlyOneWins) {
  const fs::path dir = cli_scratch("race");
  const fs::path csv = dir / "same.csv";
  race(dir, {"simulate", "static", "--samples", "--dwell", "200", "--out", csv.string()}, csv);
  const fs::path json = dir / "same.json";
  race(dir, {"recalibrate", csv.string(), "--out", json.string()}, json);
}

}  // namespace
}  // namespace fogcal
