// write_figure: image format by extension, bands, labels, log axes, multi-panel pages.
#include "fogcal/report/figure.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "fogcal/core/error.hpp"
#include "fogcal/report/figure_style.hpp"

namespace fogcal::report {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

class FigureTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!gnuplot_available()) GTEST_SKIP() << "gnuplot is not installed";
    dir_ = fs::temp_directory_path() / ("fogcal_figure_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static Figure loglog() {
    Figure f;
    f.title = "band test";
    f.log_x = f.log_y = true;
    Series band;
    band.name = "b";
    band.x = {1, 10, 100};
    band.y_low = {0.5, 0.2, 0.05};
    band.y_high = {2, 0.6, 0.3};
    band.color = std::string(kOkabeIto[5]);
    band.in_key = false;
    Series line;
    line.name = "c";
    line.x = {1, 10, 100};
    line.y = {1, 0.4, 0.1};
    line.dash = 2;
    line.color = std::string(kOkabeIto[6]);
    f.series = {band, line};
    f.labels.push_back({"N −1/2", 10, 0.4, "", "left", 0.5, 0.0});
    Label corner{"corner", 0.98, 0.95, "", "right", 0, 0};
    corner.graph = true;
    f.labels.push_back(corner);
    return f;
  }
  fs::path dir_;
};

TEST_F(FigureTest, SvgAndPngByExtensionWithBandAndLabels) {
  write_figure(loglog(), dir_ / "f.svg", false);
  EXPECT_TRUE(fs::exists(dir_ / "f.svg"));
  EXPECT_FALSE(fs::exists(dir_ / "f.svg.png"));
  EXPECT_NE(slurp(dir_ / "f.svg").find("<svg"), std::string::npos);
  const std::string csv = slurp(dir_ / "f.csv");
  EXPECT_EQ(csv.rfind("b:x,b:y_low,b:y_high,c:x,c:y\n", 0), 0u) << csv;
  const std::string gp = slurp(dir_ / "f.gp");
  for (const char* s :
       {"set terminal svg", "set logscale x", "set logscale y", "filledcurves", "notitle", "dt 2",
        "lc rgb '#0072B2'", "set label 1 'N −1/2' at 10,0.4", "at graph 0.98,graph 0.95 right"}) {
    EXPECT_NE(gp.find(s), std::string::npos) << s << "\n" << gp;
  }
  write_figure(loglog(), dir_ / "g.png", false);
  EXPECT_TRUE(fs::exists(dir_ / "g.png"));
  EXPECT_NE(slurp(dir_ / "g.gp").find("set terminal pngcairo"), std::string::npos);
  // Existing files are kept without force.
  EXPECT_THROW(write_figure(loglog(), dir_ / "g.png", false), InputError);
  EXPECT_NO_THROW(write_figure(loglog(), dir_ / "g.png", true));
}

TEST_F(FigureTest, NameWithoutImageExtensionIsRefused) {
  Figure f;
  f.title = "plain";
  Series s;
  s.name = "s";
  s.x = {0, 1, 2};
  s.y = {1, 2, std::nan("")};  // non-finite values become empty fields
  f.series = {s};
  // The format follows the extension; any other name is refused, never renamed to .png.
  EXPECT_THROW(write_figure(f, dir_ / "fig6_static_error", false), InputError);
  EXPECT_THROW(write_figure(f, dir_ / "fig6.jpg", false), InputError);
  EXPECT_THROW(figure_files(dir_ / "a.b"), InputError);
  EXPECT_TRUE(fs::is_empty(dir_));
  EXPECT_TRUE(figure_files("").image.empty());
  write_figure(f, dir_ / "fig6_static_error.png", false);
  EXPECT_TRUE(fs::exists(dir_ / "fig6_static_error.png"));
  EXPECT_EQ(slurp(dir_ / "fig6_static_error.csv"), "s:x,s:y\n0,1\n1,2\n2,\n");
  const FigureFiles files = figure_files(dir_ / "a.b.svg");
  EXPECT_EQ(files.image, dir_ / "a.b.svg");
  EXPECT_EQ(files.csv, dir_ / "a.b.csv");
  EXPECT_EQ(files.script, dir_ / "a.b.gp");
}

// User names (file stems) are shown as they are: no subscript for "stale_preset".
TEST(GnuplotLiteral, EscapesEnhancedTextInUserNames) {
  EXPECT_EQ(gnuplot_literal("stale_preset"), "stale\\_preset");
  EXPECT_EQ(gnuplot_literal("a^b{c}@d&e~f\\g"), "a\\^b\\{c\\}\\@d\\&e\\~f\\\\g");
  EXPECT_EQ(method_style("my_set").label, "my\\_set");
  EXPECT_EQ(method_style("my_set").short_label, "my\\_set");
  EXPECT_EQ(method_style("NAFSA").label, method_style("nafsa").label);
  EXPECT_EQ(method_style("conventional").color, method_style("turntable").color);
}

TEST(GnuplotString, SingleQuotedWithQuotesDoubled) {
  EXPECT_EQ(gnuplot_string("plain"), "'plain'");
  EXPECT_EQ(gnuplot_string("it's"), "'it''s'");
  EXPECT_EQ(gnuplot_string("a \"b\" `c` \\n"), "'a \"b\" `c` \\n'");
  EXPECT_EQ(gnuplot_string("two\nlines"), "'two lines'");
}

// A title, legend entry, label or file name with backquotes is text: gnuplot runs `...` only
// inside double-quoted strings, and every text goes in single-quoted.
TEST_F(FigureTest, BackquotesInTitlesAndFileNamesRunNothing) {
  const fs::path marker = dir_ / "pwned";
  const std::string cmd = "`touch " + marker.string() + "`";
  Figure f = loglog();
  f.title = "title " + cmd + " it's \"quoted\"";
  f.xlabel = "x " + cmd;
  f.ylabel = "y $(touch " + marker.string() + ")";
  f.series[1].name = "series " + cmd;
  f.labels.push_back({"label " + cmd, 10, 0.2, "", "left", 0, 0});
  f.xtics = {{1, "tic " + cmd}, {10, "ten"}};
  // gnuplot runs in the figure's folder: a relative `touch pwned` would land in dir_ too.
  const fs::path odd = dir_ / "odd `touch pwned` 'name'.png";
  write_figure(f, odd, false);
  EXPECT_TRUE(fs::exists(odd));
  EXPECT_FALSE(fs::exists(marker)) << "a backquoted command ran";
  const std::string gp = slurp(dir_ / "odd `touch pwned` 'name'.gp");
  EXPECT_NE(gp.find("set title 'title `touch"), std::string::npos) << gp;
  EXPECT_NE(gp.find("it''s \"quoted\"'"), std::string::npos) << gp;
  EXPECT_NE(gp.find("'name''.png'"), std::string::npos) << gp;
  FigurePage page;
  page.title = "page " + cmd;
  page.panels = {f, loglog()};
  write_figure(page, dir_ / "page.svg", false);
  EXPECT_TRUE(fs::exists(dir_ / "page.svg"));
  EXPECT_FALSE(fs::exists(dir_ / "page.svg.png"));
  EXPECT_FALSE(fs::exists(marker)) << "a backquoted command ran";
}

TEST_F(FigureTest, PageIsOneImageWithPanels) {
  FigurePage page;
  page.title = "two panels";
  page.panels = {loglog(), loglog()};
  page.panels[1].title = "second";
  write_figure(page, dir_ / "page.png", false);
  EXPECT_TRUE(fs::exists(dir_ / "page.png"));
  const std::string gp = slurp(dir_ / "page.gp");
  EXPECT_NE(gp.find("set multiplot layout 2,1"), std::string::npos) << gp;
  EXPECT_NE(gp.find("unset multiplot"), std::string::npos);
  EXPECT_NE(slurp(dir_ / "page.csv").find("p2.c:y"), std::string::npos);
  Series bad;
  bad.name = "bad";
  bad.x = {1, 2};
  bad.y_low = {1};
  bad.y_high = {2, 3};
  Figure f = loglog();
  f.series.push_back(bad);
  EXPECT_THROW(write_figure(f, dir_ / "bad.png", false), InputError);
}

}  // namespace
}  // namespace fogcal::report
