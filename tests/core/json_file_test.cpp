// JSON input: only fogcal's error types leave, naming file and key; integers are integers.
#include "fogcal/core/json_file.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "fogcal/core/error.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

TEST(JsonFile, NumberOverflowNamesTheFile) {
  const fs::path p =
      fs::temp_directory_path() / ("fogcal_big_" + std::to_string(::getpid()) + ".json");
  { std::ofstream(p) << R"({"Kgx": 1e400})"; }
  try {
    fogcal::read_json_file(p);
    FAIL();
  } catch (const fogcal::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos) << e.what();
  }
  fs::remove(p);
}

TEST(JsonFile, IntegersAreNotRoundedOrWrapped) {
  EXPECT_EQ(fogcal::json_integer(json(3), "s", "runs", 1, 100), 3);
  EXPECT_EQ(fogcal::json_integer(json(3.0), "s", "runs", 1, 100), 3);
  EXPECT_THROW(fogcal::json_integer(json(2.7), "s", "runs", 1, 100), fogcal::InputError);
  EXPECT_THROW(fogcal::json_integer(json(1e10), "s", "runs", 1, 1 << 30), fogcal::InputError);
  EXPECT_THROW(fogcal::json_integer(json(1e300), "s", "max_cycles", 1, 1 << 30),
               fogcal::InputError);
  EXPECT_THROW(fogcal::json_integer(json("3"), "s", "runs", 1, 100), fogcal::InputError);
  EXPECT_THROW(fogcal::json_seed(json(-1.5), "s", "seed"), fogcal::InputError);
  EXPECT_THROW(fogcal::json_seed(json(-1), "s", "seed"), fogcal::InputError);
  EXPECT_EQ(fogcal::json_seed(json(18446744073709551615ull), "s", "seed"), 18446744073709551615ull);
  try {
    fogcal::json_integer(json(2.7), "scenario.json", "runs", 1, 100);
  } catch (const fogcal::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("scenario.json"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("'runs'"), std::string::npos);
  }
}

TEST(JsonFile, WrongTypesBecomeInputErrors) {
  EXPECT_THROW(fogcal::json_string(json(0), "seg.json", "name"), fogcal::InputError);
  EXPECT_THROW(fogcal::json_number(json("x"), "seg.json", "lat_deg"), fogcal::InputError);
  const json j = {{"a", 1}};
  EXPECT_THROW(fogcal::with_json_errors("f.json", [&] { return j.at("b").get<int>(); }),
               fogcal::InputError);
}
