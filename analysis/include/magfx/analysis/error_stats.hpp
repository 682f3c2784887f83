// A mergeable error distribution: count, max, exact sum of squares and a log-binned histogram,
// so that statistics from threads, chunks or shards combine exactly in any order.
#pragma once

#include <cstdint>
#include <vector>

#include "magfx/fixed/int128.hpp"

namespace magfx::analysis {

/// Distribution of |error| values in one unit (counts, or output LSB). Every field merges
/// exactly: integer sums and a max, so sharded runs reproduce an unsharded run bit for bit.
struct error_stats {
  /// Histogram resolution: bins per octave of |error| (p99.9 is resolved to 2^(1/32) = 2.2 %).
  static constexpr int bins_per_octave = 32;
  /// |error| below 2^min_octave lands in bin 0 (with exact zeros); above 2^max_octave in the last.
  static constexpr int min_octave = -48, max_octave = 48;
  static constexpr int bin_count = (max_octave - min_octave) * bins_per_octave + 1;
  /// Squares are summed as integers in units of 2^-sq_frac (exact, order independent); a square
  /// is clamped at 2^100 units (|e| < 2^22), so 2^26 samples cannot overflow the 128-bit sum.
  static constexpr int sq_frac = 56;

  std::uint64_t count = 0;
  double max = 0.0;                 ///< largest |error| seen
  fixed::i128 sum_sq = 0;           ///< sum of round(e^2 * 2^sq_frac)
  std::vector<std::uint64_t> hist;  ///< bin_count entries once anything was added

  /// Adds one error (its absolute value is used).
  void add(double e);
  /// Adds every observation of `o`.
  void merge(const error_stats& o);
  /// Root mean square (0 if empty).
  [[nodiscard]] double rms() const;
  /// Upper edge of the histogram bin holding the q-quantile (q in (0, 1]), capped at max.
  [[nodiscard]] double quantile(double q) const;
  /// Bin of |e|, and the upper edge of bin b.
  [[nodiscard]] static int bin_of(double e);
  [[nodiscard]] static double bin_upper(int b);
  friend bool operator==(const error_stats&, const error_stats&) = default;
};

}  // namespace magfx::analysis
