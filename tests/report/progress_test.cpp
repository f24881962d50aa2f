// The one progress reporter: a bar with ETA on a terminal, plain lines otherwise, or nothing.
#include "fogcal/report/progress.hpp"

#include <cstdio>
#include <string>

#include <gtest/gtest.h>

namespace fogcal::report {
namespace {

// What a reporter in `mode` writes for a stage advanced in four steps, then finished.
std::string run_stage(ProgressMode mode) {
  std::FILE* f = std::tmpfile();
  EXPECT_NE(f, nullptr);
  {
    ProgressOptions o;
    o.mode = mode;
    o.delay_s = 0.0;  // show even a quick stage
    o.redraw_s = 0.0;
    o.line_interval_s = 0.0;
    ProgressReporter p(f, o);
    const auto cb = p.counter("runs");
    for (int i = 1; i <= 4; ++i) cb(i, 4);
    p.finish();
  }
  std::rewind(f);
  std::string text;
  for (int c = std::fgetc(f); c != EOF; c = std::fgetc(f)) text += static_cast<char>(c);
  std::fclose(f);
  return text;
}

TEST(Progress, LinesModeWritesPlainLinesWithoutCarriageReturns) {
  const std::string t = run_stage(ProgressMode::lines);
  EXPECT_EQ(t.find('\r'), std::string::npos) << t;
  EXPECT_EQ(t.find('\x1b'), std::string::npos) << t;
  EXPECT_NE(t.find("runs: 25 % after"), std::string::npos) << t;
  EXPECT_NE(t.find("ETA"), std::string::npos) << t;
  EXPECT_NE(t.find("runs: done in"), std::string::npos) << t;
}

TEST(Progress, BarModeRedrawsOneLineWithEta) {
  const std::string t = run_stage(ProgressMode::bar);
  EXPECT_NE(t.find("\rruns ["), std::string::npos) << t;
  EXPECT_NE(t.find("ETA"), std::string::npos) << t;
  EXPECT_NE(t.find("100 %"), std::string::npos) << t;
  EXPECT_EQ(t.back(), '\n');
}

TEST(Progress, QuietWritesNothingAndAFileIsNotATerminal) {
  EXPECT_TRUE(run_stage(ProgressMode::quiet).empty());
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    ProgressReporter p(f);
    EXPECT_EQ(p.mode(), ProgressMode::lines);  // automatic: not a TTY
  }
  std::fclose(f);
  ProgressReporter none(nullptr);
  EXPECT_EQ(none.mode(), ProgressMode::quiet);
}

TEST(Progress, QuickStagesStaySilent) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    ProgressOptions o;
    o.mode = ProgressMode::lines;  // default delay: 1 s
    ProgressReporter p(f, o);
    p.update("fast", 0.5);
    p.update("fast", 1.0);
  }
  EXPECT_EQ(std::ftell(f), 0L);
  std::fclose(f);
}

TEST(Progress, DurationsReadAsTime) {
  EXPECT_EQ(format_duration(3.3), "3.3 s");
  EXPECT_EQ(format_duration(42.0), "42 s");
  EXPECT_EQ(format_duration(185.0), "3 min 05 s");
  EXPECT_EQ(format_duration(3720.0), "1 h 02 min");
  EXPECT_EQ(format_duration(-1.0), "?");
}

}  // namespace
}  // namespace fogcal::report
