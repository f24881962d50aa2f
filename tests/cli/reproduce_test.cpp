// `fogcal reproduce --quick` end to end: every table parses, every figure is a valid PNG.
#include <cstdlib>
#include <fstream>
#include <initializer_list>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_test_util.hpp"

namespace fogcal {
namespace {

using testing::cli_scratch;
using testing::is_png;
using testing::run_cli;
using testing::slurp;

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

// One quick reproduction for the whole file.
class CliReproduce : public ::testing::Test {
 protected:
  static bool sanitized() {
    const char* s = std::getenv("FOGCAL_SANITIZED");
    return s != nullptr && std::string(s) == "1";
  }
  static void SetUpTestSuite() {
    if (sanitized()) return;
    dir_ = cli_scratch("reproduce") / "report";
    run_ = run_cli("reproduce --quick --seed 7 --out " + dir_.string());
  }
  void SetUp() override {
    // Two whole reproductions under the sanitizers (10-50x slower) exceed the test timeout; the
    // pieces they run are covered there by their own tests, and this test runs in Release.
    if (sanitized()) GTEST_SKIP() << "whole reproduction: Release only";
  }
  static std::filesystem::path dir_;
  static testing::CliRun run_;
};
std::filesystem::path CliReproduce::dir_;
testing::CliRun CliReproduce::run_;

// The first of `names` found on PATH, or "".
std::string find_program(std::initializer_list<const char*> names) {
  for (const char* n : names) {
    const std::string cmd = std::string("command -v ") + n + " > /dev/null 2>&1";
    if (std::system(cmd.c_str()) == 0) return n;
  }
  return {};
}

// Opens `page` in a headless browser with a script appended that, once the page has loaded,
// counts the images, those that did not decode (naturalWidth 0) and those not embedded as
// data: URIs, and the links that lead nowhere (an in-page anchor without its element, or any
// link off the page); returns the line it writes into the DOM, "" when none came back.
std::string browser_check(const std::string& browser, const std::filesystem::path& page,
                          const std::filesystem::path& scratch) {
  std::string html = slurp(page);
  const std::string script = R"(<script>
window.addEventListener('load', function () {
  var bad = 0, ext = 0, imgs = document.images;
  for (var i = 0; i < imgs.length; ++i) {
    if (!(imgs[i].complete && imgs[i].naturalWidth > 0)) ++bad;
    if (imgs[i].getAttribute('src').indexOf('data:') !== 0) ++ext;
  }
  var broken = [], links = document.querySelectorAll('a[href]');
  for (var k = 0; k < links.length; ++k) {
    var h = links[k].getAttribute('href');
    if (h.charAt(0) !== '#' || !document.getElementById(decodeURIComponent(h.slice(1)))) {
      broken.push(h);
    }
  }
  var p = document.createElement('pre');
  p.id = 'fogcal-check';
  p.textContent = 'CHECK images=' + imgs.length + ' broken_images=' + bad + ' external_images=' +
      ext + ' links=' + links.length + ' broken_links=[' + broken.join(' ') + '] END';
  document.body.appendChild(p);
});
</script>)";
  const std::size_t body = html.rfind("</body>");
  html.insert(body == std::string::npos ? html.size() : body, script);
  const auto checked = scratch / ("checked_" + page.filename().string());
  std::ofstream(checked, std::ios::binary) << html;
  const auto dom = scratch / (page.stem().string() + ".dom");
  const std::string cmd = browser +
                          " --headless --no-sandbox --disable-gpu --no-first-run "
                          "--virtual-time-budget=10000 --user-data-dir=" +
                          (scratch / "browser_profile").string() + " --dump-dom 'file://" +
                          checked.string() + "' > " + dom.string() + " 2> /dev/null";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const std::string out = slurp(dom);
  // The element the script added (its source, also in the DOM, holds the words too).
  const std::string element = "id=\"fogcal-check\">";
  std::size_t at = out.find(element);
  if (at == std::string::npos) return {};
  at += element.size();
  return out.substr(at, out.find(" END", at) - at);
}

int field(const std::string& line, const std::string& name) {
  const std::size_t at = line.find(" " + name + "=");
  return at == std::string::npos ? -1 : std::atoi(line.c_str() + at + name.size() + 2);
}

// The figures report.md shows (links to .png files).
std::vector<std::string> markdown_figures(const std::string& md) {
  std::vector<std::string> out;
  for (std::size_t at = md.find("]("); at != std::string::npos; at = md.find("](", at + 2)) {
    const std::size_t close = md.find(')', at);
    const std::string target = md.substr(at + 2, close - at - 2);
    if (target.size() >= 4 && target.compare(target.size() - 4, 4, ".png") == 0) {
      out.push_back(target);
    }
  }
  return out;
}

TEST_F(CliReproduce, QuickRunWritesAValidReportThatABrowserShows) {
  const auto& d = dir_;
  const auto& r = run_;
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find('\r'), std::string::npos) << "progress off a terminal: plain lines";
  const nlohmann::json j = nlohmann::json::parse(slurp(d / "results.json"));
  for (const char* key : {"table3", "figure4", "table5", "table6", "scenario", "seed"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["seed"].get<int>(), 7);
  // The full-IMU section: the same data, norm alone against all three sources.
  ASSERT_EQ(j["full_imu"]["coefficients"].size(), 24u);
  {
    const auto& kgx = j["full_imu"]["coefficients"][0];
    EXPECT_EQ(kgx["coefficient"], "Kgx");
    EXPECT_LT(kgx["full_std"].get<double>(), 0.1 * kgx["norm_std"].get<double>());
    EXPECT_LT(std::abs(kgx["full_error"].get<double>()), 5.0 * kgx["full_std"].get<double>());
    EXPECT_TRUE(j["full_imu"]["coefficients"][6]["norm_std"].is_null());  // Egxy alone
  }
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
  for (const std::string& target : markdown_figures(md)) {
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
  // The stamp at the top: version, commit, command line, seed.
  const std::string head = md.substr(0, md.find("## "));
  for (const char* s : {"fogcal ", "commit ", "reproduce --quick --seed 7", "seed 7"}) {
    EXPECT_NE(head.find(s), std::string::npos) << s << "\n" << head;
  }
  EXPECT_TRUE(j["git_commit"].is_string());
  EXPECT_EQ(j["command_line"].get<std::string>().find("reproduce --quick"), 7u);

  // report.html opens in a headless browser with every figure shown (embedded, decoded) and
  // no link leading nowhere. Last, so that a machine without a browser still checks the rest.
  const std::string browser =
      find_program({"chromium", "chromium-headless-shell", "chromium-browser", "google-chrome"});
  if (browser.empty()) {
    GTEST_SKIP() << "no headless browser on PATH (chromium or chromium-headless-shell; "
                    "`make deps` installs chromium)";
  }
  const auto scratch = d.parent_path() / "browser";
  std::filesystem::create_directories(scratch);
  const std::string html = slurp(d / "report.html");
  EXPECT_EQ(html.find("src=\"fig"), std::string::npos) << "figures must be embedded";
  const std::string line = browser_check(browser, d / "report.html", scratch);
  ASSERT_FALSE(line.empty()) << "the page did not load in " << browser;
  EXPECT_EQ(field(line, "images"), figures) << line;
  EXPECT_EQ(field(line, "broken_images"), 0) << line;
  EXPECT_EQ(field(line, "external_images"), 0) << line;
  EXPECT_GT(field(line, "links"), 5) << line;  // the table of contents at least
  EXPECT_NE(line.find("broken_links=[]"), std::string::npos) << line;

  // The check itself sees a broken image and a dangling link.
  const auto bad = scratch / "bad.html";
  std::ofstream(bad) << "<html><body><a href=\"#nowhere\">x</a><a href=\"fig.png\">y</a>"
                        "<img src=\"data:image/png;base64,AAAA\" alt=\"\"></body></html>";
  const std::string bad_line = browser_check(browser, bad, scratch);
  ASSERT_FALSE(bad_line.empty());
  EXPECT_EQ(field(bad_line, "broken_images"), 1) << bad_line;
  EXPECT_NE(bad_line.find("broken_links=[#nowhere fig.png]"), std::string::npos) << bad_line;
}

}  // namespace
}  // namespace fogcal
