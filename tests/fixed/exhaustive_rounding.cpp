// Exhaustive check of shift_right (every rounding mode) and fit_to_width (every overflow mode)
// for every value of 8..12-bit widths, against independently written integer references.
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <vector>

#include "fixed_test_support.hpp"
#include "magfx/fixed/overflow.hpp"
#include "magfx/fixed/rounding.hpp"
#include "support/seed.hpp"

namespace mf = magfx::fixed;
using mf::i128;
using mf::overflow;
using mf::rounding;
using mf::test::big;

namespace {

// Reference rounding of v / 2^s: the two candidates f = floor and f + 1 and the remainder
// 2 * (v - f d) compared with d; ties are resolved by looking at the candidates themselves
// (magnitude, parity), not at the bits the implementation uses.
template <class Int>
Int ref_round(Int v, Int d, rounding mode) {
  const Int m = ((v % d) + d) % d;  // floor modulus, in [0, d)
  const Int f = (v - m) / d;        // exact division: floor(v / d)
  const Int c = f + 1;
  if (m == 0) return f;
  const Int twice = 2 * m;
  auto abs_of = [](Int x) { return x < 0 ? Int(-x) : x; };
  switch (mode) {
    case rounding::trunc_to_neg_inf:
      return f;
    case rounding::trunc_to_zero:
      return abs_of(f) < abs_of(c) ? f : c;
    default:
      break;
  }
  if (twice < d) return f;
  if (twice > d) return c;
  switch (mode) {
    case rounding::half_to_pos_inf:
      return c;
    case rounding::half_to_neg_inf:
      return f;
    case rounding::half_to_zero:
      return abs_of(f) < abs_of(c) ? f : c;
    case rounding::half_away_from_zero:
      return abs_of(f) > abs_of(c) ? f : c;
    case rounding::half_to_even:
      return (f % 2 == 0) ? f : c;
    case rounding::half_to_odd:
      return (f % 2 != 0) ? f : c;
    default:
      return f;
  }
}

template <rounding R>
std::int64_t shift_fixed(std::int64_t v, int s) {
  return mf::shift_right<R>(v, s);
}

std::int64_t shift_by_template(std::int64_t v, int s, rounding mode) {
  switch (mode) {
    case rounding::trunc_to_neg_inf:
      return shift_fixed<rounding::trunc_to_neg_inf>(v, s);
    case rounding::trunc_to_zero:
      return shift_fixed<rounding::trunc_to_zero>(v, s);
    case rounding::half_to_pos_inf:
      return shift_fixed<rounding::half_to_pos_inf>(v, s);
    case rounding::half_to_zero:
      return shift_fixed<rounding::half_to_zero>(v, s);
    case rounding::half_away_from_zero:
      return shift_fixed<rounding::half_away_from_zero>(v, s);
    case rounding::half_to_neg_inf:
      return shift_fixed<rounding::half_to_neg_inf>(v, s);
    case rounding::half_to_even:
      return shift_fixed<rounding::half_to_even>(v, s);
    case rounding::half_to_odd:
      return shift_fixed<rounding::half_to_odd>(v, s);
  }
  return 0;
}

// Reference overflow: the value mod 2^w by floor modulus, or clamping by comparisons.
std::int64_t ref_fit(std::int64_t v, int w, bool is_signed, overflow mode) {
  const std::int64_t span = std::int64_t{1} << w;
  const std::int64_t lo = is_signed ? -(span / 2) : 0;
  const std::int64_t hi = is_signed ? span / 2 - 1 : span - 1;
  switch (mode) {
    case overflow::wrap: {
      std::int64_t r = ((v % span) + span) % span;
      if (is_signed && r > hi) r -= span;
      return r;
    }
    case overflow::saturate:
      return v < lo ? lo : (v > hi ? hi : v);
    case overflow::saturate_to_zero:
      return (v < lo || v > hi) ? 0 : v;
    case overflow::saturate_symmetric: {
      const std::int64_t slo = is_signed ? -hi : lo;
      return v < slo ? slo : (v > hi ? hi : v);
    }
  }
  return 0;
}

}  // namespace

TEST(ExhaustiveRounding, shift_right_matches_floor_division_reference_for_8_to_12_bit_values) {
  std::uint64_t checked = 0;
  for (int w = 8; w <= 12; ++w) {
    const std::int64_t lo = -(std::int64_t{1} << (w - 1));
    const std::int64_t hi = (std::int64_t{1} << w) - 1;  // both signs, and every unsigned value
    for (const rounding mode : mf::all_roundings) {
      for (int s = 0; s <= w + 1; ++s) {
        const std::int64_t d = std::int64_t{1} << s;
        for (std::int64_t v = lo; v <= hi; ++v) {
          const std::int64_t want = ref_round<std::int64_t>(v, d, mode);
          const std::int64_t got = mf::shift_right(v, s, mode);
          if (got != want || shift_by_template(v, s, mode) != want ||
              mf::shift_right(static_cast<i128>(v), s, mode) != static_cast<i128>(want)) {
            FAIL() << "mode " << mf::name(mode) << " v " << v << " shift " << s << ": got " << got
                   << " want " << want;
          }
          ++checked;
        }
      }
    }
  }
  EXPECT_GT(checked, 1'000'000U);
}

TEST(ExhaustiveRounding, shift_right_is_exact_at_extremes_of_int64_and_int128) {
  const std::uint64_t seed = magfx::test_support::test_seed(20261213, "shift_right extremes");
  std::mt19937_64 rng(seed);
  std::vector<i128> values = {0, 1, -1, 2, -2, 3, -3};
  const i128 max128 = std::numeric_limits<i128>::max();
  const i128 min128 = std::numeric_limits<i128>::min();
  for (const i128 v : {max128, min128, max128 - 1, min128 + 1, i128{INT64_MAX}, i128{INT64_MIN},
                       i128{INT64_MIN} + 1, i128{INT64_MAX} - 1}) {
    values.push_back(v);
  }
  for (int i = 0; i < 2000; ++i) values.push_back(mf::test::random_i128(rng));
  for (int s = 1; s < 127; ++s) {  // exact ties at every shift, positive and negative
    values.push_back(i128{1} << (s - 1));
    values.push_back(-(i128{1} << (s - 1)));
    values.push_back((i128{3} << (s - 1)) & max128);
    values.push_back(-((i128{3} << (s - 1)) & max128));
  }
  for (const i128 v : values) {
    const big bv = mf::test::to_big(v);
    const bool fits64 = v >= INT64_MIN && v <= INT64_MAX;
    for (int s = 0; s < 127; s += (fits64 || s < 8 || s > 118) ? 1 : 7) {
      const big d = big(1) << s;
      for (const rounding mode : mf::all_roundings) {
        const big want = ref_round<big>(bv, d, mode);
        ASSERT_EQ(mf::test::to_big(mf::shift_right(v, s, mode)), want)
            << mf::name(mode) << " v " << mf::to_string(v) << " shift " << s;
        if (fits64) {
          ASSERT_EQ(big(mf::shift_right(static_cast<std::int64_t>(v), s, mode)), want)
              << mf::name(mode) << " int64 v " << mf::to_string(v) << " shift " << s;
        }
      }
    }
  }
}

TEST(ExhaustiveRounding, fit_to_width_matches_modulus_and_clamp_reference_for_every_width) {
  std::uint64_t checked = 0;
  for (int w = 1; w <= 12; ++w) {
    const std::int64_t reach = std::int64_t{1} << (w + 2);
    for (const overflow mode : mf::all_overflows) {
      for (const bool is_signed : {true, false}) {
        for (std::int64_t v = -reach; v < reach; ++v) {
          const std::int64_t got = mf::fit_to_width(v, w, is_signed, mode);
          const std::int64_t want = ref_fit(v, w, is_signed, mode);
          if (got != want) {
            FAIL() << mf::name(mode) << (is_signed ? " signed" : " unsigned") << " width " << w
                   << " v " << v << ": got " << got << " want " << want;
          }
          ++checked;
        }
      }
    }
  }
  EXPECT_GT(checked, 500'000U);
}

TEST(ExhaustiveRounding, fit_to_width_handles_int128_extremes_for_widths_1_to_63) {
  const i128 max128 = std::numeric_limits<i128>::max();
  const i128 min128 = std::numeric_limits<i128>::min();
  for (int w = 1; w <= 63; ++w) {
    const big span = big(1) << w;
    for (const bool is_signed : {true, false}) {
      const big lo = is_signed ? big(-(span / 2)) : big(0);
      const big hi = is_signed ? big(span / 2 - 1) : big(span - 1);
      for (const i128 v : {max128, min128, i128{0}, i128{INT64_MAX}, i128{INT64_MIN},
                           mf::min_raw_of(w, is_signed), mf::max_raw_of(w, is_signed),
                           mf::min_raw_of(w, is_signed) - 1, mf::max_raw_of(w, is_signed) + 1}) {
        const big bv = mf::test::to_big(v);
        big wrapped = ((bv % span) + span) % span;
        if (is_signed && wrapped > hi) wrapped -= span;
        const big clamped = bv < lo ? lo : (bv > hi ? hi : bv);
        const big slo = is_signed ? big(-hi) : lo;
        const big sym = bv < slo ? slo : (bv > hi ? hi : bv);
        const big zero = (bv < lo || bv > hi) ? big(0) : bv;
        const auto at = [&](overflow m) { return big(mf::fit_to_width(v, w, is_signed, m)); };
        ASSERT_EQ(at(overflow::wrap), wrapped) << "width " << w << " v " << mf::to_string(v);
        ASSERT_EQ(at(overflow::saturate), clamped) << "width " << w << " v " << mf::to_string(v);
        ASSERT_EQ(at(overflow::saturate_symmetric), sym) << "width " << w;
        ASSERT_EQ(at(overflow::saturate_to_zero), zero) << "width " << w;
      }
    }
  }
}

TEST(ExhaustiveRounding, mode_names_round_trip_through_parse) {
  for (const rounding r : mf::all_roundings) EXPECT_EQ(mf::parse_rounding(mf::name(r)), r);
  for (const overflow o : mf::all_overflows) EXPECT_EQ(mf::parse_overflow(mf::name(o)), o);
  EXPECT_FALSE(mf::parse_rounding("nearest").has_value());
  EXPECT_FALSE(mf::parse_overflow("clamp").has_value());
}
