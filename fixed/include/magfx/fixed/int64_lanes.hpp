// requantize's arithmetic in int64 lanes: the rounding shift, the overflow fit and the comparisons
// behind them, over GCC vectors of one SIMD path's register width (simd_path.hpp), for
// heading_pipeline::run_batch's lanes stages. Lane k equals the scalar shift_right,
// fit_to_width64 and requantize_int64 of lane k bit for bit (tests/fixed/unit_int64_lanes.cpp
// checks every rounding and overflow mode on every path).
//
//   using L = magfx::fixed::detail::int64_lanes<P>;        // inside with_simd_path's kernel
//   const auto t = magfx::fixed::detail::lanes_shift::of(16, rounding::half_to_even);
//   L::S v, clipped{};
//   L::load(v, column + j);
//   L::requantize(v, t, out_format, clipped);              // == requantize_int64 per lane
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

#include "magfx/fixed/cordic_lanes.hpp"
#include "magfx/fixed/overflow.hpp"
#include "magfx/fixed/qformat.hpp"
#include "magfx/fixed/rounding.hpp"

namespace magfx::fixed::detail {

/// shift_right(v, shift, mode)'s constants for a shift and mode fixed over many lanes: the terms
/// of rounding_table[mode] folded so that a lane adds base, plus neg_term when it is negative and
/// odd_term when its quotient is odd (the sign and parity become lane masks, not products).
struct lanes_shift {
  int shift = 0;               ///< 0: the identity (shift_right returns v)
  std::uint64_t mask = 0;      ///< 2^shift - 1, the dropped bits
  std::uint64_t base = 0;      ///< [half] + k0
  std::uint64_t neg_term = 0;  ///< cn + [mask if toward zero]
  std::uint64_t odd_term = 0;  ///< co

  /// The constants of shift_right(., shift, mode), 0 <= shift <= 62 (the 64-bit form's range).
  [[nodiscard]] static constexpr lanes_shift of(int shift, rounding mode) noexcept {
    lanes_shift t;
    if (shift <= 0) return t;
    const rounding_terms& r = rounding_table[static_cast<std::size_t>(mode) & 7U];
    const auto wide = [](std::int8_t c) { return static_cast<std::uint64_t>(std::int64_t{c}); };
    t.shift = shift;
    t.mask = (std::uint64_t{1} << shift) - 1U;
    t.base = (r.half ? std::uint64_t{1} << (shift - 1) : 0U) + wide(r.k0);
    t.neg_term = wide(r.cn) + (r.tz ? t.mask : 0U);
    t.odd_term = wide(r.co);
    return t;
  }
};

/// The signed and unsigned 64-bit lane vectors of one register width (one specialisation per
/// width: GCC 12 drops a vector_size that depends on a class template's parameter).
template <std::size_t Bytes>
struct int64_vectors;
template <>
struct int64_vectors<16> {
  using S [[gnu::vector_size(16)]] = std::int64_t;
  using U [[gnu::vector_size(16)]] = std::uint64_t;
};
template <>
struct int64_vectors<32> {
  using S [[gnu::vector_size(32)]] = std::int64_t;
  using U [[gnu::vector_size(32)]] = std::uint64_t;
};
template <>
struct int64_vectors<64> {
  using S [[gnu::vector_size(64)]] = std::int64_t;
  using U [[gnu::vector_size(64)]] = std::uint64_t;
};

// Two GCC constraints shape the functions below, which are compiled without the path's target and
// inlined into with_simd_path's per-path kernel: a ymm/zmm vector passed by value draws -Wpsabi
// (at the end of the including file, out of reach of a diagnostic pragma), so vectors go by
// reference and nothing returns one; and GCC scalarises vector comparisons (==, <) written in such
// code, so comparisons are arithmetic on sign bits (less, not_equal).
/// int64 lanes of path P: one vector register of S (signed) or U (unsigned) 64-bit lanes, and
/// the operations of run_batch's stages on them. Always inlined into with_simd_path's kernel.
template <simd_path P>
struct int64_lanes {
  static constexpr std::size_t bytes = simd_register_bytes<P>;
  static constexpr std::size_t width = bytes / sizeof(std::int64_t);  ///< lanes per vector
  using S = typename int64_vectors<bytes>::S;
  using U = typename int64_vectors<bytes>::U;

  template <class T>
  [[gnu::always_inline]] static void load(S& v, const T* p) noexcept {
    static_assert(sizeof(T) == sizeof(std::int64_t));
    std::memcpy(&v, p, sizeof v);
  }
  template <class T>
  [[gnu::always_inline]] static void store(T* p, const S& v) noexcept {
    static_assert(sizeof(T) == sizeof(std::int64_t));
    std::memcpy(p, &v, sizeof v);
  }
  /// v *= 2^n (n >= 0) through unsigned lanes, so a negative v is no signed-shift question.
  [[gnu::always_inline]] static void shift_left(S& v, int n) noexcept {
    v = __builtin_bit_cast(S, __builtin_bit_cast(U, v) << n);
  }

  /// m = all ones in the lanes where a < b (signed), else 0: the sign of a - b corrected for
  /// overflow, (a & ~b) | (~(a ^ b) & (a - b)), in unsigned lanes.
  [[gnu::always_inline]] static void less(S& m, const S& a, const S& b) noexcept {
    const U x = __builtin_bit_cast(U, a), y = __builtin_bit_cast(U, b);
    m = __builtin_bit_cast(S, (x & ~y) | (~(x ^ y) & (x - y))) >> 63;
  }
  /// m = all ones in the lanes where a != b, else 0: d | -d has its sign bit set iff d != 0.
  [[gnu::always_inline]] static void not_equal(S& m, const S& a, const S& b) noexcept {
    const U d = __builtin_bit_cast(U, a) - __builtin_bit_cast(U, b);
    m = __builtin_bit_cast(S, d | (U{} - d)) >> 63;
  }

  /// v = shift_right(v, t.shift, mode) per lane (t = lanes_shift::of(shift, mode)): q = floor, r
  /// the dropped bits, q + (r + bias) >> shift as shift_right_impl computes it.
  [[gnu::always_inline]] static void shift_right(S& v, const lanes_shift& t) noexcept {
    if (t.shift == 0) return;
    const S q = v >> t.shift;  // arithmetic shift = floor
    const U neg = __builtin_bit_cast(U, v >> 63);
    const U odd = U{} - (__builtin_bit_cast(U, q) & 1U);
    const U bias = t.base + (neg & t.neg_term) + (odd & t.odd_term);
    v = q + __builtin_bit_cast(S, ((__builtin_bit_cast(U, v) & t.mask) + bias) >> t.shift);
  }

  /// v = fit_to_width64(v, bits, true, mode) per lane (the pipeline's formats are signed).
  [[gnu::always_inline]] static void fit(S& v, int bits, overflow mode) noexcept {
    const int w = bits < 1 ? 1 : (bits > 63 ? 63 : bits);
    const std::uint64_t sign = std::uint64_t{1} << (w - 1);
    const auto hi = static_cast<std::int64_t>(sign - 1U), lo = -hi - 1;
    switch (mode) {
      case overflow::wrap:
        v = __builtin_bit_cast(S, ((__builtin_bit_cast(U, v) & (2 * sign - 1U)) ^ sign) - sign);
        return;
      case overflow::saturate_to_zero: {
        S below, above;
        less(below, v, S{} + lo);
        less(above, S{} + hi, v);
        v &= ~(below | above);
        return;
      }
      case overflow::saturate_symmetric:
        return clamp(v, -hi, hi);
      case overflow::saturate:
        break;
    }
    clamp(v, lo, hi);
  }

  /// v = requantize_int64(v, t.shift, to) per lane; ORs into `clipped` the lanes whose value the
  /// overflow mode changed.
  [[gnu::always_inline]] static void requantize(S& v, const lanes_shift& t, const qformat& to,
                                                S& clipped) noexcept {
    shift_right(v, t);
    const S before = v;
    fit(v, to.width, to.ovf);
    S changed;
    not_equal(changed, v, before);
    clipped |= changed;
  }

 private:
  [[gnu::always_inline]] static void clamp(S& v, std::int64_t lo, std::int64_t hi) noexcept {
    S below, above;
    less(below, v, S{} + lo);
    v = (below & lo) | (~below & v);
    less(above, S{} + hi, v);
    v = (above & hi) | (~above & v);
  }
};

}  // namespace magfx::fixed::detail
