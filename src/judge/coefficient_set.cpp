#include "fogcal/judge/coefficient_set.hpp"

#include <cmath>
#include <map>

#include <fmt/format.h>

#include "fogcal/calib/gauge.hpp"
#include "fogcal/core/error.hpp"
#include "fogcal/core/json_file.hpp"

namespace fogcal::judge {

namespace {

// The matrix of a `covariance` object, in canonical order.
nav::CoefficientCovariance covariance_from_json(const nlohmann::json& c, std::string_view source) {
  if (!c.is_object() || !c.contains("order") || !c.contains("matrix")) {
    throw_input_error(source, 0, "'covariance' needs 'order' and 'matrix'");
  }
  const auto order = c["order"].get<std::vector<std::string>>();
  const nlohmann::json& m = c["matrix"];
  const std::size_t n = order.size();
  if (!m.is_array() || m.size() != n) {
    throw_input_error(
        source, 0, fmt::format("'covariance.matrix' must have {} rows (one per 'order' name)", n));
  }
  Eigen::MatrixXd a(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) {
    if (!m[i].is_array() || m[i].size() != n) {
      throw_input_error(source, 0,
                        fmt::format("'covariance.matrix' row {} must have {} numbers", i + 1, n));
    }
    for (std::size_t k = 0; k < n; ++k) {
      const double v = m[i][k].is_number() ? m[i][k].get<double>() : std::nan("");
      if (!std::isfinite(v)) {
        throw_input_error(
            source, 0, fmt::format("'covariance.matrix' [{}][{}] is not a number", i + 1, k + 1));
      }
      a(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) = v;
    }
  }
  const std::vector<std::string> observable(calib::kObservableNames.begin(),
                                            calib::kObservableNames.end());
  const std::vector<std::string> coefficients(kCoefficientNames.begin(), kCoefficientNames.end());
  if (order == observable) {
    const auto g = calib::observable_jacobian();
    return g * a * g.transpose();
  }
  if (order == coefficients) return a;
  throw_input_error(source, 0,
                    "'covariance.order' must list the 9 observable combinations (Kgx ... "
                    "Egyz+Egzy) or the 12 coefficients in canonical order");
}

}  // namespace

CoefficientSet coefficient_set_from_json(const nlohmann::json& j, std::string_view source,
                                         std::string name) {
  CoefficientSet s;
  s.name = std::move(name);
  s.source = std::string(source);
  s.coefficients = imu_coefficients_from_json(j, source);
  if (!j.is_object()) return s;
  if (j.contains("covariance")) {
    s.covariance = covariance_from_json(j["covariance"], source);
    s.covariance_from = "covariance";
  } else if (j.contains("std") && j["std"].is_object()) {
    nav::CoefficientCovariance c = nav::CoefficientCovariance::Zero();
    bool complete = true;
    for (int i = 0; i < kNumCoefficients; ++i) {
      const std::string key(kCoefficientNames[static_cast<std::size_t>(i)]);
      const auto it = j["std"].find(key);
      if (it == j["std"].end() || !it->is_number()) {
        complete = false;
        break;
      }
      c(i, i) = it->get<double>() * it->get<double>();
    }
    if (complete) {
      s.covariance = c;
      s.covariance_from = "std";
    }
  }
  return s;
}

CoefficientSet read_coefficient_set(const std::filesystem::path& path) {
  return coefficient_set_from_json(read_json_file(path), path.string(), path.stem().string());
}

std::vector<CoefficientSet> read_coefficient_sets(const std::vector<std::string>& paths) {
  std::vector<CoefficientSet> out;
  std::map<std::string, int> seen;
  for (const std::string& p : paths) {
    CoefficientSet s = read_coefficient_set(p);
    const int n = ++seen[s.name];
    if (n > 1) s.name += fmt::format("#{}", n);
    out.push_back(std::move(s));
  }
  return out;
}

nav::CoefficientCovariance error_covariance(const std::vector<Coefficients>& estimates,
                                            const Coefficients& truth) {
  using Vector = Eigen::Matrix<double, kNumCoefficients, 1>;
  nav::CoefficientCovariance c = nav::CoefficientCovariance::Zero();
  if (estimates.empty()) return c;
  const Vector t = Eigen::Map<const Vector>(truth.data());
  for (const auto& e : estimates) {
    const Vector d = Eigen::Map<const Vector>(e.data()) - t;
    c += d * d.transpose();
  }
  return c / static_cast<double>(estimates.size());
}

}  // namespace fogcal::judge
