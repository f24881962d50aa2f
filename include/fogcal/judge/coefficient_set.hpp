/// @file
/// A coefficient set to judge: its coefficients (gyro, optionally accelerometer), a name, and
/// its uncertainty when the file states one, as a 12 x 12 covariance in canonical order:
///
///   covariance {order, matrix}  a recalibration result (calib/recalibration.hpp): the 9 x 9
///                               covariance of the observable combinations (order = their
///                               names), mapped to the 12 coefficients by dp/dq
///                               (calib/gauge.hpp; the antisymmetric parts are held), or a
///                               12 x 12 one (order = the 12 coefficient names);
///   std {Kgx: ..., ...}         else the per-coefficient standard deviations (diagonal; a null
///                               entry means none is known and gives no covariance);
///   neither                     no covariance (a fixed set: the prediction is exact).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "fogcal/model/imu_coefficients.hpp"
#include "fogcal/nav/error_sensitivity.hpp"

namespace fogcal::judge {

struct CoefficientSet {
  std::string name;    ///< the file's stem unless given
  std::string source;  ///< the file, or how the set was made
  ImuCoefficients coefficients;
  std::optional<nav::CoefficientCovariance> covariance;
  std::string covariance_from;  ///< "covariance", "std" or "" (none)
};

/// Reads any coefficients file (model/imu_coefficients.hpp) and its uncertainty (InputError
/// naming the file for a malformed covariance).
CoefficientSet coefficient_set_from_json(const nlohmann::json& j, std::string_view source,
                                         std::string name);
CoefficientSet read_coefficient_set(const std::filesystem::path& path);
/// Several files; names are the stems, made unique ("a", "a#2") when two files share one.
std::vector<CoefficientSet> read_coefficient_sets(const std::vector<std::string>& paths);

/// The error covariance of an estimator from its Monte Carlo estimates: the mean of
/// (estimate - truth)(estimate - truth)^T, bias included (a swarm held off the truth by its
/// box has a small spread but a large error), canonical order.
nav::CoefficientCovariance error_covariance(const std::vector<Coefficients>& estimates,
                                            const Coefficients& truth);

}  // namespace fogcal::judge
