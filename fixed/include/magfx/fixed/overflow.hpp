// Overflow modes and fit_to_width, the single primitive that fits a value into a bit width.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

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

/// Every overflow mode, in declaration order.
inline constexpr std::array<overflow, 4> all_overflows = {
    overflow::wrap, overflow::saturate, overflow::saturate_to_zero, overflow::saturate_symmetric};

/// The mode's name as spelled in the enum, e.g. "saturate".
constexpr std::string_view name(overflow mode) noexcept {
  switch (mode) {
    case overflow::wrap:
      return "wrap";
    case overflow::saturate:
      return "saturate";
    case overflow::saturate_to_zero:
      return "saturate_to_zero";
    case overflow::saturate_symmetric:
      return "saturate_symmetric";
  }
  return "?";
}

/// Inverse of name(overflow); nullopt for an unknown name.
constexpr std::optional<overflow> parse_overflow(std::string_view text) noexcept {
  for (const overflow o : all_overflows) {
    if (name(o) == text) return o;
  }
  return std::nullopt;
}

/// Smallest raw value of a `width`-bit integer (1 <= width <= 127): -2^(width-1) or 0.
constexpr i128 min_raw_of(int width, bool is_signed) noexcept {
  return is_signed ? -(i128{1} << (width - 1)) : i128{0};
}

/// Largest raw value of a `width`-bit integer (1 <= width <= 127): 2^(width-1) - 1 or 2^width - 1.
constexpr i128 max_raw_of(int width, bool is_signed) noexcept {
  return is_signed ? (i128{1} << (width - 1)) - 1 : (i128{1} << width) - 1;
}

/// True if v is representable in `width` bits.
constexpr bool fits_width(i128 v, int width, bool is_signed) noexcept {
  return v >= min_raw_of(width, is_signed) && v <= max_raw_of(width, is_signed);
}

/// Two's complement wrap of v to `width` bits: mask through unsigned, then sign-extend by
/// (u ^ s) - s with s the sign bit, so no signed overflow occurs.
constexpr i128 wrap_to_width(i128 v, int width, bool is_signed) noexcept {
  const u128 mask = (u128{1} << width) - 1U;
  const u128 u = static_cast<u128>(v) & mask;
  if (!is_signed) return static_cast<i128>(u);
  const u128 sign = u128{1} << (width - 1);
  return static_cast<i128>(u ^ sign) - static_cast<i128>(sign);
}

/// Fit v into `width` bits (1..63; signed two's complement or unsigned) by `mode`. In-range
/// values are returned unchanged (except the signed minimum under saturate_symmetric, which
/// becomes -max). Out-of-range width is clamped to 1..63, never UB.
constexpr std::int64_t fit_to_width(i128 v, int width, bool is_signed, overflow mode) noexcept {
  if (width < 1) width = 1;
  if (width > 63) width = 63;
  const i128 lo = min_raw_of(width, is_signed);
  const i128 hi = max_raw_of(width, is_signed);
  switch (mode) {
    case overflow::wrap:
      return static_cast<std::int64_t>(wrap_to_width(v, width, is_signed));
    case overflow::saturate:
      break;
    case overflow::saturate_to_zero:
      return (v < lo || v > hi) ? 0 : static_cast<std::int64_t>(v);
    case overflow::saturate_symmetric:
      if (is_signed) {
        if (v > hi) return static_cast<std::int64_t>(hi);
        if (v < -hi) return static_cast<std::int64_t>(-hi);
        return static_cast<std::int64_t>(v);
      }
      break;
  }
  if (v < lo) return static_cast<std::int64_t>(lo);
  if (v > hi) return static_cast<std::int64_t>(hi);
  return static_cast<std::int64_t>(v);
}

/// fit_to_width for a 64-bit v, in 64-bit arithmetic: the same limits and modes (every limit of a
/// 1..63-bit width fits int64). Always inlined: it is the tail of every hot requantisation.
[[gnu::always_inline]] constexpr std::int64_t fit_to_width64(std::int64_t v, int width,
                                                             bool is_signed,
                                                             overflow mode) noexcept {
  const int w = width < 1 ? 1 : (width > 63 ? 63 : width);
  const std::int64_t lo = is_signed ? -(std::int64_t{1} << (w - 1)) : 0;
  const std::int64_t hi = is_signed ? (std::int64_t{1} << (w - 1)) - 1
                                    : static_cast<std::int64_t>((std::uint64_t{1} << w) - 1U);
  switch (mode) {
    case overflow::wrap: {
      const std::uint64_t u = static_cast<std::uint64_t>(v) & ((std::uint64_t{1} << w) - 1U);
      if (!is_signed) return static_cast<std::int64_t>(u);
      const std::uint64_t sign = std::uint64_t{1} << (w - 1);
      return static_cast<std::int64_t>(u ^ sign) - static_cast<std::int64_t>(sign);
    }
    case overflow::saturate:
      break;
    case overflow::saturate_to_zero:
      return (v < lo || v > hi) ? 0 : v;
    case overflow::saturate_symmetric:
      if (is_signed) return v > hi ? hi : (v < -hi ? -hi : v);
      break;
  }
  return v < lo ? lo : (v > hi ? hi : v);
}

/// Same as fit_to_width(v, width, is_signed, O) with the mode fixed at compile time.
template <overflow O>
constexpr std::int64_t fit_to_width(i128 v, int width, bool is_signed) noexcept {
  return fit_to_width(v, width, is_signed, O);
}

}  // namespace magfx::fixed
