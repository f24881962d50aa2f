// libFuzzer self-test harness (not a real format): its "reader" throws fogcal::InputError for
// every input except one holding the planted word PLANTED, for which it throws a foreign
// exception -- the kind of finding the real harnesses look for. fuzz/selftest/run_test.sh runs
// fuzz/run.sh on it and requires a reported finding, so a broken runner cannot pass silently.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

#include "../fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return fogcal::fuzz::run_reader(data, size, ".txt", [](const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    if (text.find("PLANTED") != std::string::npos) throw std::logic_error("planted finding");
    throw fogcal::InputError(p.string() + ": not a planted input");
  });
}
