// `fogcal reproduce --quick` end to end: every table parses, every figure is a valid PNG.
#include <cstdlib>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_test_util.hpp"

namespace fogcal {
namespace {

using testing::cli_scratch;
using testing::run_cli;
using testing::slurp;

bool is_png(const std::filesystem::path& p) {
  const std::string s = slurp(p);
  return s.size() > 100 && s.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0 &&
         s.find("IEND") != std::string::npos;
}

// Markdown tables: every row of a table has the header's column count.
int count_valid_tables(const std::string& md) {
  std::istringstream in(md);
  std::string line;
  int tables = 0;
  std::size_t cols = 0;
  bool in_table = false;
  while (std::getline(in, line)) {
    if (line.rfind("|", 0) == 0) {
      const auto n = static_cast<std::size_t>(std::count(line.begin(), line.end(), '|'));
      if (!in_table) {
        in_table = true;
        cols = n;
        ++tables;
      } else {
        EXPECT_EQ(n, cols) << line;
      }
    } else {
      in_table = false;
    }
  }
  return tables;
}

TEST(CliReproduce, QuickRunWritesAValidReport) {
  const auto d = cli_scratch("reproduce") / "report";
  // Under the sanitizers (10-50x slower) the static run is 2 h instead of 24 h.
  const char* sanitized = std::getenv("FOGCAL_SANITIZED");
  const std::string hours =
      sanitized != nullptr && std::string(sanitized) == "1" ? " --static-hours 2" : "";
  const auto r = run_cli("reproduce --quick --seed 7" + hours + " --out " + d.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(slurp(d / "results.json"));
  for (const char* key : {"table3", "figure4", "table5", "table6", "scenario", "seed"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["seed"].get<int>(), 7);
  // conventional (the turntable), OAFSA, NAFSA, LM, the stale preset and the exact truth.
  EXPECT_EQ(j["table5"]["rows"].size(), 6u);
  EXPECT_EQ(j["table6"]["rows"].size(), 6u);
  EXPECT_EQ(j["table5"]["rows"][0]["method"], "conventional");
  for (const auto& row : j["table5"]["rows"]) {
    EXPECT_TRUE(row["final_position_error_nmi"].is_number());
    EXPECT_GE(row["final_position_error_nmi"].get<double>(), 0.0);
  }
  for (const char* m : {"nafsa", "oafsa", "safsa", "lm", "turntable"}) {
    EXPECT_TRUE(j["table3"]["methods"].contains(m)) << m;
  }
  const std::string md = slurp(d / "report.md");
  EXPECT_GE(count_valid_tables(md), 5);
  // Every figure the report shows exists and is a PNG, with its CSV beside it.
  int figures = 0;
  for (std::size_t at = md.find("]("); at != std::string::npos; at = md.find("](", at + 2)) {
    const std::size_t close = md.find(')', at);
    const std::string target = md.substr(at + 2, close - at - 2);
    if (target.size() < 4 || target.compare(target.size() - 4, 4, ".png") != 0) continue;
    const auto png = d / target;
    EXPECT_TRUE(is_png(png)) << png;
    auto csv = png;
    csv.replace_extension(".csv");
    EXPECT_TRUE(std::filesystem::exists(csv)) << csv;
    ++figures;
  }
  EXPECT_GE(figures, 6);
  // A second run refuses to overwrite.
  const auto again = run_cli("reproduce --quick --out " + d.string());
  EXPECT_NE(again.exit_code, 0);
  EXPECT_NE(again.output.find("--force"), std::string::npos) << again.output;
}

}  // namespace
}  // namespace fogcal
