#include "fogcal/io/positions_csv.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "fogcal/core/error.hpp"
#include "fogcal/io/static_data.hpp"
#include "fogcal/sim/static_simulator.hpp"
#include "io_test_util.hpp"

namespace fogcal {
namespace {

using testing::write_scratch;

std::string expect_input_error(const std::filesystem::path& p) {
  try {
    read_positions_csv(p);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError for " << p;
  return "";
}

std::string rows(int n, int start = 1) {
  std::string s;
  for (int k = start; k < start + n; ++k) {
    s += fmt::format("P{},300,{}.5,2,{}\n", k, k, 3 * k);
  }
  return s;
}

TEST(PositionsCsv, RoundTripIsExact) {
  const StaticSimResult r = simulate_static(StaticSimOptions{});
  const auto path = testing::scratch_dir("io") / "round.csv";
  write_positions_csv(path, r.positions, true);
  const StaticPositions back = read_positions_csv(path);
  EXPECT_EQ(back.N, r.positions.N);
  EXPECT_EQ(back.labels, r.positions.labels);
  EXPECT_EQ(back.dwell_s, r.positions.dwell_s);
  ASSERT_TRUE(back.attitudes.has_value());
  EXPECT_EQ(*back.attitudes, *r.positions.attitudes);
  EXPECT_THROW(write_positions_csv(path, r.positions, false), InputError);
}

TEST(PositionsCsv, WithoutAttitudes) {
  const auto p = write_scratch("noatt.csv", "position,dwell_s,Ngx,Ngy,Ngz\n" + rows(10));
  const StaticPositions s = read_positions_csv(p);
  EXPECT_EQ(s.size(), 10);
  EXPECT_FALSE(s.attitudes.has_value());
  EXPECT_DOUBLE_EQ(s.N(1, 0), 2.5);
}

TEST(PositionsCsv, BadInputsNameFileLineAndField) {
  const std::string h = "position,dwell_s,Ngx,Ngy,Ngz\n";
  EXPECT_NE(expect_input_error("/no/such/positions.csv").find("no such file"), std::string::npos);
  EXPECT_NE(expect_input_error(write_scratch("empty.csv", "")).find("empty"), std::string::npos);
  EXPECT_NE(expect_input_error(write_scratch("hdr.csv", "position,dwell,Ngx,Ngy,Ngz\n" + rows(10)))
                .find("dwell_s"),
            std::string::npos);
  std::string e =
      expect_input_error(write_scratch("nan.csv", h + rows(3) + "P9,300,nan,1,2\n" + rows(8, 10)));
  EXPECT_NE(e.find("nan.csv:5"), std::string::npos) << e;
  EXPECT_NE(e.find("Ngx"), std::string::npos) << e;
  e = expect_input_error(write_scratch("text.csv", h + rows(2) + "P9,300,1,abc,2\n" + rows(8, 10)));
  EXPECT_NE(e.find("text.csv:4"), std::string::npos) << e;
  EXPECT_NE(e.find("Ngy"), std::string::npos) << e;
  e = expect_input_error(write_scratch("trunc.csv", h + rows(10) + "P99,300,1,2"));
  EXPECT_NE(e.find("trunc.csv:12"), std::string::npos) << e;
  e = expect_input_error(write_scratch("few.csv", h + rows(8)));
  EXPECT_NE(e.find("at least 9"), std::string::npos) << e;
  e = expect_input_error(write_scratch("dupl.csv", h + rows(10) + rows(1)));
  EXPECT_NE(e.find("twice"), std::string::npos) << e;
  e = expect_input_error(write_scratch("dwell.csv", h + "P0,-5,1,2,3\n" + rows(10)));
  EXPECT_NE(e.find("dwell_s"), std::string::npos) << e;
  e = expect_input_error(write_scratch("extra.csv", "position,dwell_s,Ngx,Ngy,Ngz,foo\n"));
  EXPECT_NE(e.find("foo"), std::string::npos) << e;
  e = expect_input_error(write_scratch("headeronly.csv", h));
  EXPECT_NE(e.find("no data rows"), std::string::npos) << e;
}

TEST(PositionsCsv, InfiniteAndOutOfRangeValuesNameTheLineAndColumn) {
  const std::string h = "position,dwell_s,Ngx,Ngy,Ngz\n";
  std::string e = expect_input_error(write_scratch("inf.csv", h + rows(3) + "P9,300,inf,2,3\n"));
  EXPECT_NE(e.find("inf.csv:5:8"), std::string::npos) << e;
  EXPECT_NE(e.find("Ngx"), std::string::npos) << e;
  e = expect_input_error(write_scratch("big.csv", h + "P0,300,1e308,2,3\n" + rows(10)));
  EXPECT_NE(e.find("big.csv:2:"), std::string::npos) << e;
  EXPECT_NE(e.find("out of range"), std::string::npos) << e;
  e = expect_input_error(write_scratch("long.csv", h + "P0,1e300,1,2,3\n" + rows(10)));
  EXPECT_NE(e.find("dwell_s"), std::string::npos) << e;
}

TEST(StaticData, DetectsKinds) {
  EXPECT_EQ(detect_static_data_kind(write_scratch("k1.csv", "position,dwell_s,Ngx,Ngy,Ngz\n")),
            StaticDataKind::positions_csv);
  EXPECT_EQ(detect_static_data_kind(write_scratch("k2.csv", "t,Ngx,Ngy,Ngz\n")),
            StaticDataKind::samples_csv);
  EXPECT_EQ(detect_static_data_kind(write_scratch("k3.imu", "% x\n")), StaticDataKind::imu_log);
  EXPECT_THROW(detect_static_data_kind(write_scratch("k4.csv", "a,b\n")), InputError);
}

}  // namespace
}  // namespace fogcal
