// CORDIC constants computed with integer arithmetic only: atan(2^-i) in turns, pi, and the
// inverse CORDIC gain. Nothing here is pasted; every value is derived from arctan series in i128.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "magfx/fixed/int128.hpp"

namespace magfx::fixed {

namespace cordic_detail {

/// Fraction bits of the internal fixed-point series (values < 8 fit easily in i128).
inline constexpr int series_bits = 100;
/// Bound on the absolute error (in units of 2^-series_bits) of atan_series / pi_series below:
/// at most one truncation per term and per division, at most ~60 terms, times 16 for pi (Machin).
inline constexpr i128 series_error = 4096;

/// atan(1/q) * 2^series_bits (truncated terms) for an integer q >= 2, by the alternating Taylor
/// series sum (-1)^k / ((2k+1) q^(2k+1)). Error < 2 units per term, terms stop when they vanish.
constexpr i128 atan_inv_int(i128 q) {
  i128 power = (i128{1} << series_bits) / q;  // 2^F / q^(2k+1), truncated
  i128 sum = 0;
  for (i128 k = 0; power != 0; ++k) {
    const i128 term = power / (2 * k + 1);
    sum += (k % 2 == 0) ? term : -term;
    power /= q * q;
  }
  return sum;
}

/// atan(2^-i) * 2^series_bits for i >= 1 (exact power-of-two numerators, one truncation per term).
constexpr i128 atan_inv_pow2(int i) {
  i128 sum = 0;
  for (int k = 0; series_bits - i * (2 * k + 1) >= 0; ++k) {
    const i128 term = (i128{1} << (series_bits - i * (2 * k + 1))) / (2 * k + 1);
    sum += (k % 2 == 0) ? term : -term;
  }
  return sum;
}

/// pi * 2^series_bits by Machin's formula pi = 16 atan(1/5) - 4 atan(1/239).
constexpr i128 pi_scaled() {
  return 16 * atan_inv_int(5) - 4 * atan_inv_int(239);
}

/// atan(2^-i) * 2^series_bits; i = 0 is pi/4.
constexpr i128 atan_pow2_scaled(int i) {
  return i == 0 ? pi_scaled() / 4 : atan_inv_pow2(i);
}

/// round(num / den * 2^bits), ties up, by long division; num, den > 0, num < 8 den.
constexpr i128 round_ratio(i128 num, i128 den, int bits) {
  i128 q = num / den;
  i128 r = num % den;
  for (int b = 0; b <= bits; ++b) {  // one extra bit for the rounding
    r <<= 1;
    q <<= 1;
    if (r >= den) {
      r -= den;
      q |= 1;
    }
  }
  return (q + 1) >> 1;
}

/// round(num / den * 2^bits) where num, den are known only to +-series_error: the rounding of
/// the exact ratio is certain only if both interval ends round the same way; otherwise throw
/// (in a constant expression that is a compile error, at run time a clear exception).
constexpr i128 certain_round_ratio(i128 num, i128 den, int bits) {
  const i128 lo = round_ratio(num - series_error, den + series_error, bits);
  const i128 hi = round_ratio(num + series_error, den - series_error, bits);
  if (lo != hi) throw std::logic_error("cordic_table: constant too close to a rounding tie");
  return lo;
}

}  // namespace cordic_detail

/// Largest supported fraction-of-a-turn width for angle tables (angle_bits + angle_guard_bits).
inline constexpr int max_angle_table_bits = 62;

/// round(atan(2^-i) / (2 pi) * 2^bits): the CORDIC micro-rotation angle i as a binary angle with
/// `bits` bits per turn, correctly rounded (ties cannot occur at the verified precision).
constexpr std::int64_t atan_pow2_turns(int i, int bits) {
  if (i < 0 || i > 90 || bits < 1 || bits > max_angle_table_bits)
    throw std::invalid_argument("atan_pow2_turns: i must be 0..90 and bits 1..62");
  const i128 two_pi = 2 * cordic_detail::pi_scaled();
  return static_cast<std::int64_t>(
      cordic_detail::certain_round_ratio(cordic_detail::atan_pow2_scaled(i), two_pi, bits));
}

/// round(2 pi * 2^frac_bits), frac_bits <= 80 (the series is certified to ~2^-87): 2 pi as an
/// unsigned fixed-point constant.
constexpr i128 two_pi_scaled(int frac_bits) {
  if (frac_bits < 0 || frac_bits > 80)
    throw std::invalid_argument("two_pi_scaled: frac_bits must be 0..80");
  // Round half up on both ends of the error interval of 2 pi 2^series_bits; they must agree.
  const i128 num = 2 * cordic_detail::pi_scaled();
  const int shift = cordic_detail::series_bits - frac_bits;  // >= 20
  const i128 half = i128{1} << (shift - 1);
  const i128 lo = (num - 2 * cordic_detail::series_error + half) >> shift;
  const i128 hi = (num + 2 * cordic_detail::series_error + half) >> shift;
  if (lo != hi) throw std::logic_error("two_pi_scaled: too close to a rounding tie");
  return lo;
}

/// Fraction bits of inverse_gain(): K^-1 is given as an unsigned Q0.30 constant.
inline constexpr int inverse_gain_bits = 30;
/// Signed width of round(2^30 / K_n) < 2^30 (K_n >= sqrt 2): one bit above its fraction bits.
inline constexpr int inverse_gain_signed_bits = inverse_gain_bits + 1;
/// The generated Verilog's gain operand (`localparam signed [31:0] IG`): the signed constant
/// and one spare bit, the width the hardware has always given it.
inline constexpr int inverse_gain_operand_bits = inverse_gain_signed_bits + 1;
/// A gain multiply's product: a CORDIC register of `register_bits` times that operand.
constexpr int gain_product_bits(int register_bits) noexcept {
  return register_bits + inverse_gain_operand_bits;
}

/// round(2^inverse_gain_bits / K_n) with the CORDIC gain K_n = prod_{i<n} sqrt(1 + 2^-2i), n >= 1.
/// P = K_n^2 is accumulated exactly enough in Q.60 (one truncation per factor), then the result
/// is the largest m with (2m - 1)^2 P <= 2^(2C+2), i.e. m = round(2^C / sqrt(P)), checked on the
/// interval of P so the rounding is certain.
constexpr std::int64_t inverse_gain(int n) {
  if (n < 1 || n > 62) throw std::invalid_argument("inverse_gain: iterations must be 1..62");
  constexpr int pf = 60;
  constexpr int c = inverse_gain_bits;
  i128 p = i128{1} << pf;
  for (int i = 0; i < n; ++i) p += (2 * i <= pf) ? (p >> (2 * i)) : 0;  // 2i > 60: below 1 unit
  const i128 p_err = 4 * n + 4;  // truncations (<1 unit each, grown by P < 2.8) and dropped terms
  auto solve = [&](i128 pv) {
    const i128 limit = i128{1} << (2 * c + 2 + pf);
    i128 lo = 0, hi = i128{1} << (c + 1);  // m < 2^C since K >= 1
    while (hi - lo > 1) {                  // invariant: lo satisfies, hi does not
      const i128 m = (lo + hi) / 2;
      const i128 t = 2 * m - 1;
      if (t * t * pv <= limit)
        lo = m;
      else
        hi = m;
    }
    return lo;
  };
  const i128 a = solve(p - p_err), b = solve(p + p_err);
  if (a != b) throw std::logic_error("inverse_gain: too close to a rounding tie");
  return static_cast<std::int64_t>(a);
}

/// The angle table of an n-iteration CORDIC: entry i = atan_pow2_turns(i, bits).
inline std::vector<std::int64_t> cordic_angle_table(int n, int bits) {
  if (n < 1 || n > 62)
    throw std::invalid_argument("cordic_angle_table: iterations " + std::to_string(n) +
                                " outside 1..62");
  std::vector<std::int64_t> t(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) t[static_cast<std::size_t>(i)] = atan_pow2_turns(i, bits);
  return t;
}

}  // namespace magfx::fixed
