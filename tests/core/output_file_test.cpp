// Safe outputs: unique temporary names, staged commits, inputs never replaced.
#include "fogcal/core/output_file.hpp"

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "fogcal/core/error.hpp"
#include "fogcal/core/input_file.hpp"

namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("fogcal_core_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

int files_in(const fs::path& d) {
  int n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(d)) ++n;
  return n;
}

}  // namespace

TEST(OutputFile, TemporaryNamesAreFreshAndNeverFollowAPlantedSymlink) {
  const fs::path d = scratch("symlink");
  const fs::path victim = d / "victim.txt";
  { std::ofstream(victim) << "keep"; }
  // The name the old writer used, planted as a symlink to another file.
  fs::create_symlink(victim, d / "out.csv.tmp-fogcal");
  fogcal::write_text_file(d / "out.csv", "data\n", false);
  EXPECT_EQ(slurp(victim), "keep");
  EXPECT_EQ(slurp(d / "out.csv"), "data\n");

  const fs::path a = fogcal::make_temp_beside(d / "x.png");
  const fs::path b = fogcal::make_temp_beside(d / "x.png");
  EXPECT_NE(a, b);
  EXPECT_EQ(a.extension(), ".png");
  EXPECT_EQ(a.filename().string().front(), '.');
  EXPECT_TRUE(fs::is_regular_file(a));
}

TEST(OutputFile, TransactionRenamesOnlyAtCommitAndCleansUpOtherwise) {
  const fs::path d = scratch("tx");
  {
    fogcal::OutputTransaction tx;
    fogcal::write_text_file(d / "a.txt", "a", false);
    fogcal::write_text_file(d / "b.txt", "b", false);
    EXPECT_FALSE(fs::exists(d / "a.txt"));
    EXPECT_FALSE(fs::exists(d / "b.txt"));
    tx.commit();
  }
  EXPECT_EQ(slurp(d / "a.txt"), "a");
  EXPECT_EQ(slurp(d / "b.txt"), "b");
  EXPECT_EQ(files_in(d), 2);

  const fs::path e = scratch("tx_abort");
  {
    fogcal::OutputTransaction tx;
    fogcal::write_text_file(e / "a.txt", "a", false);
    // An error after the first output: nothing is left behind, not even a temporary file.
  }
  EXPECT_EQ(files_in(e), 0);
}

TEST(OutputFile, OneFileCannotBeWrittenTwiceInOneJob) {
  const fs::path d = scratch("twice");
  fogcal::OutputTransaction tx;
  fogcal::write_text_file(d / "x.json", "1", false);
  EXPECT_THROW(fogcal::write_text_file(d / "x.json", "2", true), fogcal::InputError);
  EXPECT_THROW(tx.declare({d / "p.csv", d / "." / "p.csv"}, false, "--json/--out"),
               fogcal::InputError);
  try {
    tx.declare({d / "q.csv", d / "q.csv"}, false, "--json/--out");
    FAIL();
  } catch (const fogcal::InputError& err) {
    EXPECT_NE(std::string(err.what()).find("--json/--out"), std::string::npos) << err.what();
  }
}

TEST(OutputFile, AnInputIsNeverReplacedEvenWithForce) {
  const fs::path d = scratch("input");
  const fs::path p = d / "p.csv";
  { std::ofstream(p) << "position data\n"; }
  fogcal::check_input_file(p);
  EXPECT_NO_THROW(fogcal::write_text_file(d / "other.csv", "x", false));
  fogcal::OutputTransaction job;  // inputs are those of a job
  EXPECT_FALSE(fogcal::is_input_file(p));
  fogcal::check_input_file(p);
  EXPECT_TRUE(fogcal::is_input_file(p));
  EXPECT_THROW(fogcal::write_text_file(p, "result", true), fogcal::InputError);
  // Also through another name of the same file.
  fs::create_hard_link(p, d / "alias.csv");
  EXPECT_THROW(fogcal::write_text_file(d / "alias.csv", "result", true), fogcal::InputError);
  EXPECT_EQ(slurp(p), "position data\n");
  fogcal::clear_input_files();
  EXPECT_NO_THROW(fogcal::write_text_file(p, "result", true));
  job.commit();
  EXPECT_EQ(slurp(p), "result");
}

TEST(OutputFile, ExternalOutputsAreStagedToo) {
  const fs::path d = scratch("external");
  {
    fogcal::OutputTransaction tx;
    fogcal::ExternalOutputFile f(d / "plot.png", false);
    { std::ofstream(f.temp()) << "PNG"; }
    f.commit();
    EXPECT_FALSE(fs::exists(d / "plot.png"));
    tx.commit();
  }
  EXPECT_EQ(slurp(d / "plot.png"), "PNG");
  fogcal::ExternalOutputFile empty(d / "empty.png", false);
  EXPECT_THROW(empty.commit(), fogcal::InputError);  // the program wrote nothing
}

TEST(OutputFile, AFolderTheJobCreatesAppearsWholeAtCommitOnly) {
  const fs::path d = scratch("folders");
  fs::create_directories(d / "old");
  {
    fogcal::OutputTransaction tx;
    fogcal::create_output_folder(d / "new" / "deeper");
    fogcal::create_output_folder(d / "old");  // exists: used as it is
    // Built as a hidden sibling: nothing under the name yet.
    EXPECT_FALSE(fs::exists(d / "new"));
    fogcal::write_text_file(d / "new" / "deeper" / "x.txt", "x", false);
    EXPECT_EQ(slurp(fogcal::written_output(d / "new" / "deeper" / "x.txt")), "x");
    EXPECT_EQ(files_in(d), 2);  // old and the hidden .new.fogcal-XXXXXX
    // No commit: the job failed.
  }
  EXPECT_FALSE(fs::exists(d / "new"));
  EXPECT_TRUE(fs::is_directory(d / "old"));
  EXPECT_EQ(files_in(d), 1);
  {
    fogcal::OutputTransaction tx;
    fogcal::create_output_folder(d / "kept");
    fogcal::write_text_file(d / "kept" / "y.txt", "y", false);
    fogcal::write_text_file(d / "old" / "z.txt", "z", false);
    EXPECT_FALSE(fs::exists(d / "kept"));
    EXPECT_FALSE(fs::exists(d / "old" / "z.txt"));
    tx.commit();
  }
  EXPECT_EQ(slurp(d / "kept" / "y.txt"), "y");
  EXPECT_EQ(slurp(d / "old" / "z.txt"), "z");
  EXPECT_EQ(files_in(d), 2);
  EXPECT_EQ(files_in(d / "kept"), 1);
  { std::ofstream(d / "file") << "f"; }
  EXPECT_THROW(fogcal::create_output_folder(d / "file"), fogcal::InputError);
  EXPECT_THROW(fogcal::create_output_folder(d / "file" / "sub"), fogcal::InputError);
}

TEST(OutputFile, AFolderMadeMeanwhileByAnotherRunIsNotReplaced) {
  const fs::path d = scratch("folder_race");
  fogcal::OutputTransaction tx;
  fogcal::create_output_folder(d / "report");
  fogcal::write_text_file(d / "report" / "a.txt", "mine", false);
  fs::create_directories(d / "report");  // the other run won
  { std::ofstream(d / "report" / "a.txt") << "theirs"; }
  EXPECT_THROW(tx.commit(), fogcal::InputError);
  EXPECT_EQ(slurp(d / "report" / "a.txt"), "theirs");
}

TEST(OutputFile, AReportFolderIsReplacedWholeUnderForce) {
  const fs::path d = scratch("replace");
  const fs::path r = d / "report";
  fs::create_directories(r);
  { std::ofstream(r / "a.txt") << "old a"; }
  { std::ofstream(r / "b.txt") << "old b"; }
  const std::vector<fs::path> outputs = {r / "a.txt", r / "b.txt", r / "c.txt"};
  {
    fogcal::OutputTransaction tx;
    EXPECT_THROW(fogcal::create_report_folder(r, outputs, false), fogcal::InputError);
  }
  const auto inode = [](const fs::path& p) {
    struct stat st {};
    ::stat(p.c_str(), &st);
    return st.st_ino;
  };
  const auto before = inode(r);
  {
    fogcal::OutputTransaction tx;
    fogcal::create_report_folder(r, outputs, true);
    fogcal::write_text_file(r / "a.txt", "new a", true);
    fogcal::write_text_file(r / "c.txt", "new c", true);
    EXPECT_EQ(slurp(r / "a.txt"), "old a");  // untouched until commit
    tx.commit();
  }
  EXPECT_NE(inode(r), before);  // a new folder, swapped in whole
  EXPECT_EQ(slurp(r / "a.txt"), "new a");
  EXPECT_EQ(slurp(r / "c.txt"), "new c");
  EXPECT_FALSE(fs::exists(r / "b.txt"));  // the old report is gone, not mixed in
  EXPECT_EQ(files_in(d), 1);              // and so is its hidden copy

  // A folder that holds other files too is written into file by file, the others kept.
  { std::ofstream(r / "notes.txt") << "mine"; }
  {
    fogcal::OutputTransaction tx;
    fogcal::create_report_folder(r, outputs, true);
    fogcal::write_text_file(r / "a.txt", "newer a", true);
    tx.commit();
  }
  EXPECT_EQ(slurp(r / "notes.txt"), "mine");
  EXPECT_EQ(slurp(r / "a.txt"), "newer a");
  EXPECT_EQ(files_in(r), 3);
}

// Two runs writing one file without --force: exactly one wins, whatever the timing; the
// others fail naming the file and leave nothing behind.
TEST(OutputFile, OfManyRunsPublishingOneFileWithoutForceExactlyOneWins) {
  const fs::path d = scratch("race");
  constexpr int kRuns = 8;
  for (int round = 0; round < 5; ++round) {
    const fs::path target = d / ("same" + std::to_string(round) + ".json");
    std::vector<pid_t> pids;
    for (int i = 0; i < kRuns; ++i) {
      const pid_t pid = ::fork();
      ASSERT_GE(pid, 0);
      if (pid == 0) {
        int code = 0;
        try {
          fogcal::OutputTransaction tx;
          fogcal::write_text_file(target, "run " + std::to_string(i) + "\n", false);
          ::usleep(20000);  // every run passed the early check before any commits
          tx.commit();
        } catch (const fogcal::InputError& e) {
          code = std::string(e.what()).find(target.string()) != std::string::npos &&
                         std::string(e.what()).find("--force") != std::string::npos
                     ? 4
                     : 9;
        }
        ::_exit(code);
      }
      pids.push_back(pid);
    }
    int winners = 0, losers = 0;
    for (const pid_t pid : pids) {
      int status = 0;
      ::waitpid(pid, &status, 0);
      ASSERT_TRUE(WIFEXITED(status));
      winners += WEXITSTATUS(status) == 0 ? 1 : 0;
      losers += WEXITSTATUS(status) == 4 ? 1 : 0;
    }
    EXPECT_EQ(winners, 1);
    EXPECT_EQ(losers, kRuns - 1);
    EXPECT_EQ(slurp(target).rfind("run ", 0), 0u);
  }
  EXPECT_EQ(files_in(d), 5);  // no temporary file left
}

TEST(OutputFile, AFailedCommitPutsEveryOldFileBack) {
  const fs::path d = scratch("undo");
  { std::ofstream(d / "a.txt") << "old a"; }
  {
    fogcal::OutputTransaction tx;
    fogcal::write_text_file(d / "a.txt", "new a", true);  // replaced (--force) ...
    fogcal::write_text_file(d / "b.txt", "new b", false);
    { std::ofstream(d / "b.txt") << "theirs"; }  // ... but b.txt was taken meanwhile
    try {
      tx.commit();
      FAIL() << "the commit replaced b.txt";
    } catch (const fogcal::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("b.txt"), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(slurp(d / "a.txt"), "old a");
  EXPECT_EQ(slurp(d / "b.txt"), "theirs");
  EXPECT_EQ(files_in(d), 2);
}

TEST(OutputFile, AFailedWriteNamesTheSystemsReason) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  try {
    fogcal::write_whole_file("/dev/full", std::string(1 << 16, 'x'), "plot.csv");
    FAIL() << "a write to /dev/full succeeded";
  } catch (const fogcal::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("plot.csv"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("No space left"), std::string::npos) << e.what();
  }
}

TEST(OutputFile, AProgramWritingOutputsRunsWithItsStatusAndErrors) {
  const fs::path d = scratch("program");
  const fs::path err = fogcal::make_temp_beside(d / "err.txt");
  std::string why;
  const int status = fogcal::run_output_program({"sh", "-c", "echo oops >&2; exit 3"}, err, why);
  EXPECT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 3);
  EXPECT_EQ(slurp(err), "oops\n");
  EXPECT_EQ(fogcal::run_output_program({"fogcal-no-such-program"}, err, why), -1);
  EXPECT_NE(why.find("fogcal-no-such-program"), std::string::npos) << why;
}
