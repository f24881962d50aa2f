/// @file
/// Static multi-position simulator: a FOG triad with "truth" coefficients dwells at each
/// attitude of a set and senses the Earth rate; noise per gyro_noise.hpp. Dwell k starts at
/// k (dwell_s + transition_s) s and the noise runs on between dwells. Two modes:
/// - means (default): the per-position mean outputs drawn from their exact joint distribution
///   (noise/dwell_covariance.hpp: white noise, flicker bias instability correlating the dwells,
///   rate random walk), the same model the Cramér-Rao bound and the least-squares weights use;
///   fast enough for Monte Carlo studies;
/// - samples: every raw sample at `rate_hz`, the noise generated in time
///   (noise/noise_generator.hpp), with quantisation and spikes; position means are then the
///   robust averages of the samples. The means of this mode test the covariance model of the
///   other (tests/sim/static_simulator_test.cpp).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "fogcal/io/samples.hpp"
#include "fogcal/model/coefficients.hpp"
#include "fogcal/model/static_positions.hpp"
#include "fogcal/sim/gyro_noise.hpp"

namespace fogcal {

struct StaticSimOptions {
  Coefficients truth = Coefficients::paper_preset();
  Geodetic site = Geodetic::from_degrees(45.7, 126.6, 0.0);  ///< the HEU laboratory
  std::vector<Attitude> attitudes;                           ///< empty = the 24 cube attitudes
  double dwell_s = 300.0;
  double rate_hz = 100.0;
  GyroNoiseOptions noise;
  bool samples = false;       ///< generate raw samples (slower)
  double transition_s = 0.0;  ///< time between dwells (samples mode: a rate-table move)
  std::uint64_t seed = 1;

  void validate() const;  ///< OptionError naming the field
};

struct StaticSimResult {
  StaticPositions positions;         ///< per-position means (with the true attitudes)
  std::optional<SampleLog> samples;  ///< raw samples when requested
};

StaticSimResult simulate_static(const StaticSimOptions& options);

}  // namespace fogcal
