#include "fogcal/model/coefficients.hpp"

#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "fogcal/core/error.hpp"
#include "fogcal/core/output_file.hpp"

namespace fogcal {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir() {
  fs::path d = fs::temp_directory_path() / ("fogcal_model_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

TEST(Coefficients, CanonicalOrderAndNames) {
  EXPECT_EQ(kCoefficientNames[0], "Kgx");
  EXPECT_EQ(kCoefficientNames[3], "wxo");
  EXPECT_EQ(kCoefficientNames[6], "Egxy");
  EXPECT_EQ(kCoefficientNames[11], "Egzy");
  for (int i = 0; i < kNumCoefficients; ++i) {
    EXPECT_EQ(coefficient_index(kCoefficientNames[static_cast<std::size_t>(i)]), i);
  }
  EXPECT_EQ(coefficient_index("Kgw"), -1);
  const Coefficients c = Coefficients::paper_preset();
  EXPECT_DOUBLE_EQ(c.E()(0, 1), c[Egxy]);
  EXPECT_DOUBLE_EQ(c.E()(2, 1), c[Egzy]);
  EXPECT_DOUBLE_EQ(c.K()(1, 1), c[Kgy]);
}

TEST(Coefficients, JsonRoundTripIsExact) {
  const fs::path f = temp_dir() / "c.json";
  fs::remove(f);
  const Coefficients c = Coefficients::paper_preset();
  write_coefficients(f, c, false);
  EXPECT_EQ(read_coefficients(f), c);
  EXPECT_THROW(write_coefficients(f, c, false), InputError);  // no overwrite without force
  EXPECT_NO_THROW(write_coefficients(f, c, true));
}

TEST(Coefficients, JsonErrorsNameTheField) {
  nlohmann::json j = Coefficients::paper_preset();
  j.erase("Egzx");
  try {
    coefficients_from_json(j, "x.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("Egzx"), std::string::npos);
  }
  j = Coefficients::paper_preset();
  j["Kgq"] = 1.0;
  EXPECT_THROW(coefficients_from_json(j, "x.json"), InputError);
  j = Coefficients::paper_preset();
  j["Kgx"] = -3.0;
  EXPECT_THROW(coefficients_from_json(j, "x.json"), InputError);
  j = Coefficients::paper_preset();
  j["wxo"] = "abc";
  EXPECT_THROW(coefficients_from_json(j, "x.json"), InputError);
  EXPECT_THROW(read_coefficients(temp_dir() / "missing.json"), InputError);
  const fs::path bad = temp_dir() / "bad.json";
  write_text_file(bad, "{ \"Kgx\": 1,", true);
  EXPECT_THROW(read_coefficients(bad), InputError);
}

}  // namespace
}  // namespace fogcal
