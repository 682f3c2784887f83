// Properties of the runtime qformat layer: validation, requantize, exact from_double, to_double.
#include <gtest/gtest.h>

#include <boost/multiprecision/cpp_int.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <stdexcept>

#include "fixed_test_support.hpp"
#include "magfx/fixed/qformat.hpp"
#include "support/seed.hpp"

namespace mf = magfx::fixed;
using mf::i128;
using mf::overflow;
using mf::qformat;
using mf::rounding;
using mf::test::big;

namespace {

// Exact reference for from_double: x = n / 2^k with integers n, k (from frexp, exact), scaled by
// 2^frac, rounded with cpp_int candidates, then clamped/wrapped with cpp_int.
big ref_quantize(double x, const qformat& f) {
  int e = 0;
  const double m = std::frexp(x, &e);
  const auto n = static_cast<std::int64_t>(std::ldexp(m, 53));
  // value * 2^frac = n * 2^(e - 53 + frac)
  const int p = e - 53 + f.frac;
  big v;
  if (p >= 0) {
    v = big(n) << p;
  } else {
    const big d = big(1) << -p;
    const big bn(n);
    big r = bn % d;
    if (r < 0) r += d;
    const big fl = (bn - r) / d;
    const big c = fl + 1;
    auto mag = [](const big& a) { return a < 0 ? big(-a) : a; };
    // One branch per rule of the reference, even where two rules give the same value.
    // NOLINTBEGIN(bugprone-branch-clone)
    if (r == 0) {
      v = fl;
    } else if (f.round == rounding::trunc_to_neg_inf) {
      v = fl;
    } else if (f.round == rounding::trunc_to_zero) {
      v = mag(fl) < mag(c) ? fl : c;
    } else if (2 * r < d) {
      v = fl;
    } else if (2 * r > d) {
      v = c;
    } else {
      switch (f.round) {
        case rounding::half_to_pos_inf:
          v = c;
          break;
        case rounding::half_to_neg_inf:
          v = fl;
          break;
        case rounding::half_to_zero:
          v = mag(fl) < mag(c) ? fl : c;
          break;
        case rounding::half_away_from_zero:
          v = mag(fl) > mag(c) ? fl : c;
          break;
        case rounding::half_to_even:
          v = (fl % 2 == 0) ? fl : c;
          break;
        default:
          v = (fl % 2 != 0) ? fl : c;
          break;
      }
    }
    // NOLINTEND(bugprone-branch-clone)
  }
  const big span = big(1) << f.width;
  const big lo = f.is_signed ? big(-(span / 2)) : big(0);
  const big hi = f.is_signed ? big(span / 2 - 1) : big(span - 1);
  switch (f.ovf) {
    case overflow::wrap: {
      big w = ((v % span) + span) % span;
      if (f.is_signed && w > hi) w -= span;
      return w;
    }
    case overflow::saturate:
      return v < lo ? lo : (v > hi ? hi : v);
    case overflow::saturate_to_zero:
      return (v < lo || v > hi) ? big(0) : v;
    case overflow::saturate_symmetric: {
      const big slo = f.is_signed ? big(-hi) : lo;
      return v < slo ? slo : (v > hi ? hi : v);
    }
  }
  return 0;
}

}  // namespace

TEST(QFormat, validate_names_the_bad_field_and_value) {
  EXPECT_TRUE((qformat{16, 15, true}).validate().empty());
  EXPECT_NE((qformat{0, 0, true}).validate().find("width 0"), std::string::npos);
  EXPECT_NE((qformat{64, 0, true}).validate().find("width 64"), std::string::npos);
  EXPECT_NE((qformat{8, 5000, true}).validate().find("frac 5000"), std::string::npos);
  qformat bad{8, 4, true};
  bad.round = static_cast<rounding>(42);
  EXPECT_NE(bad.validate().find("rounding 42"), std::string::npos);
}

TEST(QFormat, min_and_max_raw_span_the_width) {
  EXPECT_EQ((qformat{8, 4, true}).min_raw(), -128);
  EXPECT_EQ((qformat{8, 4, true}).max_raw(), 127);
  EXPECT_EQ((qformat{8, 4, false}).min_raw(), 0);
  EXPECT_EQ((qformat{8, 4, false}).max_raw(), 255);
  EXPECT_EQ((qformat{63, 0, true}).min_raw(), std::numeric_limits<std::int64_t>::min() / 2);
  EXPECT_EQ((qformat{63, 0, false}).max_raw(), std::numeric_limits<std::int64_t>::max());
  EXPECT_EQ((qformat{12, 3, true}).name(), "Q9.3");
  EXPECT_EQ((qformat{12, 14, false}).name(), "UQ-2.14");
}

TEST(QFormat, requantize_equals_shift_right_then_fit_to_width) {
  const std::uint64_t seed = magfx::test_support::test_seed(7, "requantize composition");
  std::mt19937_64 rng(seed);
  for (int i = 0; i < 20000; ++i) {
    qformat to{static_cast<int>(1 + rng() % 63), static_cast<int>(rng() % 80) - 20,
               (rng() & 1U) != 0U, mf::all_roundings[rng() % 8], mf::all_overflows[rng() % 4]};
    const i128 raw = mf::test::random_i128(rng);
    const int raw_frac = to.frac + static_cast<int>(rng() % 140);  // right shifts only
    const i128 shifted =
        raw_frac - to.frac <= 126 ? mf::shift_right(raw, raw_frac - to.frac, to.round) : i128{-99};
    if (shifted == -99) continue;
    ASSERT_EQ(mf::requantize(raw, raw_frac, to),
              mf::fit_to_width(shifted, to.width, to.is_signed, to.ovf))
        << to.name() << " raw " << mf::to_string(raw) << " raw_frac " << raw_frac;
  }
}

TEST(QFormat, requantize_left_shift_is_exact_or_overflows_like_the_big_integer) {
  const std::uint64_t seed = magfx::test_support::test_seed(11, "requantize left shift");
  std::mt19937_64 rng(seed);
  for (int i = 0; i < 20000; ++i) {
    qformat to{static_cast<int>(1 + rng() % 63), static_cast<int>(rng() % 40), (rng() & 1U) != 0U,
               rounding::half_to_even, mf::all_overflows[rng() % 4]};
    const i128 raw = (rng() & 3U) == 0U
                         ? mf::test::random_i128(rng)
                         : static_cast<i128>(static_cast<std::int32_t>(rng()) >> (rng() % 31));
    const int n = static_cast<int>(rng() % 150);  // left shift by n
    const big v = mf::test::to_big(raw) << n;
    const big span = big(1) << to.width;
    const big lo = to.is_signed ? big(-(span / 2)) : big(0);
    const big hi = to.is_signed ? big(span / 2 - 1) : big(span - 1);
    big want;
    switch (to.ovf) {
      case overflow::wrap:
        want = ((v % span) + span) % span;
        if (to.is_signed && want > hi) want -= span;
        break;
      case overflow::saturate:
        want = v < lo ? lo : (v > hi ? hi : v);
        break;
      case overflow::saturate_to_zero:
        want = (v < lo || v > hi) ? big(0) : v;
        break;
      case overflow::saturate_symmetric: {
        const big slo = to.is_signed ? big(-hi) : lo;
        want = v < slo ? slo : (v > hi ? hi : v);
        break;
      }
    }
    ASSERT_EQ(big(mf::requantize(raw, to.frac - n, to)), want)
        << to.name() << " " << mf::name(to.ovf) << " raw " << mf::to_string(raw) << " << " << n;
  }
}

TEST(QFormat, requantize_rounds_correctly_beyond_126_bit_shifts) {
  const qformat f{8, 0, true, rounding::half_to_even, overflow::saturate};
  // -2^127 / 2^128 = -0.5 exactly: a tie, to even gives 0; half_to_neg_inf gives -1.
  const i128 min128 = std::numeric_limits<i128>::min();
  EXPECT_EQ(mf::requantize(min128, 128, f), 0);
  qformat g = f;
  g.round = rounding::half_to_neg_inf;
  EXPECT_EQ(mf::requantize(min128, 128, g), -1);
  g.round = rounding::trunc_to_neg_inf;
  EXPECT_EQ(mf::requantize(i128{-1}, 1000, g), -1);
  g.round = rounding::trunc_to_zero;
  EXPECT_EQ(mf::requantize(i128{-1}, 1000, g), 0);
  // (2^127 - 1) / 2^127 is just below 1: nearest gives 1, floor 0.
  g.round = rounding::half_to_pos_inf;
  EXPECT_EQ(mf::requantize(std::numeric_limits<i128>::max(), 127, g), 1);
  g.round = rounding::trunc_to_neg_inf;
  EXPECT_EQ(mf::requantize(std::numeric_limits<i128>::max(), 127, g), 0);
}

TEST(QFormat, requantize_sticky_bit_keeps_near_ties_beyond_126_bit_shifts) {
  // (-2^127 + 1) / 2^128 is just above -1/2: every nearest mode must give 0, not a tie result.
  const i128 v = std::numeric_limits<i128>::min() + 1;
  for (const rounding r : mf::all_roundings) {
    const qformat f{8, 0, true, r, overflow::saturate};
    const std::int64_t want = (r == rounding::trunc_to_neg_inf) ? -1 : 0;
    EXPECT_EQ(mf::requantize(v, 128, f), want) << mf::name(r);
  }
}

TEST(QFormat, requantize_matches_big_integer_reference_for_shifts_up_to_300) {
  const std::uint64_t seed = magfx::test_support::test_seed(13, "requantize big shifts");
  std::mt19937_64 rng(seed);
  for (int i = 0; i < 20000; ++i) {
    const qformat to{static_cast<int>(1 + rng() % 63), static_cast<int>(rng() % 60) - 20,
                     (rng() & 1U) != 0U, mf::all_roundings[rng() % 8],
                     mf::all_overflows[rng() % 4]};
    i128 raw = mf::test::random_i128(rng);
    if ((rng() & 3U) == 0U) raw = -(i128{1} << (rng() % 127)) + static_cast<i128>(rng() % 3);
    const int shift = static_cast<int>(rng() % 300) - 40;
    const big r = mf::test::ref_round_big(mf::test::to_big(raw), shift, to.round);
    const big want = mf::test::ref_fit_big(r, to.width, to.is_signed, to.ovf);
    ASSERT_EQ(big(mf::requantize(raw, to.frac + shift, to)), want)
        << to.name() << " " << mf::name(to.round) << " raw " << mf::to_string(raw) << " shift "
        << shift;
  }
}

TEST(QFormat, from_double_is_exact_for_every_mode_against_big_integer_reference) {
  const std::uint64_t seed = magfx::test_support::test_seed(3, "from_double exact");
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int i = 0; i < 20000; ++i) {
    qformat f{static_cast<int>(1 + rng() % 63), static_cast<int>(rng() % 100) - 30,
              (rng() & 1U) != 0U, mf::all_roundings[rng() % 8], mf::all_overflows[rng() % 4]};
    double x = std::ldexp(unit(rng), static_cast<int>(rng() % 140) - 70);
    if ((rng() & 7U) == 0U) {  // exact ties in the target format
      x = std::ldexp(std::round(unit(rng) * 1e6) + 0.5, -f.frac);
    }
    if (x == 0.0) continue;
    ASSERT_EQ(big(mf::from_double(x, f)), ref_quantize(x, f))
        << f.name() << " " << mf::name(f.round) << " " << mf::name(f.ovf) << " x " << x;
  }
}

TEST(QFormat, from_double_ties_follow_the_rounding_mode) {
  qformat f{8, 0, true, rounding::half_to_even, overflow::saturate};
  EXPECT_EQ(mf::from_double(2.5, f), 2);
  EXPECT_EQ(mf::from_double(-2.5, f), -2);
  f.round = rounding::half_away_from_zero;
  EXPECT_EQ(mf::from_double(-2.5, f), -3);
  f.round = rounding::half_to_pos_inf;
  EXPECT_EQ(mf::from_double(-2.5, f), -2);
  f.round = rounding::trunc_to_zero;
  EXPECT_EQ(mf::from_double(-2.999, f), -2);
  // 0.1 is no tie at 29 fraction bits, so every nearest mode agrees with llround.
  const qformat q{30, 29, true, rounding::half_to_even, overflow::wrap};
  EXPECT_EQ(mf::from_double(0.1, q), std::llround(std::ldexp(0.1, 29)));
}

TEST(QFormat, from_double_refuses_nan_and_wrapping_infinity) {
  const qformat f{8, 4, true, rounding::half_to_even, overflow::wrap};
  EXPECT_THROW((void)mf::from_double(std::nan(""), f), std::invalid_argument);
  EXPECT_THROW((void)mf::from_double(INFINITY, f), std::invalid_argument);
  const qformat s{8, 4, true, rounding::half_to_even, overflow::saturate};
  EXPECT_EQ(mf::from_double(INFINITY, s), 127);
  EXPECT_EQ(mf::from_double(-INFINITY, s), -128);
}

TEST(QFormat, to_double_inverts_from_double_on_representable_values) {
  const qformat f{16, 12, true, rounding::half_to_even, overflow::saturate};
  for (std::int64_t raw = f.min_raw(); raw <= f.max_raw(); ++raw) {
    ASSERT_EQ(mf::from_double(mf::to_double(raw, f), f), raw);
  }
}

TEST(QFormat, to_string_prints_value_raw_hex_and_format) {
  const qformat f{8, 4, true};
  EXPECT_EQ(mf::to_string(-24, f), "-1.5 (0xE8, Q4.4)");
  const qformat g{8, 2, true};
  EXPECT_EQ(mf::to_string(-6, g), "-1.5 (0xFA, Q6.2)");
  const qformat u{12, 0, false};
  EXPECT_EQ(mf::to_string(5, u), "5 (0x005, UQ12.0)");
}

TEST(QFormat, requantize_records_overflow_in_site) {
  mf::overflow_site site("x");
  const qformat f{8, 0, true, rounding::trunc_to_neg_inf, overflow::saturate};
  EXPECT_EQ(mf::requantize(i128{300}, 0, f, &site), 127);
  EXPECT_EQ(mf::requantize(i128{5}, 0, f, &site), 5);
  EXPECT_EQ(site.samples, 2U);
  EXPECT_EQ(site.saturations, 1U);
  EXPECT_EQ(site.max_seen, 300);
  EXPECT_EQ(site.max_excess_lsb(), 300 - 127);
}
