// Binary angles: W unsigned bits = one turn (raw k means k * 360 / 2^W degrees). Wrap, negate,
// signed view, conversion to/from degrees (floating point, for I/O only) and to radians in Q
// format.
#pragma once

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "magfx/fixed/cordic_table.hpp"
#include "magfx/fixed/int128.hpp"
#include "magfx/fixed/rounding.hpp"

namespace magfx::fixed {

/// Largest binary-angle width held in a std::uint64_t.
inline constexpr int max_binary_angle_bits = 63;

/// Throws std::invalid_argument unless 1 <= bits <= 63.
inline void check_binary_angle_bits(int bits) {
  if (bits < 1 || bits > max_binary_angle_bits)
    throw std::invalid_argument("binary angle: angle_bits = " + std::to_string(bits) +
                                " outside 1.." + std::to_string(max_binary_angle_bits));
}

/// v modulo 2^bits (two's complement wrap through unsigned, defined for every v).
constexpr std::uint64_t wrap_angle(std::int64_t v, int bits) noexcept {
  return static_cast<std::uint64_t>(v) & ((std::uint64_t{1} << bits) - 1U);
}

/// (a + b) modulo 2^bits.
constexpr std::uint64_t add_angle(std::uint64_t a, std::uint64_t b, int bits) noexcept {
  return (a + b) & ((std::uint64_t{1} << bits) - 1U);
}

/// -a modulo 2^bits (the mirror image about 0 degrees).
constexpr std::uint64_t negate_angle(std::uint64_t a, int bits) noexcept {
  return (std::uint64_t{0} - a) & ((std::uint64_t{1} << bits) - 1U);
}

/// The angle read as signed, in [-2^(bits-1), 2^(bits-1)): -180 degrees inclusive to +180
/// exclusive.
constexpr std::int64_t signed_angle(std::uint64_t a, int bits) noexcept {
  const std::uint64_t sign = std::uint64_t{1} << (bits - 1);
  const std::uint64_t u = a & ((std::uint64_t{1} << bits) - 1U);
  return static_cast<std::int64_t>(u ^ sign) - static_cast<std::int64_t>(sign);
}

/// Degrees in [0, 360) of a binary angle (floating point: for display and reference checks).
inline double angle_to_degrees(std::uint64_t a, int bits) {
  return std::ldexp(static_cast<double>(a & ((std::uint64_t{1} << bits) - 1U)) * 360.0, -bits);
}

/// Nearest binary angle to `degrees` (any real value, wrapped; ties to even by std::nearbyint's
/// default mode). Floating point: for configuration and test input, not for the datapath.
inline std::uint64_t angle_from_degrees(double degrees, int bits) {
  check_binary_angle_bits(bits);
  if (!std::isfinite(degrees))
    throw std::invalid_argument("angle_from_degrees: degrees = " + std::to_string(degrees) +
                                " is not finite");
  const double turns = degrees / 360.0 - std::floor(degrees / 360.0);  // [0, 1]
  const double raw = std::nearbyint(std::ldexp(turns, bits));
  return wrap_angle(static_cast<std::int64_t>(raw), bits);
}

/// The signed angle in radians as a Q3.frac_bits raw integer in [-pi, pi):
/// shift_right(signed_angle(a) * round(2 pi 2^62), bits + 62 - frac_bits, mode). One constant
/// multiply; bits <= 60 and frac_bits <= 60 so the product fits 128 bits.
inline std::int64_t angle_to_radians_q(std::uint64_t a, int bits, int frac_bits, rounding mode) {
  check_binary_angle_bits(bits);
  if (frac_bits < 0 || frac_bits > 60)
    throw std::invalid_argument("angle_to_radians_q: frac_bits = " + std::to_string(frac_bits) +
                                " outside 0..60");
  if (bits > 60) throw std::invalid_argument("angle_to_radians_q: angle_bits above 60");
  constexpr int c = 62;
  const i128 k = two_pi_scaled(c);                                    // < 2^65
  const i128 product = static_cast<i128>(signed_angle(a, bits)) * k;  // < 2^124
  return static_cast<std::int64_t>(shift_right(product, bits + c - frac_bits, mode));
}

}  // namespace magfx::fixed
