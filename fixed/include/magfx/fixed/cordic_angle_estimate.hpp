// The shortcut of cordic_atan2::angle: the exact first-octant angle in double precision and a
// proven bound on its distance from the CORDIC accumulator, so that the rounded output angle is
// known without the micro-rotations whenever the exact angle lies farther than that bound from
// every rounding boundary (Ziv's rounding test; docs/cordic.md, "Scalar angle: the rounding test").
// Inputs near a boundary get no answer here; the caller runs the micro-rotations.
#pragma once

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <span>
#include <vector>

#include "magfx/fixed/rounding.hpp"

namespace magfx::fixed {

/// The CORDIC widths the estimate's bound depends on (a cordic_atan2_config's fields).
struct cordic_estimate_widths {
  int input_bits;
  int angle_bits;        ///< W
  int iterations;        ///< n
  int xy_guard_bits;     ///< G
  int angle_guard_bits;  ///< Ga
  rounding final_rounding;
};

class cordic_angle_estimate {
 public:
  /// Windows above this (output LSB) turn the shortcut off: most inputs would fall back anyway.
  static constexpr double max_useful_window_lsb = 0.25;
  /// |u| <= u_max after the reduction in rounded(): tan(pi/8) = 0.41421356... rounded up.
  static constexpr double u_max = 0.41422;
  /// Terms u, u^3, ..., u^(2 terms - 1) of the arctangent series: the long form, and the short
  /// one that angles of few bits use (remainder below short_series_max_lsb).
  static constexpr int series_terms = 12, short_series_terms = 8;
  static constexpr double short_series_max_lsb = 1.0 / 1024;

  /// `table` is the unit's angle table (cordic_angle_table of n entries at W + Ga bits).
  cordic_angle_estimate(const cordic_estimate_widths& w, std::span<const std::int64_t> table)
      : scale_(lsb_per_radian(w)),
        eighth_(std::ldexp(1.0, w.angle_bits - 3)),
        nearest_(w.final_rounding != rounding::trunc_to_neg_inf &&
                 w.final_rounding != rounding::trunc_to_zero),
        offset_{nearest_ ? 0.5 : 1.0, eighth_ + (nearest_ ? 0.5 : 1.0)},
        result_bias_(nearest_ ? 0 : -1),
        short_series_(uses_short_series(w)),
        window_(static_cast<std::size_t>(w.input_bits) + 1,
                std::numeric_limits<double>::infinity()) {
    for (int b = 1; b <= w.input_bits; ++b) {
      const double win = window_for(w, table, b);
      if (win < max_useful_window_lsb) window_[static_cast<std::size_t>(b)] = win;
    }
  }

  /// The window for inputs with bit_width(hi) = b (hi >= 2^(b-1)), output LSB; +inf where the
  /// shortcut is off.
  [[nodiscard]] double window_lsb(int hi_bits) const {
    return window_.at(static_cast<std::size_t>(hi_bits));
  }

  /// The exact first-octant angle atan(lo / hi) in output LSB (2^W per turn), for
  /// 0 <= lo <= hi <= 2^31, hi > 0; error bounded by fp_error_lsb().
  [[nodiscard]] double exact_lsb(std::int64_t lo, std::int64_t hi) const noexcept {
    const reduced r = reduce(lo, hi);
    return r.u * series(r.u * r.u, short_series_) * scale_ + (r.upper ? eighth_ : 0.0);
  }

  /// The first-octant output angle of the CORDIC, R(z / 2^Ga) with R the final rounding, for
  /// 0 <= lo <= hi <= 2^31 (the octant fold's min and max of |x|, |y|); -1 when the exact angle
  /// lies within the window of a rounding boundary (or the shortcut is off for this length).
  [[nodiscard]] std::int64_t rounded(std::int64_t lo, std::int64_t hi) const noexcept {
    // bit_width(hi | 1): no zero test; hi = 0 is (0, 0), whose u = 0 rounds like the CORDIC.
    const double win =
        window_[static_cast<std::size_t>(std::bit_width(static_cast<std::uint64_t>(hi | 1)))];
    // c = exact + 1/2 (nearest modes, whose boundaries are half-integers) or + 1 (truncations,
    // boundaries at integers): the boundaries of c are integers and c >= 1/2, so the conversion
    // truncates to floor(c). The offset is a load, not a branch: `upper` is data-dependent.
    const reduced r = reduce(lo, hi);
    const double c = r.u * series(r.u * r.u, short_series_) * scale_ + offset_[r.upper ? 1 : 0];
    const auto f = static_cast<std::int64_t>(c);
    const double frac = c - static_cast<double>(f);  // exact: f <= c < f + 1, c < 2^52
    if (!(std::fabs(frac - 0.5) < 0.5 - win)) return -1;
    return f + result_bias_;  // nearest: floor(exact + 1/2); truncations: floor(exact)
  }

 private:
  /// u and the octant offset of the reduction: atan(t) = pi/4 + atan((t - 1) / (t + 1)) above
  /// t = 27146 / 2^16 (just above tan(pi/8)), so |u| <= u_max; one division of exact integers.
  struct reduced {
    double u;
    bool upper;
  };
  static reduced reduce(std::int64_t lo, std::int64_t hi) noexcept {
    // Masks rather than selections, which GCC turns into a branch (taken half the time).
    const bool upper = lo * 65536 > hi * 27146;
    const std::int64_t m = -static_cast<std::int64_t>(upper);
    const std::int64_t den = std::max<std::int64_t>(hi + (lo & m), 1);  // (0, 0): 0 / 1
    return {static_cast<double>(lo - (hi & m)) / static_cast<double>(den), upper};
  }

  /// sum_k (-1)^k s^k / (2k + 1), k < series_terms (short: k < short_series_terms), by Estrin's
  /// scheme (short dependency chains: the scalar angle is bound by latency as much as by the
  /// number of operations).
  static double series(double s, bool short_form) noexcept {
    constexpr double c[series_terms] = {1.0,      -1.0 / 3,  1.0 / 5,  -1.0 / 7,
                                        1.0 / 9,  -1.0 / 11, 1.0 / 13, -1.0 / 15,
                                        1.0 / 17, -1.0 / 19, 1.0 / 21, -1.0 / 23};
    const double s2 = s * s, s4 = s2 * s2;
    const double p01 = c[0] + c[1] * s, p23 = c[2] + c[3] * s, p45 = c[4] + c[5] * s;
    const double p67 = c[6] + c[7] * s;
    const double q0 = p01 + p23 * s2, q1 = p45 + p67 * s2;
    static_assert(short_series_terms == 8);
    if (short_form) return q0 + q1 * s4;
    const double p89 = c[8] + c[9] * s, pab = c[10] + c[11] * s;
    const double q2 = p89 + pab * s2;
    return (q0 + q1 * s4) + q2 * (s4 * s4);
  }

  /// The remainder of `terms` terms of the series at |u| <= u_max (alternating, below its first
  /// omitted term u^(2 terms + 1) / (2 terms + 1)), output LSB.
  static double remainder_lsb(const cordic_estimate_widths& w, int terms) {
    return std::pow(u_max, 2 * terms + 1) / (2 * terms + 1) * lsb_per_radian(w);
  }

  /// 2^W / (2 pi): radians to output LSB.
  static double lsb_per_radian(const cordic_estimate_widths& w) {
    return std::ldexp(1.0, w.angle_bits) / (2.0 * std::numbers::pi);
  }

  /// Error of exact_lsb in output LSB: the series' remainder and the roundings of the division,
  /// the series (< 64 units of 2^-53 rad for |u| < 0.5) and the scaling (a few units of 2^-53 of
  /// a value below 2^(W-3), bounded by 2^-48 of it).
  static double fp_error_lsb(const cordic_estimate_widths& w) {
    const double scale = lsb_per_radian(w);
    return remainder_lsb(w, uses_short_series(w) ? short_series_terms : series_terms) +
           64.0 * std::ldexp(1.0, -53) * scale + std::ldexp(1.0, w.angle_bits - 3 - 48);
  }

  static bool uses_short_series(const cordic_estimate_widths& w) {
    return remainder_lsb(w, short_series_terms) < short_series_max_lsb;
  }

  /// The bound on |z 2^-Ga - exact_lsb| for hi >= 2^(b-1), output LSB (docs/cordic.md, "Scalar
  /// angle: the rounding test"):
  ///  - the residual atan 2^-(n-1) of the n micro-rotations;
  ///  - twice the angle the floor shifts can turn the vector: step j adds an error e_j, |e_j| <
  ///    sqrt2, to M_j v_j, whose length is at least K_(j+1) (|v_0| - j), so it turns by at most
  ///    asin(sqrt2 / (K_(j+1) (|v_0| - j))); steps whose shift drops only zero bits add nothing
  ///    (v_0 has G zero bits, step j uses j of them);
  ///  - the table entries' rounding errors, bounded per entry from a long double atan;
  ///  - fp_error_lsb.
  /// +inf when the vector is too short for the bound.
  static double window_for(const cordic_estimate_widths& w, std::span<const std::int64_t> table,
                           int b) {
    const double scale = lsb_per_radian(w);
    const double r0 = std::ldexp(1.0, b - 1 + w.xy_guard_bits);  // |v_0| >= hi 2^G
    const double e = std::numbers::sqrt2;
    if (r0 - w.iterations <= 2.0 * e) return std::numeric_limits<double>::infinity();
    double turned = 0.0, gain = 1.0;
    int zero_bits = w.xy_guard_bits;  // low bits known to be zero in x and y before step j
    for (int j = 0; j < w.iterations; ++j) {
      gain *= std::sqrt(1.0 + std::ldexp(1.0, -2 * j));  // K_(j+1)
      if (zero_bits >= j) {
        zero_bits -= j;  // exact step: the results keep zero_bits - j zero bits
        continue;
      }
      zero_bits = 0;
      turned += std::asin(e / (gain * (r0 - j)));
    }
    const double rad = std::atan(std::ldexp(1.0, -(w.iterations - 1))) + 2.0 * turned;
    return (rad * scale + table_error_lsb(w, table) + fp_error_lsb(w)) *
           (1.0 + std::ldexp(1.0, -20));  // libm and these sums are far more accurate than 2^-20
  }

  /// sum_j |t_j - atan(2^-j) 2^(W+Ga) / 2 pi| 2^-Ga, each term at most 1/2 unit (the entries are
  /// correctly rounded): long double atan (relative error a few units of its epsilon) gives most
  /// entries a tighter bound.
  static double table_error_lsb(const cordic_estimate_widths& w,
                                std::span<const std::int64_t> table) {
    using ld = long double;
    const ld units =
        std::ldexp(ld{1}, w.angle_bits + w.angle_guard_bits) / (2 * std::numbers::pi_v<ld>);
    double sum = 0.0;
    for (std::size_t j = 0; j < table.size(); ++j) {
      const ld exact = std::atan(std::ldexp(ld{1}, -static_cast<int>(j))) * units;
      const ld slack = exact * 16 * std::numeric_limits<ld>::epsilon();
      const ld err = std::fabs(static_cast<ld>(table[j]) - exact) + slack;
      sum += static_cast<double>(std::min(err, ld{0.5}));
    }
    return std::ldexp(sum, -w.angle_guard_bits);
  }

  double scale_;              ///< 2^W / (2 pi): radians to output LSB
  double eighth_;             ///< 2^(W-3): pi/4 in output LSB (exact)
  bool nearest_;              ///< rounding to nearest (boundaries at half-integers)
  double offset_[2];          ///< rounded()'s c minus the scaled series, below and above tan(pi/8)
  std::int64_t result_bias_;  ///< the rounded angle is floor(c) plus this
  bool short_series_;         ///< short_series_terms suffice at this W
  std::vector<double> window_;  ///< by bit_width(hi)
};

}  // namespace magfx::fixed
