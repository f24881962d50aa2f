// The simulated hand-rotated experiment the layout tests rewrite, and a CLI run read as JSON.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_test_util.hpp"

namespace fogcal::testing {

/// `fogcal simulate static --samples --rotations --dwell 40 --rate 50 --seed 11` (24 dwells of
/// 40 s at 50 Hz) written to a scratch directory, and its rows as text fields
/// t,Ngx,Ngy,Ngz,ax,ay,az,position.
struct RotationExperiment {
  using Row = std::vector<std::string>;
  std::filesystem::path dir;
  std::filesystem::path canonical;
  std::vector<Row> rows;

  explicit RotationExperiment(const std::string& scratch)
      : dir(cli_scratch(scratch)), canonical(dir / "rot.csv") {
    const CliRun r =
        run_cli("simulate static --samples --rotations --dwell 40 --rate 50 --seed 11 --out " +
                canonical.string());
    EXPECT_EQ(r.exit_code, 0) << r.output;
    std::ifstream in(canonical);
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, "t,Ngx,Ngy,Ngz,ax,ay,az,position");
    while (std::getline(in, line)) {
      Row row;
      std::stringstream ss(line);
      for (std::string f; std::getline(ss, f, ',');) row.push_back(f);
      EXPECT_EQ(row.size(), 8u) << line;
      rows.push_back(row);
    }
  }
};

/// Runs `fogcal <command> <file> <flags> --json <file>.<command>.json` and reads the JSON (empty,
/// with a failure recorded, when the command does not exit 0).
inline nlohmann::json run_json(const std::string& command, const std::filesystem::path& file,
                               const std::string& flags) {
  const std::filesystem::path json = file.string() + "." + command + ".json";
  std::filesystem::remove(json);
  const CliRun r =
      run_cli(command + " " + file.string() + " " + flags + " --json " + json.string());
  EXPECT_EQ(r.exit_code, 0) << command << " " << file << " " << flags << "\n" << r.output;
  if (r.exit_code != 0) return {};
  return read_json(json);
}

}  // namespace fogcal::testing
