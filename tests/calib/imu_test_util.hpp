// Helpers of the full-IMU calibration tests.
#pragma once

#include <cstddef>

#include "fogcal/io/imu_dwells.hpp"
#include "fogcal/model/static_positions.hpp"

namespace fogcal::testing {

/// The gyro dwell means of IMU dwell data as the positions of the norm-only pipeline.
inline StaticPositions gyro_positions(const ImuDwellData& data) {
  StaticPositions pos;
  pos.N.resize(data.size(), 3);
  for (int k = 0; k < data.size(); ++k) {
    const ImuDwell& d = data.dwells[static_cast<std::size_t>(k)];
    pos.N.row(k) = d.gyro.transpose();
    pos.start_s.push_back(d.start_s);
    pos.dwell_s.push_back(d.dwell_s);
  }
  return pos;
}

}  // namespace fogcal::testing
