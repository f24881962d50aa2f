/// @file
/// Allan deviation of a uniformly sampled rate series y_0..y_{n-1} (sample interval dt_s, any
/// rate unit u; sample k is the mean rate over its interval). Notation: tau = m dt_s, the
/// cluster means ybar_j(m) = (1/m) sum_{i=j}^{j+m-1} y_i, the phase x_j = sum_{i<j} y_i
/// (j = 0..n, N = n + 1 phase points, in units of u*dt). All estimators are unbiased for
/// sigma^2(tau) of noise_terms.hpp.
///
/// Definitions (NIST SP 1065 eqs. 10, 14, 25):
///   overlapping  AVAR(m) = 1/(2 J) sum_{j=0}^{J-1} (ybar_{j+m} - ybar_j)^2,  J = n - 2m + 1
///   modified     MVAR(m) = 1/(2 J) sum_{j=0}^{J-1} [ (1/m) sum_{i=j}^{j+m-1}
///                          (ybar_{i+m} - ybar_i) ]^2,  J = n - 3m + 2
///   total        TOTVAR(m) = 1/(2 m^2 (N-2)) sum_{i=1}^{N-2} (x*_{i-m} - 2x*_i + x*_{i+m})^2
///                with x from the mean-removed rates and x* its reflection about both ends,
///                x*_{-j} = 2x_0 - x_j, x*_{n+j} = 2x_n - x_{n-j}.
///
/// Overlapping, `overlap = full`: the definition above for every m, O(n) per tau from one
/// array of phase (n+1 doubles, long-double accumulated from the mean-removed rates).
///
/// Overlapping, `overlap = fast` (default): with m0 = min_cluster, each m is assigned the
/// level k(m) = the largest k with 2^k | m and m / 2^k >= m0 (k = 0 when m < 2 m0). It then
/// evaluates the overlapping estimator at stride s = 2^k:
///     AVAR_s(m) = 1/(2 J_s) sum_{j=0}^{J_s-1} (ybar_{js+m} - ybar_{js})^2,
///     J_s = floor((n - 2m)/s) + 1,
/// which is *exactly* the fully overlapping AVAR with cluster m' = m/2^k of the level-k series
/// z^(k)_i = mean of y[i 2^k, (i+1) 2^k) (the decimation pyramid; the trailing n mod 2^k
/// samples are not needed because 2m is a multiple of 2^k). At k = 0 (all m < 2 m0) it is the
/// full definition. Every cluster of the full estimator is represented within a shift of
/// < m/m0 samples, so the EDF loss is negligible for m0 >= 16 (SP 1065 Table 5 is used as for
/// the full estimator). The pyramid is streamed, never stored: one pass over y computes the
/// level-0 sums in cache-sized blocks (local phase sums, all small m fused per block), and each
/// level's pair means flow into the next level's small buffer. Extra memory: O(levels *
/// (block + 4 m0)) doubles, no O(n) array; no pass over the data other than the one read.
/// The τ grid is the same for all kinds and modes (see allan_cluster_sizes), so fast and full
/// can be compared point by point.
///
/// Modified and total deviation: O(n) per tau from the phase array (one O(n) array).
///
/// Confidence intervals: EDF and chi-square interval of allan_confidence.hpp, at each tau with
/// the noise type from the local log-log slope of the computed curve (least-squares slope of
/// log adev over the points within +-0.5 decade), then made non-increasing in tau (running
/// minimum: the model is convex in log-log, so a falling tail of few clusters is noise, not
/// white PM with its large EDF). Modified deviation uses the overlapping
/// Table 5 EDF (an approximation; Greenhall's EDF algorithm is not implemented).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fogcal/core/enum_names.hpp"

namespace fogcal::noise {

enum class AllanKind { overlapping, modified, total };
inline constexpr EnumTable<AllanKind, 3> kAllanKindNames{{{AllanKind::overlapping, "overlapping"},
                                                          {AllanKind::modified, "modified"},
                                                          {AllanKind::total, "total"}}};
enum class AllanOverlap { fast, full };

std::string_view to_string(AllanKind kind);

struct AllanOptions {
  AllanKind kind = AllanKind::overlapping;
  /// Overlapping only: `fast` (strided at large m, see the file comment) or `full`.
  AllanOverlap overlap = AllanOverlap::fast;
  /// Log-spaced cluster sizes per decade, 8..20.
  int per_decade = 8;
  /// m0 of the fast mode (16..4096): m / 2^k >= m0. Also sets where the grid's m become
  /// multiples of 2^k (m >= 2 m0), for every kind and mode.
  int min_cluster = 16;
  /// Two-sided confidence level of ci_low / ci_high (0.683 = one sigma).
  double confidence = 0.682689492137086;
  /// Largest cluster size (0 = the largest the kind allows: (n-1)/2, modified n/3).
  std::int64_t max_m = 0;
  /// Explicit cluster sizes (sorted, unique, >= 1) instead of the log-spaced grid; sizes
  /// beyond the largest the kind allows are dropped.
  std::vector<std::int64_t> cluster_sizes;

  /// OptionError naming the field ("allan.per_decade", ...).
  void validate() const;
};

/// One Allan curve; parallel vectors, one entry per cluster size.
struct AllanCurve {
  std::vector<std::int64_t> m;
  std::vector<double> tau_s, adev, ci_low, ci_high, edf;
  std::vector<int> alpha;            ///< noise exponent used for the EDF (allan_confidence.hpp)
  std::vector<std::int64_t> stride;  ///< 2^k of the fast mode, 1 = exact definition
  std::size_t n = 0;                 ///< number of samples
  double dt_s = 0.0;
  AllanKind kind = AllanKind::overlapping;
  AllanOverlap overlap = AllanOverlap::fast;
  double confidence = 0.0;
  int min_cluster = 16;
  std::size_t size() const { return m.size(); }
};

/// The cluster sizes used for n samples: m_i = round(10^{i/per_decade}) for m < 2 m0, and for
/// larger m rounded to the nearest multiple of 2^k, k = floor(log2(m/m0)); unique, up to the
/// kind's limit (or options.max_m); or options.cluster_sizes when given.
std::vector<std::int64_t> allan_cluster_sizes(std::size_t n, const AllanOptions& options);

/// The Allan-type deviation of y (definitions above). Validates the options; OptionError
/// "dt_s" unless dt_s > 0, InputError when n < 3 or a sample is not finite.
AllanCurve allan_deviation(const double* y, std::size_t n, double dt_s,
                           const AllanOptions& options = {});
inline AllanCurve allan_deviation(const std::vector<double>& y, double dt_s,
                                  const AllanOptions& options = {}) {
  return allan_deviation(y.data(), y.size(), dt_s, options);
}

/// The textbook double loop of the definitions (cluster means summed explicitly, O(n m) per
/// tau), at stride 1 (or at the fast mode's strides when options.overlap == fast and kind is
/// overlapping): the reference for tests. Same grid, EDF and intervals as allan_deviation.
AllanCurve allan_deviation_direct(const double* y, std::size_t n, double dt_s,
                                  const AllanOptions& options = {});

/// One variance value of the textbook definition (u^2): kind at cluster size m, overlapping
/// with the given stride (1 = fully overlapping, m = non-overlapping).
double allan_variance_direct(const double* y, std::size_t n, std::int64_t m, AllanKind kind,
                             std::int64_t stride = 1);

}  // namespace fogcal::noise
