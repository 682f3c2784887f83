// Shared helpers for the fixed/ tests: big-integer references and random wide integers (the
// seeds come from tests/support/seed.hpp).
#pragma once

#include <boost/multiprecision/cpp_int.hpp>
#include <cstdint>
#include <random>
#include <string>

#include "magfx/fixed/int128.hpp"

namespace magfx::fixed::test {

using big = boost::multiprecision::cpp_int;

/// i128 -> cpp_int, through two 64-bit halves (no cpp_int constructor for __int128 assumed).
inline big to_big(i128 v) {
  const bool neg = v < 0;
  const u128 mag = neg ? u128{0} - static_cast<u128>(v) : static_cast<u128>(v);
  big b = big(static_cast<std::uint64_t>(mag >> 64));
  b <<= 64;
  b += big(static_cast<std::uint64_t>(mag));
  return neg ? big(-b) : b;
}

/// A random i128 whose magnitude has a random number of bits in [0, 127].
inline i128 random_i128(std::mt19937_64& rng) {
  const int bits = static_cast<int>(rng() % 128U);
  u128 u = (static_cast<u128>(rng()) << 64) | rng();
  if (bits < 128) u &= (u128{1} << bits) - 1U;
  const i128 v = static_cast<i128>(u >> 1);  // < 2^126... keep room for sign
  return (rng() & 1U) != 0U ? -v - static_cast<i128>(rng() & 1U) : v;
}

}  // namespace magfx::fixed::test

#include "magfx/fixed/overflow.hpp"
#include "magfx/fixed/rounding.hpp"

namespace magfx::fixed::test {

/// Reference v * 2^-shift rounded by `mode` on big integers (shift < 0 multiplies): the floor
/// candidate and the next one, chosen by comparing twice the remainder with the divisor.
inline big ref_round_big(const big& v, int shift, rounding mode) {
  if (shift <= 0) return v << -shift;
  const big d = big(1) << shift;
  big r = v % d;  // cpp_int's % truncates: move it into [0, d)
  if (r < 0) r += d;
  const big f = (v - r) / d;
  const big c = f + 1;
  auto mag = [](const big& a) { return a < 0 ? big(-a) : a; };
  if (r == 0 || mode == rounding::trunc_to_neg_inf) return f;
  if (mode == rounding::trunc_to_zero) return mag(f) < mag(c) ? f : c;
  if (2 * r < d) return f;
  if (2 * r > d) return c;
  switch (mode) {
    case rounding::half_to_pos_inf:
      return c;
    case rounding::half_to_neg_inf:
      return f;
    case rounding::half_to_zero:
      return mag(f) < mag(c) ? f : c;
    case rounding::half_away_from_zero:
      return mag(f) > mag(c) ? f : c;
    case rounding::half_to_even:
      return (f % 2 == 0) ? f : c;
    default:
      return (f % 2 != 0) ? f : c;
  }
}

/// Reference fit of v into `w` bits on big integers: floor modulus for wrap, comparisons else.
inline big ref_fit_big(const big& v, int w, bool is_signed, overflow mode) {
  const big span = big(1) << w;
  const big lo = is_signed ? big(-(span / 2)) : big(0);
  const big hi = is_signed ? big(span / 2 - 1) : big(span - 1);
  switch (mode) {
    case overflow::wrap: {
      big r = ((v % span) + span) % span;
      if (is_signed && r > hi) r -= span;
      return r;
    }
    case overflow::saturate:
      return v < lo ? lo : (v > hi ? hi : v);
    case overflow::saturate_to_zero:
      return (v < lo || v > hi) ? big(0) : v;
    case overflow::saturate_symmetric: {
      const big slo = is_signed ? big(-hi) : lo;
      return v < slo ? slo : (v > hi ? hi : v);
    }
  }
  return 0;
}

}  // namespace magfx::fixed::test
