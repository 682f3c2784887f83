// Overflow modes and fit_to_width, the single primitive that fits a value into a bit width.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include "magfx/fixed/enum_names.hpp"
#include "magfx/fixed/int128.hpp"

namespace magfx::fixed {

/// What happens to a value outside the range of its destination width (ac_fixed equivalents in
/// brackets). See docs/rounding-and-overflow.md.
enum class overflow : std::uint8_t {
  wrap,                ///< keep the low `width` bits, two's complement (AC_WRAP)
  saturate,            ///< clamp to [min, max] (AC_SAT)
  saturate_to_zero,    ///< out-of-range values become 0 (AC_SAT_ZERO)
  saturate_symmetric,  ///< signed: clamp to [-max, max], so min itself becomes -max (AC_SAT_SYM)
};

/// The modes' names (name(), parse_overflow()), in declaration order.
template <>
struct detail::enum_names<overflow> {
  static constexpr std::array<std::string_view, 4> names = {"wrap", "saturate", "saturate_to_zero",
                                                            "saturate_symmetric"};
};

/// Every overflow mode, in declaration order.
inline constexpr auto all_overflows = all_values_of<overflow>;

/// Inverse of name(overflow); nullopt for an unknown name.
constexpr std::optional<overflow> parse_overflow(std::string_view text) noexcept {
  return parse_enum<overflow>(text);
}

namespace detail {

// The range and fitting rules below are written once, for a signed integer type S (i128, or
// std::int64_t in the hot paths) and its unsigned twin U; every limit of a width of at most
// 63 bits fits both.

/// Smallest raw value of a `width`-bit integer in S: -2^(width-1) or 0.
template <class S, class U>
constexpr S min_raw_in(int width, bool is_signed) noexcept {
  return is_signed ? static_cast<S>(U{0} - (U{1} << (width - 1))) : S{0};
}

/// Largest raw value of a `width`-bit integer in S: 2^(width-1) - 1 or 2^width - 1.
template <class S, class U>
constexpr S max_raw_in(int width, bool is_signed) noexcept {
  return static_cast<S>((U{1} << (is_signed ? width - 1 : width)) - U{1});
}

/// Two's complement wrap of v to `width` bits: mask through unsigned, then sign-extend by
/// (u ^ s) - s with s the sign bit, so no signed overflow occurs.
template <class S, class U>
[[gnu::always_inline]] constexpr S wrap_in(S v, int width, bool is_signed) noexcept {
  const U u = static_cast<U>(v) & ((U{1} << width) - U{1});
  if (!is_signed) return static_cast<S>(u);
  const U sign = U{1} << (width - 1);
  return static_cast<S>(u ^ sign) - static_cast<S>(sign);
}

/// fit_to_width in S arithmetic (see there).
template <class S, class U>
[[gnu::always_inline]] constexpr std::int64_t fit_in(S v, int width, bool is_signed,
                                                     overflow mode) noexcept {
  const int w = width < 1 ? 1 : (width > 63 ? 63 : width);
  const S lo = min_raw_in<S, U>(w, is_signed);
  const S hi = max_raw_in<S, U>(w, is_signed);
  switch (mode) {
    case overflow::wrap:
      return static_cast<std::int64_t>(wrap_in<S, U>(v, w, is_signed));
    case overflow::saturate:
      break;
    case overflow::saturate_to_zero:
      return static_cast<std::int64_t>((v < lo || v > hi) ? S{0} : v);
    case overflow::saturate_symmetric:
      if (is_signed) return static_cast<std::int64_t>(v > hi ? hi : (v < -hi ? -hi : v));
      break;
  }
  return static_cast<std::int64_t>(v < lo ? lo : (v > hi ? hi : v));
}

}  // namespace detail

/// Smallest raw value of a `width`-bit integer (1 <= width <= 127): -2^(width-1) or 0.
constexpr i128 min_raw_of(int width, bool is_signed) noexcept {
  return detail::min_raw_in<i128, u128>(width, is_signed);
}

/// Largest raw value of a `width`-bit integer (1 <= width <= 127): 2^(width-1) - 1 or 2^width - 1.
constexpr i128 max_raw_of(int width, bool is_signed) noexcept {
  return detail::max_raw_in<i128, u128>(width, is_signed);
}

/// True if v is representable in `width` bits.
constexpr bool fits_width(i128 v, int width, bool is_signed) noexcept {
  return v >= min_raw_of(width, is_signed) && v <= max_raw_of(width, is_signed);
}

/// Two's complement wrap of v to `width` bits (1 <= width <= 127).
constexpr i128 wrap_to_width(i128 v, int width, bool is_signed) noexcept {
  return detail::wrap_in<i128, u128>(v, width, is_signed);
}

/// Fit v into `width` bits (1..63; signed two's complement or unsigned) by `mode`. In-range
/// values are returned unchanged (except the signed minimum under saturate_symmetric, which
/// becomes -max). Out-of-range width is clamped to 1..63, never UB.
constexpr std::int64_t fit_to_width(i128 v, int width, bool is_signed, overflow mode) noexcept {
  return detail::fit_in<i128, u128>(v, width, is_signed, mode);
}

/// fit_to_width for a 64-bit v, the same rule in 64-bit arithmetic. Always inlined: it is the
/// tail of every hot requantisation.
[[gnu::always_inline]] constexpr std::int64_t fit_to_width64(std::int64_t v, int width,
                                                             bool is_signed,
                                                             overflow mode) noexcept {
  return detail::fit_in<std::int64_t, std::uint64_t>(v, width, is_signed, mode);
}

/// Same as fit_to_width(v, width, is_signed, O) with the mode fixed at compile time.
template <overflow O>
constexpr std::int64_t fit_to_width(i128 v, int width, bool is_signed) noexcept {
  return fit_to_width(v, width, is_signed, O);
}

}  // namespace magfx::fixed
