// Inputs are regular files of bounded size; messages echo data safely.
#include "fogcal/core/input_file.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "fogcal/core/error.hpp"

namespace fs = std::filesystem;

namespace {

std::string message_of(const fs::path& p) {
  try {
    fogcal::check_input_file(p);
  } catch (const fogcal::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(InputFile, DevicesFifosAndFoldersAreRefusedByName) {
  EXPECT_NE(message_of("/dev/zero").find("character device"), std::string::npos);
  EXPECT_NE(message_of(fs::temp_directory_path()).find("directory"), std::string::npos);
  const fs::path fifo = fs::temp_directory_path() / ("fogcal_fifo_" + std::to_string(::getpid()));
  fs::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string m = message_of(fifo);  // must not block
  EXPECT_NE(m.find("FIFO"), std::string::npos) << m;
  EXPECT_NE(m.find(fifo.string()), std::string::npos) << m;
  fs::remove(fifo);
  EXPECT_NE(message_of("/nonexistent/x.csv").find("no such file"), std::string::npos);
}

TEST(InputFile, TheSizeCapIsEnforcedAndCanBeRaised) {
  const fs::path p = fs::temp_directory_path() / ("fogcal_cap_" + std::to_string(::getpid()));
  { std::ofstream(p) << std::string(100, 'x'); }
  fogcal::set_max_input_bytes(10);
  EXPECT_NE(message_of(p).find("--max-input-gib"), std::string::npos);
  fogcal::set_max_input_bytes(fogcal::kDefaultMaxInputBytes);
  EXPECT_EQ(fogcal::check_input_file(p), 100u);
  EXPECT_THROW(fogcal::set_max_input_bytes(0), fogcal::OptionError);
  fs::remove(p);
}

TEST(InputFile, FirstLineReadsABoundedHead) {
  const fs::path p = fs::temp_directory_path() / ("fogcal_head_" + std::to_string(::getpid()));
  { std::ofstream(p) << "t,gx\r\n1,2\n"; }
  EXPECT_EQ(fogcal::read_first_line(p), "t,gx");
  { std::ofstream(p) << std::string(200000, 'a'); }  // no newline at all
  EXPECT_EQ(fogcal::read_first_line(p, 1000).size(), 1000u);
  fs::remove(p);
}

TEST(Printable, LongAndBinaryTextIsTruncatedAndEscaped) {
  const std::string big(2'000'000, '7');
  const std::string s = fogcal::printable(big);
  EXPECT_LT(s.size(), 80u);
  EXPECT_NE(s.find("2000000 bytes"), std::string::npos);
  EXPECT_EQ(fogcal::printable(std::string("a\nb\x01\xff", 5)), "a\\x0Ab\\x01\\xFF");
}
