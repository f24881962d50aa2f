#include "fogcal/calib/cramer_rao.hpp"

#include "fogcal/calib/observability.hpp"
#include "fogcal/calib/residual_noise.hpp"

namespace fogcal::calib {

CramerRaoBound cramer_rao_bound(const StaticPositions& data, const Coefficients& truth,
                                const GyroNoiseOptions& noise) {
  const ResidualNoise rn = residual_noise(data, truth, noise);
  return gauge_covariance(rn.whiten(residual_jacobian_observable(data.N, truth)), "attitude set");
}

}  // namespace fogcal::calib
