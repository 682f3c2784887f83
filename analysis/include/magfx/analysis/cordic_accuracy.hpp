// Verification support for cordic_atan2 (not part of the bit-exact datapath): error against a
// reference (double atan2, Boost.Multiprecision near decision thresholds), statistics by input
// magnitude octave, and a threaded sweep over all pairs or a seeded sample (docs/cordic.md). In
// analysis/, not fixed/: it needs Boost.Multiprecision and threads, which the datapath does not.
#pragma once

#include <algorithm>
#include <atomic>
#include <bit>
#include <boost/math/constants/constants.hpp>
#include <boost/multiprecision/cpp_bin_float.hpp>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <limits>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "magfx/analysis/parallel_for.hpp"
#include "magfx/fixed/binary_angle.hpp"
#include "magfx/fixed/cordic_atan2.hpp"

namespace magfx::analysis {

using fixed::cordic_atan2;
using fixed::cordic_atan2_result;

/// Bound on |error_lsb_double - exact error| for W <= 40: double atan2 (glibc, <= 1 ulp) times
/// 2^W / (2 pi) (one more rounding) is within 4 ulp of a value < 2^(W-1) LSB, 4 * 2^(W-53) LSB;
/// the subtraction from an integer < 2^W adds <= 2^(W-53). Rounded up to 2^(W-48).
inline double reference_margin_lsb(int angle_bits) {
  return std::ldexp(1.0, angle_bits - 48);
}

/// Signed error (output LSB, in [-2^(W-1), 2^(W-1))) of binary angle `angle` against the exact
/// atan2(y, x), from double atan2: accurate to reference_margin_lsb(W).
inline double atan2_error_lsb(std::uint64_t angle, int angle_bits, std::int64_t y, std::int64_t x) {
  const double scale = std::ldexp(1.0, angle_bits) / (2.0 * std::numbers::pi);
  const double ref = std::atan2(static_cast<double>(y), static_cast<double>(x)) * scale;
  const double turn = std::ldexp(1.0, angle_bits);
  double e = static_cast<double>(angle) - ref;  // ref in (-2^(W-1), 2^(W-1)], angle in [0, 2^W)
  if (e >= turn / 2) e -= turn;
  if (e < -turn / 2) e += turn;
  return e;
}

/// The same error computed with 50 decimal digits (Boost.Multiprecision cpp_bin_float_50): used
/// only where the double result is within the margin of a threshold being decided.
inline double atan2_error_lsb_precise(std::uint64_t angle, int angle_bits, std::int64_t y,
                                      std::int64_t x) {
  using mp = boost::multiprecision::cpp_bin_float_50;
  const mp turn = ldexp(mp(1), angle_bits);
  const mp ref = atan2(mp(y), mp(x)) * turn / (2 * boost::math::constants::pi<mp>());
  mp e = mp(angle) - ref;
  if (e >= turn / 2) e -= turn;
  if (e < -turn / 2) e += turn;
  return static_cast<double>(e);
}

/// |error| > bound, decided exactly: double when clear by the margin, else the precise path.
inline bool atan2_error_exceeds(double err, double bound, std::uint64_t angle, int angle_bits,
                                std::int64_t y, std::int64_t x) {
  const double m = reference_margin_lsb(angle_bits);
  if (std::fabs(err) > bound + m) return true;
  if (std::fabs(err) < bound - m) return false;
  return std::fabs(atan2_error_lsb_precise(angle, angle_bits, y, x)) > bound;
}

/// Error statistics of the inputs whose length is in [2^octave, 2^(octave+1)).
struct cordic_octave_stats {
  std::uint64_t count = 0;                ///< pairs in the bin
  double max_abs_lsb = 0.0;               ///< max |error|, output LSB
  double sum_sq_lsb = 0.0;                ///< sum of squared errors (RMS = sqrt(sum / count))
  std::int64_t worst_y = 0, worst_x = 0;  ///< an input attaining max_abs_lsb
  [[nodiscard]] double rms_lsb() const {
    return count ? std::sqrt(sum_sq_lsb / static_cast<double>(count)) : 0.0;
  }
  /// One pair's error, standing for `weight` pairs with the same |error| (a folded sweep).
  void add(double err, std::int64_t y, std::int64_t x, std::uint64_t weight = 1) {
    count += weight;
    sum_sq_lsb += static_cast<double>(weight) * err * err;
    if (std::fabs(err) > max_abs_lsb) {
      max_abs_lsb = std::fabs(err);
      worst_y = y;
      worst_x = x;
    }
  }
  void merge(const cordic_octave_stats& o) {
    count += o.count;
    sum_sq_lsb += o.sum_sq_lsb;
    if (o.max_abs_lsb > max_abs_lsb) {
      max_abs_lsb = o.max_abs_lsb;
      worst_y = o.worst_y;
      worst_x = o.worst_x;
    }
  }
};

/// Octave of |(x, y)| > 0: floor(log2 sqrt(x^2 + y^2)) = floor((bit_width(x^2 + y^2) - 1) / 2),
/// exact in integers.
inline int magnitude_octave(std::int64_t y, std::int64_t x) {
  const auto r2 = static_cast<std::uint64_t>(x * x) + static_cast<std::uint64_t>(y * y);
  return (static_cast<int>(std::bit_width(r2)) - 1) / 2;
}

/// Result of a sweep.
struct cordic_sweep_result {
  std::vector<cordic_octave_stats> octaves;       ///< index = octave; (0, 0) is excluded
  std::uint64_t pairs = 0;                        ///< pairs evaluated (including (0, 0))
  std::uint64_t batch_mismatches = 0;             ///< batch() != operator() (must be 0)
  std::uint64_t angle_mismatches = 0;             ///< angle() != operator() (must be 0)
  std::uint64_t budget_violations = 0;            ///< |error| > cordic_atan2_error_bound_lsb
  std::int64_t first_bad_y = 0, first_bad_x = 0;  ///< an offending pair, if any
  double seconds = 0.0;                           ///< wall time

  /// Max |error| over octaves >= min_octave.
  [[nodiscard]] double max_error_from(int min_octave) const {
    double m = 0.0;
    for (std::size_t b = static_cast<std::size_t>(std::max(min_octave, 0)); b < octaves.size(); ++b)
      m = std::max(m, octaves[b].max_abs_lsb);
    return m;
  }
  /// Merged statistics over octaves >= min_octave.
  [[nodiscard]] cordic_octave_stats merged_from(int min_octave) const {
    cordic_octave_stats s;
    for (std::size_t b = static_cast<std::size_t>(std::max(min_octave, 0)); b < octaves.size(); ++b)
      s.merge(octaves[b]);
    return s;
  }
};

namespace detail {

/// The error budget of a pair as fixed + path_at_1 / |v| (the terms of
/// cordic_atan2_error_bound_lsb), checked exactly against each pair's error.
struct sweep_budget {
  double fixed_lsb, path_at_1_lsb;
  explicit sweep_budget(const fixed::cordic_atan2_config& cfg)
      : fixed_lsb(fixed::cordic_atan2_error_bound_lsb(
            cfg.angle_bits, cfg.iterations, cfg.xy_guard_bits, cfg.angle_guard_bits,
            cfg.final_rounding, std::numeric_limits<double>::infinity())),
        path_at_1_lsb(fixed::cordic_atan2_error_bound_lsb(cfg.angle_bits, cfg.iterations,
                                                          cfg.xy_guard_bits, cfg.angle_guard_bits,
                                                          cfg.final_rounding, 1.0) -
                      fixed_lsb) {}
  /// The bound at (x, y): |v| from the exact integer x^2 + y^2 (one rounding in sqrt).
  [[nodiscard]] double at(std::int32_t y, std::int32_t x) const {
    const double r2 = static_cast<double>(std::int64_t{x} * x + std::int64_t{y} * y);
    return fixed_lsb + path_at_1_lsb / std::sqrt(r2);
  }
};

/// One worker's part of a sweep, with its buffers.
struct sweep_part {
  cordic_sweep_result result;
  bool have_bad = false;
  std::vector<std::int32_t> y, x;
  std::vector<std::uint32_t> angles;
  sweep_part(std::size_t octaves, std::size_t row_length)
      : y(row_length), x(row_length), angles(row_length) {
    result.octaves.resize(octaves);
  }

  /// One pair: batch and angle() against operator(), error binned and checked against the
  /// budget; it stands for `weight` pairs of equal |error| and length (a folded sweep's orbit).
  void add(const cordic_atan2& atan2, const sweep_budget& budget, std::size_t k,
           std::uint64_t weight = 1) {
    const int w = atan2.config().angle_bits;
    const cordic_atan2_result s = atan2(y[k], x[k]);
    result.pairs += weight;
    const bool batch_mismatch = s.angle != angles[k];
    const bool angle_mismatch = s.angle != atan2.angle(y[k], x[k]);
    result.batch_mismatches += batch_mismatch ? 1U : 0U;
    result.angle_mismatches += angle_mismatch ? 1U : 0U;
    if (y[k] == 0 && x[k] == 0) return;
    const double err = atan2_error_lsb(s.angle, w, y[k], x[k]);
    const bool bad = atan2_error_exceeds(err, budget.at(y[k], x[k]), s.angle, w, y[k], x[k]);
    result.budget_violations += bad ? weight : 0U;
    if ((bad || batch_mismatch || angle_mismatch) && !have_bad) {
      have_bad = true;
      result.first_bad_y = y[k];
      result.first_bad_x = x[k];
    }
    result.octaves[static_cast<std::size_t>(magnitude_octave(y[k], x[k]))].add(err, y[k], x[k],
                                                                               weight);
  }

  /// Adds this part into `total` (the first offending pair of the first part that has one).
  void merge_into(cordic_sweep_result& total) const {
    total.pairs += result.pairs;
    if (have_bad &&
        total.batch_mismatches + total.angle_mismatches + total.budget_violations == 0) {
      total.first_bad_y = result.first_bad_y;
      total.first_bad_x = result.first_bad_x;
    }
    total.batch_mismatches += result.batch_mismatches;
    total.angle_mismatches += result.angle_mismatches;
    total.budget_violations += result.budget_violations;
    for (std::size_t b = 0; b < total.octaves.size(); ++b)
      total.octaves[b].merge(result.octaves[b]);
  }
};

}  // namespace detail

/// Evaluate rows of pairs: `rows` calls of make_row(r, y, x) fill equal-length y/x buffers; each
/// pair is run through batch() and operator(), compared, and its error binned and checked against
/// the budget. Rows are spread over `threads` workers (1..max_parallel_threads, parallel_for.hpp);
/// progress(done_rows) is called from worker 0 (may be empty).
inline cordic_sweep_result cordic_sweep_rows(
    const cordic_atan2& atan2, std::uint64_t rows, std::size_t row_length,
    const std::function<void(std::uint64_t, std::vector<std::int32_t>&,
                             std::vector<std::int32_t>&)>& make_row,
    unsigned threads, const std::function<void(std::uint64_t)>& progress = {}) {
  const auto t0 = std::chrono::steady_clock::now();
  const int workers = checked_thread_count(threads);
  cordic_sweep_result total;
  total.octaves.resize(static_cast<std::size_t>(atan2.config().input_bits) + 1);
  const detail::sweep_budget budget(atan2.config());
  std::vector<detail::sweep_part> parts(static_cast<std::size_t>(workers),
                                        detail::sweep_part(total.octaves.size(), row_length));
  std::atomic<std::uint64_t> done{0};
  parallel_for(rows, workers, [&](std::size_t r, int worker) {
    detail::sweep_part& p = parts[static_cast<std::size_t>(worker)];
    make_row(r, p.y, p.x);
    atan2.batch(p.y, p.x, p.angles);
    for (std::size_t k = 0; k < row_length; ++k) p.add(atan2, budget, k);
    ++done;
    if (worker == 0 && progress) progress(done.load());
  });
  for (const detail::sweep_part& p : parts) p.merge_into(total);
  total.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return total;
}

/// A Markdown table of a sweep by magnitude octave: pairs, max |error| (LSB, degrees), RMS (LSB).
inline std::string format_octave_table(const cordic_sweep_result& r, int angle_bits) {
  std::ostringstream os;
  const double deg = 360.0 / std::ldexp(1.0, angle_bits);
  os << "| length of (x, y) | pairs | max error (LSB) | max error (deg) | RMS (LSB) | worst (y, x) "
        "|\n"
     << "|---|---:|---:|---:|---:|---|\n";
  char line[256];
  for (std::size_t b = 0; b < r.octaves.size(); ++b) {
    const auto& o = r.octaves[b];
    if (o.count == 0) continue;
    char worst[64] = "-";  // no worst pair when every error is 0
    if (o.max_abs_lsb > 0)
      std::snprintf(worst, sizeof worst, "(%lld, %lld)", static_cast<long long>(o.worst_y),
                    static_cast<long long>(o.worst_x));
    std::snprintf(line, sizeof line, "| [2^%zu, 2^%zu) | %llu | %.4f | %.6f | %.4f | %s |\n", b,
                  b + 1, static_cast<unsigned long long>(o.count), o.max_abs_lsb,
                  o.max_abs_lsb * deg, o.rms_lsb(), worst);
    os << line;
  }
  return os.str();
}

/// Every pair of input_bits-bit inputs (one row per y value). input_bits <= 16.
inline cordic_sweep_result cordic_sweep_exhaustive(
    const cordic_atan2& atan2, unsigned threads,
    const std::function<void(std::uint64_t)>& progress = {}) {
  const int n = atan2.config().input_bits;
  if (n > 16) throw std::invalid_argument("cordic_sweep_exhaustive: input_bits above 16");
  const std::int32_t lo = -(1 << (n - 1));
  const std::size_t len = std::size_t{1} << n;
  return cordic_sweep_rows(
      atan2, len, len,
      [lo](std::uint64_t r, std::vector<std::int32_t>& y, std::vector<std::int32_t>& x) {
        for (std::size_t k = 0; k < x.size(); ++k) {
          y[k] = lo + static_cast<std::int32_t>(r);
          x[k] = lo + static_cast<std::int32_t>(k);
        }
      },
      threads, progress);
}

/// Pairs of N-bit inputs (y, x) with (min, max)(|x|, |y|) = (lo, hi), 0 <= lo <= hi <= 2^(N-1):
/// each of |x|, |y| is taken by 2 values (1 for 0 and for 2^(N-1), which only -2^(N-1) has), and
/// the two orders count twice when lo != hi.
inline std::uint64_t octant_orbit_size(std::int64_t lo, std::int64_t hi, int input_bits) {
  const std::int64_t top = std::int64_t{1} << (input_bits - 1);
  const auto values = [top](std::int64_t a) -> std::uint64_t { return a == 0 || a == top ? 1 : 2; };
  return values(lo) * values(hi) * (lo == hi ? 1U : 2U);
}

/// Every pair of input_bits-bit inputs, folded by the eight symmetries of the square: one
/// representative per orbit, (y, x) = (lo, hi) for 0 <= lo <= hi < 2^(N-1) and (lo, -2^(N-1)) for
/// hi = 2^(N-1), weighted by octant_orbit_size. Exact because cordic_atan2 rounds only the
/// first-octant angle of (lo, hi) and unfolds it exactly, the exact atan2 unfolds the same way, and
/// the length and so octave and budget are the same over an orbit (docs/cordic.md, "Folded
/// sweep"): counts, max |error|, RMS and budget violations equal those of
/// cordic_sweep_exhaustive (tested exhaustively at 12 bits). batch_mismatches counts
/// representatives (batch's own octant fold is exhaustively tested at <= 12 bits). input_bits
/// <= 16.
inline cordic_sweep_result cordic_sweep_folded(
    const cordic_atan2& atan2, unsigned threads,
    const std::function<void(std::uint64_t)>& progress = {}) {
  const int n = atan2.config().input_bits;
  if (n > 16) throw std::invalid_argument("cordic_sweep_folded: input_bits above 16");
  const auto t0 = std::chrono::steady_clock::now();
  const int workers = checked_thread_count(threads);
  const std::int32_t top = 1 << (n - 1);
  const auto rows = static_cast<std::size_t>(top) + 1;  // hi = 0 .. 2^(N-1)
  cordic_sweep_result total;
  total.octaves.resize(static_cast<std::size_t>(n) + 1);
  const detail::sweep_budget budget(atan2.config());
  std::vector<detail::sweep_part> parts(static_cast<std::size_t>(workers),
                                        detail::sweep_part(total.octaves.size(), rows));
  std::atomic<std::uint64_t> done{0};
  // Longest rows first, so the last items handed out are short and the workers finish together.
  parallel_for(rows, workers, [&](std::size_t r, int worker) {
    detail::sweep_part& p = parts[static_cast<std::size_t>(worker)];
    const auto hi = static_cast<std::int32_t>(rows - 1 - r);
    const auto len = static_cast<std::size_t>(hi) + 1;  // lo = 0 .. hi
    p.y.resize(len);
    p.x.resize(len);
    p.angles.resize(len);
    for (std::size_t k = 0; k < len; ++k) {  // +-2^(N-1) only as -2^(N-1)
      const auto lo = static_cast<std::int32_t>(k);
      p.y[k] = lo == top ? -top : lo;
      p.x[k] = hi == top ? -top : hi;
    }
    atan2.batch(p.y, p.x, p.angles);
    for (std::size_t k = 0; k < len; ++k)
      p.add(atan2, budget, k, octant_orbit_size(static_cast<std::int64_t>(k), hi, n));
    ++done;
    if (worker == 0 && progress) progress(done.load());
  });
  for (const detail::sweep_part& p : parts) p.merge_into(total);
  total.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return total;
}

/// A seeded sample: `rows` rows of 4096 pairs; even rows uniform over the full input range, odd
/// rows octave-stratified (octave uniform in [N-8, N-1], then x, y uniform in [-2^b, 2^b)); row 0
/// also holds the corners (0, +-1, +-max, min in every combination). Reproducible from the seed.
inline cordic_sweep_result cordic_sweep_sample(const cordic_atan2& atan2, std::uint64_t rows,
                                               std::uint64_t seed, unsigned threads) {
  const int n = atan2.config().input_bits;
  const std::int64_t lo = -(std::int64_t{1} << (n - 1)), hi = -lo - 1;
  return cordic_sweep_rows(
      atan2, rows, 4096,
      [=](std::uint64_t r, std::vector<std::int32_t>& y, std::vector<std::int32_t>& x) {
        std::mt19937_64 gen(seed ^ (r * 0x9E3779B97F4A7C15ULL));
        for (std::size_t k = 0; k < x.size(); ++k) {
          std::int64_t a = lo, b = hi;
          if (r % 2 == 1) {
            const int oct = std::uniform_int_distribution<int>(std::max(n - 8, 1), n - 1)(gen);
            b = (std::int64_t{1} << oct) - 1;
            a = -(std::int64_t{1} << oct);
          }
          std::uniform_int_distribution<std::int64_t> d(a, b);
          y[k] = static_cast<std::int32_t>(d(gen));
          x[k] = static_cast<std::int32_t>(d(gen));
        }
        if (r == 0) {
          const std::int64_t corners[] = {0, 1, -1, hi, lo, hi - 1, lo + 1};
          std::size_t k = 0;
          for (const auto cy : corners)
            for (const auto cx : corners) {
              y[k] = static_cast<std::int32_t>(cy);
              x[k] = static_cast<std::int32_t>(cx);
              ++k;
            }
        }
      },
      threads);
}

}  // namespace magfx::analysis
