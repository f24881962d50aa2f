#include "fogcal/model/static_positions.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/detail/eigen_instances.hpp"
#include "fogcal/core/error.hpp"

namespace fogcal {

void StaticPositions::check_consistent(std::string_view source) const {
  const auto m = static_cast<std::size_t>(size());
  if (dwell_s.size() != m || start_s.size() != m || labels.size() != m ||
      (attitudes && attitudes->size() != m)) {
    throw_input_error(
        source, 0,
        fmt::format("{} positions but {} dwell times, {} start times, {} labels{}", m,
                    dwell_s.size(), start_s.size(), labels.size(),
                    attitudes ? fmt::format(", {} attitudes", attitudes->size()) : std::string()));
  }
  for (std::size_t k = 0; k < m; ++k) {
    if (!(dwell_s[k] > 0.0) || !std::isfinite(start_s[k])) {
      throw_input_error(source, 0,
                        fmt::format("position {}: dwell {} s at {} s is not valid", labels[k],
                                    dwell_s[k], start_s[k]));
    }
  }
  // Dwells in time order must not overlap.
  std::vector<std::size_t> order(m);
  for (std::size_t k = 0; k < m; ++k) order[k] = k;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return start_s[a] < start_s[b]; });
  for (std::size_t i = 1; i < m; ++i) {
    const std::size_t a = order[i - 1], b = order[i];
    if (start_s[b] < start_s[a] + dwell_s[a] - 1e-9 * std::max(1.0, dwell_s[a])) {
      throw_input_error(source, 0,
                        fmt::format("positions {} and {} overlap in time ({} s + {} s > {} s)",
                                    labels[a], labels[b], start_s[a], dwell_s[a], start_s[b]));
    }
  }
}

void StaticPositions::assume_back_to_back() {
  start_s.clear();
  double t = 0.0;
  for (double d : dwell_s) {
    start_s.push_back(t);
    t += d;
  }
}

StaticPositions StaticPositions::select(const std::vector<int>& rows) const {
  StaticPositions out;
  out.N.resize(static_cast<Eigen::Index>(rows.size()), 3);
  if (attitudes) out.attitudes.emplace();
  out.site = site;
  const bool timed = start_s.size() == dwell_s.size();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto r = static_cast<std::size_t>(rows[i]);
    out.N.row(static_cast<Eigen::Index>(i)) = N.row(rows[i]);
    out.dwell_s.push_back(dwell_s[r]);
    if (timed) out.start_s.push_back(start_s[r]);
    out.labels.push_back(labels[r]);
    if (attitudes) out.attitudes->push_back((*attitudes)[r]);
  }
  return out;
}

int StaticPositions::quadric_rank() const {
  const Eigen::Index m = N.rows();
  if (m == 0) return 0;
  const double scale = N.rowwise().norm().maxCoeff();
  if (!(scale > 0.0)) return 0;
  Eigen::MatrixXd Q(m, 10);
  for (Eigen::Index k = 0; k < m; ++k) {
    const double x = N(k, 0) / scale, y = N(k, 1) / scale, z = N(k, 2) / scale;
    Q.row(k) << x * x, y * y, z * z, x * y, x * z, y * z, x, y, z, 1.0;
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(Q);
  const Eigen::VectorXd s = svd.singularValues();
  int rank = 0;
  for (Eigen::Index i = 0; i < s.size(); ++i) {
    if (s[i] > 1e-3 * s[0]) ++rank;  // well above mean-output noise (~1e-4 relative)
  }
  return rank;
}

void StaticPositions::check_determinable(std::string_view source) const {
  if (size() < 9) {
    throw_input_error(source, 0,
                      fmt::format("{} positions; at least 9 distinct attitudes are needed to "
                                  "determine the 9 observable coefficient combinations",
                                  size()));
  }
  const int rank = quadric_rank();
  if (rank < 9) {
    throw_input_error(source, 0,
                      fmt::format("the {} positions span only {} of the 9 independent directions "
                                  "the Earth-rate norm needs (duplicated or too similar "
                                  "attitudes): the coefficients are undetermined",
                                  size(), rank));
  }
}

}  // namespace fogcal
