#include "fogcal/noise/allan.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <fmt/format.h>

#include "fogcal/core/error.hpp"
#include "fogcal/noise/allan_confidence.hpp"

// The inner kernels are compiled twice, for AVX2 and baseline x86-64, and chosen at load time
// (GCC/Clang function multi-versioning). Not under sanitizers (ifunc resolvers run before the
// sanitizer runtime is initialised).
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__)) && \
    !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
#define FOGCAL_NOISE_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define FOGCAL_NOISE_CLONES
#endif

namespace fogcal::noise {

namespace {

using i64 = std::int64_t;
using v4d = double __attribute__((vector_size(32)));

// Level-0 block length (doubles) of the streamed fast mode: its phase sums stay in L1/L2.
constexpr i64 kBlock = 4096;

// sum_{j<count} (c[j+2m] - 2 c[j+m] + c[j])^2 : the overlapping second differences of a phase
// array (eq. 10 times 2 J m^2). Eight lanes of partial sums.
FOGCAL_NOISE_CLONES double sum_second_differences(const double* c, i64 count, i64 m) {
  v4d acc0 = {0, 0, 0, 0}, acc1 = {0, 0, 0, 0};
  const double* c1 = c + m;
  const double* c2 = c + 2 * m;
  i64 j = 0;
  for (; j + 8 <= count; j += 8) {
    // Unaligned loads by memcpy (a v4d-returning helper would change the ABI without AVX).
    v4d a0, a1, b0, b1, e0, e1;
    std::memcpy(&a0, c + j, sizeof a0);
    std::memcpy(&a1, c + j + 4, sizeof a1);
    std::memcpy(&b0, c1 + j, sizeof b0);
    std::memcpy(&b1, c1 + j + 4, sizeof b1);
    std::memcpy(&e0, c2 + j, sizeof e0);
    std::memcpy(&e1, c2 + j + 4, sizeof e1);
    const v4d d0 = (e0 + a0) - 2.0 * b0;
    const v4d d1 = (e1 + a1) - 2.0 * b1;
    acc0 += d0 * d0;
    acc1 += d1 * d1;
  }
  const v4d acc = acc0 + acc1;
  double s = (acc[0] + acc[1]) + (acc[2] + acc[3]);
  for (; j < count; ++j) {
    const double d = (c2[j] + c[j]) - 2.0 * c1[j];
    s += d * d;
  }
  return s;
}

// c[0] = 0, c[i+1] = c[i] + (z[i] - ref), i < len; four-way so that the carried dependency is
// one add per four values.
FOGCAL_NOISE_CLONES void local_phase(const double* z, i64 len, double ref, double* c) {
  double acc = 0.0;
  c[0] = 0.0;
  i64 i = 0;
  for (; i + 4 <= len; i += 4) {
    const double a0 = z[i] - ref, a1 = z[i + 1] - ref, a2 = z[i + 2] - ref, a3 = z[i + 3] - ref;
    const double p1 = a0 + a1, p3 = a2 + a3;
    c[i + 1] = acc + a0;
    c[i + 2] = acc + p1;
    c[i + 3] = acc + (p1 + a2);
    acc += p1 + p3;
    c[i + 4] = acc;
  }
  for (; i < len; ++i) {
    acc += z[i] - ref;
    c[i + 1] = acc;
  }
}

// Pair means out[i] = (z[2i] + z[2i+1]) / 2, i < len/2.
FOGCAL_NOISE_CLONES void pair_means(const double* z, i64 pairs, double* out) {
  for (i64 i = 0; i < pairs; ++i) out[i] = 0.5 * (z[2 * i] + z[2 * i + 1]);
}

// One level of the streamed pyramid: its cluster sizes m' and their sums of squared second
// differences; values arrive in order (level 0 reads the input directly).
struct Level {
  std::vector<i64> mp;      // cluster sizes at this level (sorted)
  std::vector<double> sum;  // sum of squared second differences per m'
  i64 max_mp = 0;
  i64 block = kBlock;         // term starts processed per kernel call
  std::vector<double> buf;    // pending values (levels >= 1)
  std::vector<double> phase;  // local phase scratch
  std::vector<double> pairs;  // pair means on their way to the next level
  double carry = 0.0;         // unpaired value for the next level
  bool has_carry = false;
};

// Adds the terms j in [0, T) (clipped to j + 2m' <= len) of every m' of the level, for the
// contiguous values z[0..len).
void level_kernel(Level& L, const double* z, i64 len, i64 T) {
  const i64 need = std::min(len, T + 2 * L.max_mp);
  if (need <= 0) return;
  L.phase.resize(static_cast<std::size_t>(need + 1));
  // Local phase relative to the block's first value: the second differences are invariant to
  // a constant, and the sums stay small (no precision lost to a large mean or a drift).
  local_phase(z, need, z[0], L.phase.data());
  for (std::size_t k = 0; k < L.mp.size(); ++k) {
    const i64 mp = L.mp[k];
    const i64 count = std::min(T, need - 2 * mp + 1);
    if (count > 0) L.sum[k] += sum_second_differences(L.phase.data(), count, mp);
  }
}

class Pyramid {
 public:
  explicit Pyramid(std::vector<Level> levels) : levels_(std::move(levels)) {}

  void run(const double* y, i64 n) {
    Level& L0 = levels_[0];
    const i64 top = static_cast<i64>(levels_.size()) - 1;
    std::vector<double> pairs;
    for (i64 b = 0; b < n; b += L0.block) {
      const i64 T = std::min(L0.block, n - b);
      if (!L0.mp.empty()) level_kernel(L0, y + b, std::min(n - b, T + 2 * L0.max_mp), T);
      if (top >= 1) {
        // block is even, so pairs never straddle blocks except at the (dropped) end.
        pairs.resize(static_cast<std::size_t>(T / 2));
        pair_means(y + b, T / 2, pairs.data());
        push(1, pairs.data(), T / 2);
      }
    }
    for (i64 k = 1; k <= top; ++k) finish(k);
  }

  const std::vector<Level>& levels() const { return levels_; }

 private:
  void push(i64 k, const double* v, i64 count) {
    Level& L = levels_[static_cast<std::size_t>(k)];
    if (k + 1 < static_cast<i64>(levels_.size()) && count > 0) {
      // Pair means into the next level, carrying an odd value across pushes.
      std::vector<double>& out = L.pairs;
      out.clear();
      i64 i = 0;
      if (L.has_carry) {
        out.push_back(0.5 * (L.carry + v[0]));
        L.has_carry = false;
        i = 1;
      }
      const i64 pairs = (count - i) / 2;
      const std::size_t off = out.size();
      out.resize(off + static_cast<std::size_t>(pairs));
      pair_means(v + i, pairs, out.data() + off);
      i += 2 * pairs;
      if (i < count) {
        L.carry = v[i];
        L.has_carry = true;
      }
      push(k + 1, out.data(), static_cast<i64>(out.size()));
    }
    if (L.mp.empty()) return;
    L.buf.insert(L.buf.end(), v, v + count);
    const i64 keep = 2 * L.max_mp;
    i64 start = 0;
    while (static_cast<i64>(L.buf.size()) - start >= L.block + keep) {
      level_kernel(L, L.buf.data() + start, L.block + keep, L.block);
      start += L.block;
    }
    if (start > 0) L.buf.erase(L.buf.begin(), L.buf.begin() + start);
  }

  void finish(i64 k) {
    Level& L = levels_[static_cast<std::size_t>(k)];
    if (!L.mp.empty() && !L.buf.empty()) {
      const auto len = static_cast<i64>(L.buf.size());
      level_kernel(L, L.buf.data(), len, len);
      L.buf.clear();
    }
  }

  std::vector<Level> levels_;
};

// Level of cluster size m in the fast mode.
int fast_level(i64 m, i64 m0) {
  int k = 0;
  while ((m % (i64{2} << k)) == 0 && (m >> (k + 1)) >= m0) ++k;
  return k;
}

i64 max_cluster(std::size_t n, AllanKind kind) {
  const auto nn = static_cast<i64>(n);
  return kind == AllanKind::modified ? nn / 3 : (nn - 1) / 2;
}

// Phase of the mean-removed rates, x[0] = 0 .. x[n] (long double accumulation).
std::vector<double> phase_of(const double* y, std::size_t n) {
  long double mean = 0.0L;
  for (std::size_t i = 0; i < n; ++i) mean += y[i];
  mean /= static_cast<long double>(n);
  std::vector<double> x(n + 1);
  long double acc = 0.0L;
  x[0] = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    acc += static_cast<long double>(y[i]) - mean;
    x[i + 1] = static_cast<double>(acc);
  }
  return x;
}

double modified_from_phase(const std::vector<double>& x, i64 n, i64 m) {
  // e_i = x[i+2m] - 2x[i+m] + x[i]; S_j = sum_{i=j}^{j+m-1} e_i slid with Neumaier
  // compensation; MVAR = sum S_j^2 / (2 m^4 J).
  const i64 J = n - 3 * m + 2;
  auto e = [&](i64 i) { return (x[i + 2 * m] + x[i]) - 2.0 * x[i + m]; };
  double S = 0.0, comp = 0.0;
  for (i64 i = 0; i < m; ++i) S += e(i);
  auto add = [&](double v) {
    const double t = S + v;
    comp += std::abs(S) >= std::abs(v) ? (S - t) + v : (v - t) + S;
    S = t;
  };
  long double total = 0.0L;
  for (i64 j = 0; j < J; ++j) {
    const double s = S + comp;
    total += static_cast<long double>(s) * s;
    if (j + 1 < J) {
      add(e(j + m));
      add(-e(j));
    }
  }
  const double md = static_cast<double>(m);
  return static_cast<double>(total) / (2.0 * md * md * md * md * static_cast<double>(J));
}

double total_from_phase(const std::vector<double>& x, i64 n, i64 m) {
  auto xs = [&](i64 k) {
    if (k < 0) return 2.0 * x[0] - x[static_cast<std::size_t>(-k)];
    if (k > n) return 2.0 * x[static_cast<std::size_t>(n)] - x[static_cast<std::size_t>(2 * n - k)];
    return x[static_cast<std::size_t>(k)];
  };
  long double total = 0.0L;
  for (i64 i = 1; i <= n - 1; ++i) {
    const double d = (xs(i - m) + xs(i + m)) - 2.0 * x[static_cast<std::size_t>(i)];
    total += static_cast<long double>(d) * d;
  }
  const double md = static_cast<double>(m);
  return static_cast<double>(total) / (2.0 * md * md * static_cast<double>(n - 1));
}

void check_input(const double* y, std::size_t n, double dt_s, const AllanOptions& options) {
  options.validate();
  require_positive("dt_s", dt_s);
  if (n < 3) {
    throw_input_error("rate series", 0, fmt::format("{} samples; at least 3 are needed", n));
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(y[i])) {
      throw_input_error("rate series", 0, fmt::format("sample {} is not finite ({})", i, y[i]));
    }
  }
}

// Slopes, noise types, EDF and intervals of a curve whose m, tau_s and adev are set.
void add_confidence(AllanCurve& c) {
  const std::size_t k = c.size();
  c.edf.assign(k, 0.0);
  c.ci_low.assign(k, 0.0);
  c.ci_high.assign(k, 0.0);
  c.alpha.assign(k, 0);
  const double N = static_cast<double>(c.n) + 1.0;
  for (std::size_t i = 0; i < k; ++i) {
    // Least-squares slope of log adev against log tau within +-0.5 decade.
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    int cnt = 0;
    const double li = std::log10(c.tau_s[i]);
    for (std::size_t j = 0; j < k; ++j) {
      const double lj = std::log10(c.tau_s[j]);
      if (std::abs(lj - li) > 0.5 + 1e-12 || !(c.adev[j] > 0.0)) continue;
      const double ly = std::log10(c.adev[j]);
      sx += lj, sy += ly, sxx += lj * lj, sxy += lj * ly, ++cnt;
    }
    const double den = cnt * sxx - sx * sx;
    const double slope = (cnt >= 2 && den > 0.0) ? (cnt * sxy - sx * sy) / den : -0.5;
    // The model is a sum of power laws, convex in log-log: its noise exponent can only fall
    // (2 -> 0 -> -1 -> -2) as tau grows. A running minimum keeps a noisy dip of the last,
    // few-cluster points from being read as white PM (whose EDF is large there).
    int alpha = noise_alpha_from_slope(slope);
    if (i > 0) alpha = std::min(alpha, c.alpha[i - 1]);
    const double m = static_cast<double>(c.m[i]);
    double edf = c.kind == AllanKind::total ? edf_total_variance(N, m, alpha)
                                            : edf_overlapping_allan(N, m, alpha);
    if (!(edf > 0.0) || !std::isfinite(edf)) edf = 1.0;
    edf = std::max(edf, 1.0);
    c.alpha[i] = alpha;
    c.edf[i] = edf;
    if (c.adev[i] > 0.0) {
      const auto [lo, hi] = chi_square_interval(c.adev[i], edf, c.confidence);
      c.ci_low[i] = lo;
      c.ci_high[i] = hi;
    }
  }
}

AllanCurve empty_curve(std::size_t n, double dt_s, const AllanOptions& options) {
  AllanCurve c;
  c.n = n;
  c.dt_s = dt_s;
  c.kind = options.kind;
  c.overlap = options.overlap;
  c.confidence = options.confidence;
  c.min_cluster = options.min_cluster;
  c.m = allan_cluster_sizes(n, options);
  for (const i64 m : c.m) c.tau_s.push_back(static_cast<double>(m) * dt_s);
  c.stride.assign(c.m.size(), 1);
  if (options.kind == AllanKind::overlapping && options.overlap == AllanOverlap::fast) {
    for (std::size_t i = 0; i < c.m.size(); ++i) {
      c.stride[i] = i64{1} << fast_level(c.m[i], options.min_cluster);
    }
  }
  return c;
}

}  // namespace

std::string_view to_string(AllanKind kind) {
  return enum_name(kAllanKindNames, kind);
}

void AllanOptions::validate() const {
  if (per_decade < 8 || per_decade > 20) {
    throw_option_error("allan.per_decade", fmt::format("{} is outside [8, 20]", per_decade));
  }
  if (min_cluster < 16 || min_cluster > 4096) {
    throw_option_error("allan.min_cluster", fmt::format("{} is outside [16, 4096]", min_cluster));
  }
  require_in_range("allan.confidence", confidence, 1e-6, 1.0 - 1e-9);
  if (max_m < 0) throw_option_error("allan.max_m", fmt::format("{} is negative", max_m));
  for (std::size_t i = 0; i < cluster_sizes.size(); ++i) {
    if (cluster_sizes[i] < 1 || (i > 0 && cluster_sizes[i] <= cluster_sizes[i - 1])) {
      throw_option_error("allan.cluster_sizes",
                         fmt::format("entry {} ({}) must be >= 1 and above the previous one", i,
                                     cluster_sizes[i]));
    }
  }
}

std::vector<std::int64_t> allan_cluster_sizes(std::size_t n, const AllanOptions& options) {
  i64 limit = max_cluster(n, options.kind);
  if (options.max_m > 0) limit = std::min(limit, options.max_m);
  std::vector<i64> out;
  if (!options.cluster_sizes.empty()) {
    for (const i64 m : options.cluster_sizes) {
      if (m <= limit) out.push_back(m);
    }
    return out;
  }
  const i64 m0 = options.min_cluster;
  for (int i = 0;; ++i) {
    const double raw = std::pow(10.0, static_cast<double>(i) / options.per_decade);
    i64 m;
    if (raw < 2.0 * static_cast<double>(m0)) {
      m = static_cast<i64>(std::llround(raw));
    } else {
      const int k = static_cast<int>(std::floor(std::log2(raw / static_cast<double>(m0))));
      const double step = std::ldexp(1.0, k);
      m = static_cast<i64>(std::llround(raw / step)) << k;
    }
    if (m > limit) break;
    if (out.empty() || m > out.back()) out.push_back(m);
  }
  return out;
}

AllanCurve allan_deviation(const double* y, std::size_t n, double dt_s,
                           const AllanOptions& options) {
  check_input(y, n, dt_s, options);
  AllanCurve c = empty_curve(n, dt_s, options);
  c.adev.assign(c.size(), 0.0);
  const auto nn = static_cast<i64>(n);
  if (options.kind == AllanKind::overlapping && options.overlap == AllanOverlap::fast) {
    int top = 0;
    for (const i64 m : c.m) top = std::max(top, fast_level(m, options.min_cluster));
    std::vector<Level> levels(static_cast<std::size_t>(top + 1));
    for (const i64 m : c.m) {
      const int k = fast_level(m, options.min_cluster);
      Level& L = levels[static_cast<std::size_t>(k)];
      L.mp.push_back(m >> k);
      L.max_mp = std::max(L.max_mp, m >> k);
    }
    for (Level& L : levels) {
      L.sum.assign(L.mp.size(), 0.0);
      // Even (level 0 feeds pairs), and long enough that the lookahead 2 max m' of each
      // block does not dominate the cost.
      L.block = std::max(kBlock, 2 * L.max_mp);
    }
    Pyramid pyramid(std::move(levels));
    pyramid.run(y, nn);
    for (std::size_t i = 0; i < c.size(); ++i) {
      const int k = fast_level(c.m[i], options.min_cluster);
      const Level& L = pyramid.levels()[static_cast<std::size_t>(k)];
      const auto pos =
          static_cast<std::size_t>(std::find(L.mp.begin(), L.mp.end(), c.m[i] >> k) - L.mp.begin());
      const i64 mp = c.m[i] >> k;
      const i64 J = (nn >> k) - 2 * mp + 1;  // = floor((n - 2m)/2^k) + 1
      const double md = static_cast<double>(mp);
      c.adev[i] = std::sqrt(L.sum[pos] / (2.0 * md * md * static_cast<double>(J)));
    }
  } else {
    const std::vector<double> x = phase_of(y, n);
    for (std::size_t i = 0; i < c.size(); ++i) {
      const i64 m = c.m[i];
      double var;
      if (options.kind == AllanKind::overlapping) {
        const i64 J = nn - 2 * m + 1;
        const double md = static_cast<double>(m);
        var = sum_second_differences(x.data(), J, m) / (2.0 * md * md * static_cast<double>(J));
      } else if (options.kind == AllanKind::modified) {
        var = modified_from_phase(x, nn, m);
      } else {
        var = total_from_phase(x, nn, m);
      }
      c.adev[i] = std::sqrt(std::max(0.0, var));
    }
  }
  add_confidence(c);
  return c;
}

double allan_variance_direct(const double* y, std::size_t n, std::int64_t m, AllanKind kind,
                             std::int64_t stride) {
  const auto nn = static_cast<i64>(n);
  auto ybar = [&](i64 j) {
    double s = 0.0;
    for (i64 i = j; i < j + m; ++i) s += y[i];
    return s / static_cast<double>(m);
  };
  if (kind == AllanKind::overlapping) {
    double acc = 0.0;
    i64 count = 0;
    for (i64 j = 0; j + 2 * m <= nn; j += stride) {
      const double d = ybar(j + m) - ybar(j);
      acc += d * d;
      ++count;
    }
    return acc / (2.0 * static_cast<double>(count));
  }
  if (kind == AllanKind::modified) {
    std::vector<double> yb(static_cast<std::size_t>(nn - m + 1));
    for (i64 j = 0; j <= nn - m; ++j) yb[static_cast<std::size_t>(j)] = ybar(j);
    double acc = 0.0;
    const i64 J = nn - 3 * m + 2;
    for (i64 j = 0; j < J; ++j) {
      double inner = 0.0;
      for (i64 i = j; i < j + m; ++i) {
        inner += yb[static_cast<std::size_t>(i + m)] - yb[static_cast<std::size_t>(i)];
      }
      inner /= static_cast<double>(m);
      acc += inner * inner;
    }
    return acc / (2.0 * static_cast<double>(J));
  }
  // Total: the reflected phase sequence built explicitly (SP 1065 eq. 25).
  double mean = 0.0;
  for (i64 i = 0; i < nn; ++i) mean += y[i];
  mean /= static_cast<double>(nn);
  std::vector<double> x(static_cast<std::size_t>(nn + 1), 0.0);
  for (i64 i = 0; i < nn; ++i) x[static_cast<std::size_t>(i + 1)] = x[i] + (y[i] - mean);
  // x* over indices -(n-1) .. 2n-1, stored with offset n-1.
  const i64 off = nn - 1;
  std::vector<double> xs(static_cast<std::size_t>(3 * nn));
  for (i64 k = -off; k <= 2 * nn - 1; ++k) {
    double v;
    if (k < 0) {
      v = 2.0 * x[0] - x[static_cast<std::size_t>(-k)];
    } else if (k > nn) {
      v = 2.0 * x[static_cast<std::size_t>(nn)] - x[static_cast<std::size_t>(2 * nn - k)];
    } else {
      v = x[static_cast<std::size_t>(k)];
    }
    xs[static_cast<std::size_t>(k + off)] = v;
  }
  double acc = 0.0;
  for (i64 i = 1; i <= nn - 1; ++i) {
    const double d = xs[static_cast<std::size_t>(i - m + off)] -
                     2.0 * xs[static_cast<std::size_t>(i + off)] +
                     xs[static_cast<std::size_t>(i + m + off)];
    acc += d * d;
  }
  return acc /
         (2.0 * static_cast<double>(m) * static_cast<double>(m) * static_cast<double>(nn - 1));
}

AllanCurve allan_deviation_direct(const double* y, std::size_t n, double dt_s,
                                  const AllanOptions& options) {
  check_input(y, n, dt_s, options);
  AllanCurve c = empty_curve(n, dt_s, options);
  for (std::size_t i = 0; i < c.size(); ++i) {
    c.adev.push_back(std::sqrt(allan_variance_direct(y, n, c.m[i], options.kind, c.stride[i])));
  }
  add_confidence(c);
  return c;
}

}  // namespace fogcal::noise
