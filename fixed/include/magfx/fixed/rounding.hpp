// Rounding modes and the single shift-right-with-rounding primitive all of magfx::fixed uses.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include "magfx/fixed/enum_names.hpp"
#include "magfx/fixed/int128.hpp"

namespace magfx::fixed {

/// How a value is rounded when fraction bits are dropped (names follow the direction; ac_fixed
/// equivalents in brackets). See docs/rounding-and-overflow.md for exact formulas and costs.
enum class rounding : std::uint8_t {
  trunc_to_neg_inf,     ///< floor (AC_TRN): drop the bits
  trunc_to_zero,        ///< toward zero (AC_TRN_ZERO)
  half_to_pos_inf,      ///< nearest, ties toward +inf (AC_RND)
  half_to_zero,         ///< nearest, ties toward zero (AC_RND_ZERO)
  half_away_from_zero,  ///< nearest, ties away from zero (AC_RND_INF)
  half_to_neg_inf,      ///< nearest, ties toward -inf (AC_RND_MIN_INF)
  half_to_even,         ///< nearest, ties to even (AC_RND_CONV)
  half_to_odd,          ///< nearest, ties to odd (AC_RND_CONV_ODD)
};

/// The modes' names (name(), parse_rounding()), in declaration order.
template <>
struct detail::enum_names<rounding> {
  static constexpr std::array<std::string_view, 8> names = {
      "trunc_to_neg_inf",    "trunc_to_zero",   "half_to_pos_inf", "half_to_zero",
      "half_away_from_zero", "half_to_neg_inf", "half_to_even",    "half_to_odd"};
};

/// Every rounding mode, in declaration order (for sweeps and parsing).
inline constexpr auto all_roundings = all_values_of<rounding>;

/// Inverse of name(rounding); nullopt for an unknown name.
constexpr std::optional<rounding> parse_rounding(std::string_view text) noexcept {
  return parse_enum<rounding>(text);
}

namespace detail {

/// How a mode rounds up, as the terms of bias = [half] + k0 + cn neg + co odd + [mask if
/// neg and tz] (neg: v < 0, odd: q odd); see shift_right_impl.
struct rounding_terms {
  bool half;       ///< adds half = 2^(shift-1)
  std::int8_t k0;  ///< constant
  std::int8_t cn;  ///< times neg
  std::int8_t co;  ///< times odd
  bool tz;         ///< adds the mask (2^shift - 1) when negative (toward zero)
};
/// Indexed by the mode's value, in declaration order.
inline constexpr std::array<rounding_terms, 8> rounding_table = {{
    {false, 0, 0, 0, false},  // trunc_to_neg_inf: bias 0
    {false, 0, 0, 0, true},   // trunc_to_zero: mask when negative
    {true, 0, 0, 0, false},   // half_to_pos_inf: half
    {true, -1, 1, 0, false},  // half_to_zero: half - 1 + neg
    {true, 0, -1, 0, false},  // half_away_from_zero: half - neg
    {true, -1, 0, 0, false},  // half_to_neg_inf: half - 1
    {true, -1, 0, 1, false},  // half_to_even: half - 1 + odd
    {true, 0, 0, -1, false},  // half_to_odd: half - odd
}};

/// Round v / 2^shift. q = floor(v / 2^shift) by arithmetic shift, r = v mod 2^shift (the dropped
/// bits, read as unsigned); the result is q + up with up = (r + bias) >> shift, where the mode's
/// bias lies in [0, 2^shift - 1] (so r + bias < 2^(shift+1) never wraps) and is half - 1 or half
/// for the nearest modes by how they break ties. Branchless: the mode is data to the CPU, and a
/// switch here dominated the pipeline's profile. q + 1 cannot overflow: for shift >= 1,
/// q <= max / 2. Independently checked against a reference in tests/fixed/exhaustive_rounding.cpp.
template <class S, class U>
[[gnu::always_inline]] constexpr S shift_right_impl(S v, int shift, rounding mode) noexcept {
  constexpr int bits = static_cast<int>(sizeof(S)) * 8;
  if (shift <= 0) return v;
  if (shift > bits - 2) shift = bits - 2;  // precondition shift < bits - 1; clamp keeps it UB-free
  const S q = static_cast<S>(v >> shift);  // arithmetic shift (defined in C++20)
  const U mask = (U{1} << shift) - U{1};
  const U r = static_cast<U>(v) & mask;
  const rounding_terms& t = rounding_table[static_cast<std::size_t>(mode) & 7U];
  const U neg = static_cast<U>(v < 0), odd = static_cast<U>(q) & U{1};
  // Unsigned arithmetic wraps by definition; the sum lands in [0, mask].
  const U bias = ((U{1} << (shift - 1)) & (U{0} - static_cast<U>(t.half))) +
                 static_cast<U>(static_cast<S>(t.k0)) + neg * static_cast<U>(static_cast<S>(t.cn)) +
                 odd * static_cast<U>(static_cast<S>(t.co)) +
                 (mask & (U{0} - (neg & static_cast<U>(t.tz))));
  return static_cast<S>(q + static_cast<S>((r + bias) >> shift));
}

// rounding_table follows the enum's declaration order: ties of +-2.5 and +-1.5 pin every row.
static_assert(
    shift_right_impl<std::int64_t, std::uint64_t>(5, 1, rounding::trunc_to_neg_inf) == 2 &&
    shift_right_impl<std::int64_t, std::uint64_t>(-5, 1, rounding::trunc_to_zero) == -2 &&
    shift_right_impl<std::int64_t, std::uint64_t>(-5, 1, rounding::half_to_pos_inf) == -2 &&
    shift_right_impl<std::int64_t, std::uint64_t>(-5, 1, rounding::half_to_zero) == -2 &&
    shift_right_impl<std::int64_t, std::uint64_t>(5, 1, rounding::half_to_zero) == 2 &&
    shift_right_impl<std::int64_t, std::uint64_t>(-5, 1, rounding::half_away_from_zero) == -3 &&
    shift_right_impl<std::int64_t, std::uint64_t>(5, 1, rounding::half_to_neg_inf) == 2 &&
    shift_right_impl<std::int64_t, std::uint64_t>(3, 1, rounding::half_to_even) == 2 &&
    shift_right_impl<std::int64_t, std::uint64_t>(5, 1, rounding::half_to_even) == 2 &&
    shift_right_impl<std::int64_t, std::uint64_t>(3, 1, rounding::half_to_odd) == 1 &&
    shift_right_impl<std::int64_t, std::uint64_t>(5, 1, rounding::half_to_odd) == 3);

}  // namespace detail

/// v / 2^shift rounded by `mode`. Precondition 0 <= shift < 127 (shift <= 0 returns v; larger
/// shifts are clamped, never UB). Never overflows.
constexpr i128 shift_right(i128 v, int shift, rounding mode) noexcept {
  return detail::shift_right_impl<i128, u128>(v, shift, mode);
}

/// v / 2^shift rounded by `mode`, 64-bit. Shifts >= 63 go through the 128-bit path (the result is
/// then in [-1, 1] and fits).
[[gnu::always_inline]] constexpr std::int64_t shift_right(std::int64_t v, int shift,
                                                          rounding mode) noexcept {
  if (shift >= 63) return static_cast<std::int64_t>(shift_right(static_cast<i128>(v), shift, mode));
  return detail::shift_right_impl<std::int64_t, std::uint64_t>(v, shift, mode);
}

/// Same as shift_right(v, shift, R) with the mode fixed at compile time (hot paths).
template <rounding R>
constexpr std::int64_t shift_right(std::int64_t v, int shift) noexcept {
  return shift_right(v, shift, R);
}

/// f.template operator()<R>() with R = mode: one switch that turns a runtime mode into a
/// compile-time one for a whole loop (the batch kernels).
template <class F>
constexpr decltype(auto) with_rounding(rounding mode, F&& f) {
  using R = rounding;
  switch (mode) {
    case R::trunc_to_neg_inf:
      return f.template operator()<R::trunc_to_neg_inf>();
    case R::trunc_to_zero:
      return f.template operator()<R::trunc_to_zero>();
    case R::half_to_pos_inf:
      return f.template operator()<R::half_to_pos_inf>();
    case R::half_to_zero:
      return f.template operator()<R::half_to_zero>();
    case R::half_away_from_zero:
      return f.template operator()<R::half_away_from_zero>();
    case R::half_to_neg_inf:
      return f.template operator()<R::half_to_neg_inf>();
    case R::half_to_even:
      return f.template operator()<R::half_to_even>();
    case R::half_to_odd:
      break;
  }
  return f.template operator()<R::half_to_odd>();
}

/// Same as shift_right(v, shift, R) for 128-bit values, mode fixed at compile time.
template <rounding R>
constexpr i128 shift_right(i128 v, int shift) noexcept {
  return shift_right(v, shift, R);
}

}  // namespace magfx::fixed
