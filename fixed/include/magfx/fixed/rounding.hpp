// Rounding modes and the single shift-right-with-rounding primitive all of magfx::fixed uses.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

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

/// Every rounding mode, in declaration order (for sweeps and parsing).
inline constexpr std::array<rounding, 8> all_roundings = {
    rounding::trunc_to_neg_inf, rounding::trunc_to_zero,       rounding::half_to_pos_inf,
    rounding::half_to_zero,     rounding::half_away_from_zero, rounding::half_to_neg_inf,
    rounding::half_to_even,     rounding::half_to_odd};

/// The mode's name as spelled in the enum, e.g. "half_to_even".
constexpr std::string_view name(rounding mode) noexcept {
  switch (mode) {
    case rounding::trunc_to_neg_inf: return "trunc_to_neg_inf";
    case rounding::trunc_to_zero: return "trunc_to_zero";
    case rounding::half_to_pos_inf: return "half_to_pos_inf";
    case rounding::half_to_zero: return "half_to_zero";
    case rounding::half_away_from_zero: return "half_away_from_zero";
    case rounding::half_to_neg_inf: return "half_to_neg_inf";
    case rounding::half_to_even: return "half_to_even";
    case rounding::half_to_odd: return "half_to_odd";
  }
  return "?";
}

/// Inverse of name(rounding); nullopt for an unknown name.
constexpr std::optional<rounding> parse_rounding(std::string_view text) noexcept {
  for (const rounding r : all_roundings) {
    if (name(r) == text) return r;
  }
  return std::nullopt;
}

namespace detail {

/// Round v / 2^shift. q = floor(v / 2^shift) by arithmetic shift, r = v mod 2^shift (the dropped
/// bits, read as unsigned); the result is q or q + 1, chosen from r against half = 2^(shift-1).
/// q + 1 cannot overflow: for shift >= 1, q <= max / 2.
template <class S, class U>
constexpr S shift_right_impl(S v, int shift, rounding mode) noexcept {
  constexpr int bits = static_cast<int>(sizeof(S)) * 8;
  if (shift <= 0) return v;
  if (shift > bits - 2) shift = bits - 2;  // precondition shift < bits - 1; clamp keeps it UB-free
  const S q = static_cast<S>(v >> shift);  // arithmetic shift (defined in C++20)
  const U mask = (U{1} << shift) - U{1};
  const U r = static_cast<U>(v) & mask;
  const U half = U{1} << (shift - 1);
  bool up = false;
  switch (mode) {
    case rounding::trunc_to_neg_inf: up = false; break;
    case rounding::trunc_to_zero: up = v < 0 && r != U{0}; break;
    case rounding::half_to_pos_inf: up = r >= half; break;
    case rounding::half_to_neg_inf: up = r > half; break;
    case rounding::half_to_zero: up = r > half || (r == half && v < 0); break;
    case rounding::half_away_from_zero: up = r > half || (r == half && v >= 0); break;
    case rounding::half_to_even: up = r > half || (r == half && (q & S{1}) != S{0}); break;
    case rounding::half_to_odd: up = r > half || (r == half && (q & S{1}) == S{0}); break;
  }
  return static_cast<S>(q + static_cast<S>(up));
}

}  // namespace detail

/// v / 2^shift rounded by `mode`. Precondition 0 <= shift < 127 (shift <= 0 returns v; larger
/// shifts are clamped, never UB). Never overflows.
constexpr i128 shift_right(i128 v, int shift, rounding mode) noexcept {
  return detail::shift_right_impl<i128, u128>(v, shift, mode);
}

/// v / 2^shift rounded by `mode`, 64-bit. Shifts >= 63 go through the 128-bit path (the result is
/// then in [-1, 1] and fits).
constexpr std::int64_t shift_right(std::int64_t v, int shift, rounding mode) noexcept {
  if (shift >= 63) return static_cast<std::int64_t>(shift_right(static_cast<i128>(v), shift, mode));
  return detail::shift_right_impl<std::int64_t, std::uint64_t>(v, shift, mode);
}

/// Same as shift_right(v, shift, R) with the mode fixed at compile time (hot paths).
template <rounding R>
constexpr std::int64_t shift_right(std::int64_t v, int shift) noexcept {
  return shift_right(v, shift, R);
}

/// Same as shift_right(v, shift, R) for 128-bit values, mode fixed at compile time.
template <rounding R>
constexpr i128 shift_right(i128 v, int shift) noexcept {
  return shift_right(v, shift, R);
}

}  // namespace magfx::fixed
