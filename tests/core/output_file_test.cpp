// Safe outputs: unique temporary names, staged commits, inputs never replaced.
#include "fogcal/core/output_file.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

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

TEST(OutputFile, FoldersAFailedJobCreatedAreRemovedAndOthersKept) {
  const fs::path d = scratch("folders");
  fs::create_directories(d / "old");
  {
    fogcal::OutputTransaction tx;
    fogcal::create_output_folder(d / "new" / "deeper");
    fogcal::create_output_folder(d / "old");  // exists: not the job's, never removed
    EXPECT_TRUE(fs::is_directory(d / "new" / "deeper"));
    fogcal::write_text_file(d / "new" / "deeper" / "x.txt", "x", false);
    // No commit: the job failed.
  }
  EXPECT_FALSE(fs::exists(d / "new"));
  EXPECT_TRUE(fs::is_directory(d / "old"));
  {
    fogcal::OutputTransaction tx;
    fogcal::create_output_folder(d / "kept");
    fogcal::write_text_file(d / "kept" / "y.txt", "y", false);
    tx.commit();
  }
  EXPECT_EQ(slurp(d / "kept" / "y.txt"), "y");
  { std::ofstream(d / "file") << "f"; }
  EXPECT_THROW(fogcal::create_output_folder(d / "file"), fogcal::InputError);
  EXPECT_THROW(fogcal::create_output_folder(d / "file" / "sub"), fogcal::InputError);
}
