// Runtime Q-format descriptor (width, fraction bits, sign, rounding, overflow) and requantisation.
#pragma once

#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <system_error>

#include "magfx/fixed/int128.hpp"
#include "magfx/fixed/overflow.hpp"
#include "magfx/fixed/rounding.hpp"
#include "magfx/fixed/telemetry.hpp"

namespace magfx::fixed {

/// A fixed-point format known at run time: a raw integer r of `width` bits stands for r * 2^-frac.
/// `frac` may be negative (LSB weight > 1) or exceed `width` (all bits fractional). Rounding and
/// overflow apply when a value is requantised into this format.
struct qformat {
  int width = 16;                               ///< total bits, 1..63
  int frac = 15;                                ///< fraction bits (may be < 0 or > width)
  bool is_signed = true;                        ///< two's complement if true
  rounding round = rounding::trunc_to_neg_inf;  ///< applied when fraction bits are dropped
  overflow ovf = overflow::wrap;                ///< applied when the value leaves the range

  /// Integer bits including the sign bit (ac_fixed's I): width - frac.
  [[nodiscard]] constexpr int int_bits() const noexcept { return width - frac; }
  /// Smallest raw value.
  [[nodiscard]] constexpr std::int64_t min_raw() const noexcept {
    return static_cast<std::int64_t>(min_raw_of(width, is_signed));
  }
  /// Largest raw value.
  [[nodiscard]] constexpr std::int64_t max_raw() const noexcept {
    return static_cast<std::int64_t>(max_raw_of(width, is_signed));
  }
  /// True if raw is representable.
  [[nodiscard]] constexpr bool contains(i128 raw) const noexcept {
    return fits_width(raw, width, is_signed);
  }
  /// Empty if the format is usable, else a message naming the offending field and value.
  [[nodiscard]] std::string validate() const {
    if (width < 1 || width > 63) {
      return "width " + std::to_string(width) + " out of range 1..63";
    }
    if (frac < -1000 || frac > 1000) {
      return "frac " + std::to_string(frac) + " out of range -1000..1000";
    }
    if (static_cast<unsigned>(round) > static_cast<unsigned>(rounding::half_to_odd)) {
      return "rounding " + std::to_string(static_cast<unsigned>(round)) + " is not a rounding mode";
    }
    if (static_cast<unsigned>(ovf) > static_cast<unsigned>(overflow::saturate_symmetric)) {
      return "overflow " + std::to_string(static_cast<unsigned>(ovf)) + " is not an overflow mode";
    }
    return {};
  }
  /// "Q<I>.<F>" for signed, "UQ<I>.<F>" for unsigned (I = width - frac), e.g. "Q4.4".
  [[nodiscard]] std::string name() const {
    std::string out = is_signed ? "Q" : "UQ";  // appended piecewise: avoids GCC 12 -Wrestrict noise
    out += std::to_string(int_bits());
    out += '.';
    out += std::to_string(frac);
    return out;
  }
  /// Same width, fraction and sign (rounding and overflow modes ignored).
  [[nodiscard]] constexpr bool same_layout(const qformat& o) const noexcept {
    return width == o.width && frac == o.frac && is_signed == o.is_signed;
  }
  friend constexpr bool operator==(const qformat&, const qformat&) noexcept = default;
};

namespace detail {

/// v * 2^n for n > 0, exact when it fits in i128; otherwise a same-signed stand-in of magnitude
/// 2^127 - 1 (every destination of <= 63 bits overflows either way) and `exact` is false.
constexpr i128 shift_left_checked(i128 v, int n, bool& exact) noexcept {
  exact = true;
  if (v == 0) return 0;
  if (n < 127) {
    const i128 lim_hi = std::numeric_limits<i128>::max() >> n;
    const i128 lim_lo = std::numeric_limits<i128>::min() >> n;
    if (v >= lim_lo && v <= lim_hi) return static_cast<i128>(static_cast<u128>(v) << n);
  }
  exact = false;
  return v > 0 ? std::numeric_limits<i128>::max() : std::numeric_limits<i128>::min();
}

/// Shift right by any amount >= 0 with correct rounding: beyond 126 bits the dropped bits are
/// folded into a sticky LSB first (rounding only needs floor, the half bit and "rest nonzero").
constexpr i128 shift_right_any(i128 v, int shift, rounding mode) noexcept {
  if (shift > 126) {
    const int k = shift - 126;
    if (k >= 127) {
      v = v < 0 ? -1 : (v > 0 ? 1 : 0);
    } else {
      const bool sticky = (static_cast<u128>(v) & ((u128{1} << k) - 1U)) != 0U;
      v = (v >> k) | static_cast<i128>(sticky);
    }
    shift = 126;
  }
  return shift_right(v, shift, mode);
}

}  // namespace detail

namespace detail {

/// requantize() of a 64-bit value whose shift = raw_frac - to.frac lies in [0, 63): the one
/// 64-bit form of the rule, requantize()'s fast path, and the whole of it for callers that checked
/// the shift once per configuration (the pipeline's int64 stages). Same result as the 128-bit
/// path: shift_right's 64-bit and 128-bit forms agree on every value.
[[gnu::always_inline]] constexpr std::int64_t requantize_int64(std::int64_t raw, int shift,
                                                               const qformat& to,
                                                               overflow_site* site,
                                                               bool* clipped = nullptr) noexcept {
  const std::int64_t v = shift > 0 ? shift_right(raw, shift, to.round) : raw;
  if (site != nullptr) site->observe(v, to.width, to.is_signed, to.ovf);
  const std::int64_t r = fit_to_width64(v, to.width, to.is_signed, to.ovf);
  if (clipped != nullptr) *clipped |= r != v;  // the overflow mode changed the value
  return r;
}

/// True if requantize() may take requantize_int64: the shift is in [0, 63).
constexpr bool int64_shift(int shift) noexcept {
  return shift >= 0 && shift < 63;
}

/// requantize() beyond its 64-bit fast path: 128-bit values, long shifts, left shifts.
constexpr std::int64_t requantize_general(i128 raw, int raw_frac, const qformat& to,
                                          overflow_site* site, bool* clipped) noexcept;

}  // namespace detail

/// Requantise `raw` (a value raw * 2^-raw_frac) into format `to`: shift by raw_frac - to.frac with
/// to.round (left shifts are exact), then fit_to_width with to.ovf. If `site` is non-null the
/// pre-overflow value is recorded there. If `clipped` is non-null, *clipped is set (never cleared)
/// when the overflow mode changed the value (saturation or wrap). `to` must be valid.
[[gnu::always_inline]] constexpr std::int64_t requantize(i128 raw, int raw_frac, const qformat& to,
                                                         overflow_site* site = nullptr,
                                                         bool* clipped = nullptr) noexcept {
  const int shift = raw_frac - to.frac;
  // 64-bit fast path, inlined (the formats are often constants, and then it folds to a few
  // instructions).
  if (detail::int64_shift(shift) && raw >= std::numeric_limits<std::int64_t>::min() &&
      raw <= std::numeric_limits<std::int64_t>::max())
    return detail::requantize_int64(static_cast<std::int64_t>(raw), shift, to, site, clipped);
  return detail::requantize_general(raw, raw_frac, to, site, clipped);
}

constexpr std::int64_t detail::requantize_general(i128 raw, int raw_frac, const qformat& to,
                                                  overflow_site* site, bool* clipped) noexcept {
  const int shift = raw_frac - to.frac;
  i128 v = raw;
  if (shift > 0) {
    v = detail::shift_right_any(raw, shift, to.round);
  } else if (shift < 0) {
    bool exact = true;
    v = detail::shift_left_checked(raw, -shift, exact);
    if (!exact && to.ovf == overflow::wrap) {
      // Only the low bits matter for wrap; an unsigned shift gives them (0 once n >= 128).
      const i128 low = -shift < 128 ? static_cast<i128>(static_cast<u128>(raw) << -shift) : 0;
      if (site != nullptr) site->observe(v, to.width, to.is_signed, to.ovf);
      if (clipped != nullptr) *clipped = true;  // the shift itself lost high bits
      return static_cast<std::int64_t>(wrap_to_width(low, to.width, to.is_signed));
    }
  }
  if (site != nullptr) site->observe(v, to.width, to.is_signed, to.ovf);
  const std::int64_t r = fit_to_width(v, to.width, to.is_signed, to.ovf);
  if (clipped != nullptr) *clipped |= r != v;
  return r;
}

/// Requantise a raw value of format `from` into format `to`.
constexpr std::int64_t requantize(std::int64_t raw, const qformat& from, const qformat& to,
                                  overflow_site* site = nullptr) noexcept {
  return requantize(static_cast<i128>(raw), from.frac, to, site);
}

/// The raw value nearest to x under fmt's rounding and overflow, computed exactly: x is split
/// into an integer mantissa and a power of two (std::frexp is exact), then requantised, so no
/// intermediate rounding happens. Throws std::invalid_argument for NaN, and for infinity under
/// wrap (no low bits to keep); infinities saturate under the saturating modes.
inline std::int64_t from_double(double x, const qformat& fmt, overflow_site* site = nullptr) {
  if (std::isnan(x))
    throw std::invalid_argument("from_double: NaN cannot be quantised to " + fmt.name());
  if (std::isinf(x)) {
    if (fmt.ovf == overflow::wrap) {
      throw std::invalid_argument("from_double: infinity cannot be wrapped into " + fmt.name());
    }
    const i128 big = x > 0 ? std::numeric_limits<i128>::max() : std::numeric_limits<i128>::min();
    if (site != nullptr) site->observe(big, fmt.width, fmt.is_signed, fmt.ovf);
    return fit_to_width(big, fmt.width, fmt.is_signed, fmt.ovf);
  }
  int exp = 0;
  const double m = std::frexp(x, &exp);                        // x = m * 2^exp, 0.5 <= |m| < 1
  constexpr int digits = std::numeric_limits<double>::digits;  // 53
  const auto mant = static_cast<std::int64_t>(std::ldexp(m, digits));  // exact integer
  // x = mant * 2^(exp - 53), i.e. a raw value with frac = 53 - exp.
  return requantize(static_cast<i128>(mant), digits - exp, fmt, site);
}

/// raw * 2^-frac as a double (exact when raw has at most 53 significant bits).
inline double to_double(std::int64_t raw, const qformat& fmt) noexcept {
  return std::ldexp(static_cast<double>(raw), -fmt.frac);
}

/// "value (0xRAW, Qi.f)", e.g. "-1.5 (0xFA, Q4.4)": the shortest decimal that round-trips the
/// double value, the raw bits in hex zero-padded to the width, and the format name.
inline std::string to_string(std::int64_t raw, const qformat& fmt) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, to_double(raw, fmt));
  std::string out(buf, res.ec == std::errc{} ? res.ptr : buf);
  out += " (" + to_hex(raw, fmt.width, true) + ", " + fmt.name() + ")";
  return out;
}

}  // namespace magfx::fixed
