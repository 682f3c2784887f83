// cordic_atan2::angle, the scalar angle with the rounding-test shortcut
// (cordic_angle_estimate.hpp): equal to operator()'s angle on every pair of small widths in every
// rounding mode and at odd sizings, on a seeded sample of wide ones; its window bounds the
// accumulator's real error on every 12-bit first-octant pair; and the window is needed (pairs exist
// where the exact angle rounds differently from the CORDIC, and the shortcut leaves every one of
// them to the micro-rotations). The 16-bit proof is the folded sweep
// (exhaustive_cordic_atan2_16.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <random>

#include "magfx/fixed/cordic_atan2.hpp"

namespace mf = magfx::fixed;

namespace {

mf::cordic_atan2_config sized(int input_bits, int angle_bits, mf::rounding r) {
  mf::cordic_atan2_config c = mf::cordic_atan2_config::sized(input_bits, angle_bits);
  c.final_rounding = r;
  return c;
}

/// Pairs of every input_bits-bit (y, x) where angle() != operator().angle; the first in `first`.
std::uint64_t mismatches_on_every_pair(const mf::cordic_atan2& atan2, std::int64_t* first) {
  const int n = atan2.config().input_bits;
  const std::int64_t lo = -(std::int64_t{1} << (n - 1)), hi = -lo - 1;
  std::uint64_t bad = 0;
  for (std::int64_t y = lo; y <= hi; ++y)
    for (std::int64_t x = lo; x <= hi; ++x)
      if (atan2.angle(y, x) != atan2(y, x).angle && bad++ == 0) {
        first[0] = y;
        first[1] = x;
      }
  return bad;
}

/// The CORDIC's first-octant accumulator for 0 <= lo <= hi: every micro-rotation, no rounding.
std::int64_t accumulator(const mf::cordic_atan2& atan2, std::int64_t lo, std::int64_t hi) {
  mf::cordic_atan2_state s = atan2.pre_rotate(lo, hi);
  for (int i = 0; i < atan2.config().iterations; ++i) s = atan2.iterate(s, i);
  return s.z;
}

}  // namespace

TEST(CordicAngle, every_10_bit_pair_in_every_rounding_mode_equals_the_micro_rotations) {
  for (const mf::rounding r :
       {mf::rounding::trunc_to_neg_inf, mf::rounding::trunc_to_zero, mf::rounding::half_to_pos_inf,
        mf::rounding::half_to_zero, mf::rounding::half_away_from_zero,
        mf::rounding::half_to_neg_inf, mf::rounding::half_to_even, mf::rounding::half_to_odd}) {
    const mf::cordic_atan2 atan2{sized(10, 10, r)};
    std::int64_t first[2] = {0, 0};
    EXPECT_EQ(mismatches_on_every_pair(atan2, first), 0U)
        << mf::name(r) << ": first at y=" << first[0] << " x=" << first[1];
  }
}

TEST(CordicAngle, every_pair_equals_the_micro_rotations_at_other_sizings) {
  mf::cordic_atan2_config small_guards;  // many lengths with the shortcut off
  small_guards.input_bits = 11;
  small_guards.angle_bits = 11;
  small_guards.iterations = 14;
  small_guards.xy_guard_bits = 2;
  small_guards.angle_guard_bits = 4;
  mf::cordic_atan2_config few_iterations = mf::cordic_atan2_config::sized(11, 11);
  few_iterations.iterations = 9;  // window above the useful limit: the shortcut is off
  for (const mf::cordic_atan2_config& c :
       {mf::cordic_atan2_config::sized(12, 12), mf::cordic_atan2_config::sized(11, 16),
        sized(11, 14, mf::rounding::trunc_to_neg_inf), small_guards, few_iterations}) {
    const mf::cordic_atan2 atan2{c};
    std::int64_t first[2] = {0, 0};
    EXPECT_EQ(mismatches_on_every_pair(atan2, first), 0U)
        << c.input_bits << "-bit in, " << c.angle_bits << "-bit out, n=" << c.iterations
        << " G=" << c.xy_guard_bits << ": first at y=" << first[0] << " x=" << first[1];
  }
  // The last sizing takes no shortcut at all; the others take it for most lengths.
  const mf::cordic_atan2 off{few_iterations};
  for (int b = 0; b <= 11; ++b) EXPECT_TRUE(std::isinf(off.estimate().window_lsb(b))) << b;
  const mf::cordic_atan2 on{mf::cordic_atan2_config::sized(12, 12)};
  EXPECT_LT(on.estimate().window_lsb(12), 0.1);
}

TEST(CordicAngle, seeded_wide_pairs_equal_the_micro_rotations) {
  for (const auto& [n, w] : {std::pair{16, 32}, std::pair{20, 20}, std::pair{24, 24}}) {
    const mf::cordic_atan2 atan2{mf::cordic_atan2_config::sized(n, w)};
    std::mt19937_64 gen(static_cast<std::uint64_t>(n * 100 + w));
    const std::int64_t lim = std::int64_t{1} << (n - 1);
    std::uniform_int_distribution<std::int64_t> full(-lim, lim - 1);
    std::uint64_t bad = 0, shortcut = 0;
    for (int k = 0; k < 400000; ++k) {
      // Half the pairs at a random length octave, so short vectors are tried as often as long.
      std::int64_t y = full(gen), x = full(gen);
      if (k % 2 == 1) {
        const int oct = static_cast<int>(gen() % static_cast<std::uint64_t>(n - 1));
        y >>= (n - 1 - oct);
        x >>= (n - 1 - oct);
      }
      bad += atan2.angle(y, x) != atan2(y, x).angle ? 1U : 0U;
      const auto s = atan2.pre_rotate(y, x);
      const int g = atan2.config().xy_guard_bits;
      shortcut += atan2.estimate().rounded(s.y >> g, s.x >> g) >= 0 ? 1U : 0U;
    }
    EXPECT_EQ(bad, 0U) << n << "-bit in, " << w << "-bit out";
    EXPECT_GT(shortcut, 400000U / 2) << "the shortcut should decide most pairs";
  }
}

TEST(CordicAngle, window_bounds_the_accumulator_error_on_every_12_bit_first_octant_pair) {
  for (const mf::cordic_atan2_config& c :
       {mf::cordic_atan2_config::sized(12, 12), mf::cordic_atan2_config::sized(12, 16),
        sized(12, 12, mf::rounding::trunc_to_zero)}) {
    const mf::cordic_atan2 atan2{c};
    const auto& e = atan2.estimate();
    std::uint64_t violations = 0, checked = 0;
    double worst_ratio = 0.0;
    for (std::int64_t hi = 1; hi < 2048; ++hi) {
      const double win =
          e.window_lsb(static_cast<int>(std::bit_width(static_cast<std::uint64_t>(hi))));
      if (std::isinf(win)) continue;
      for (std::int64_t lo = 0; lo <= hi; ++lo) {
        const double z =
            std::ldexp(static_cast<double>(accumulator(atan2, lo, hi)), -c.angle_guard_bits);
        const double err = std::fabs(z - e.exact_lsb(lo, hi));
        violations += err > win ? 1U : 0U;
        worst_ratio = std::max(worst_ratio, err / win);
        ++checked;
      }
    }
    std::printf("W=%d %s: %llu pairs, largest error / window = %.3f\n", c.angle_bits,
                std::string(mf::name(c.final_rounding)).c_str(),
                static_cast<unsigned long long>(checked), worst_ratio);
    EXPECT_EQ(violations, 0U);
    EXPECT_GT(checked, 1000000U);
    // Tight as well as true: the worst pair uses most of its window (a window far too wide would
    // still be correct, but would send needless pairs to the micro-rotations).
    EXPECT_GT(worst_ratio, 0.5);
  }
}

TEST(CordicAngle, the_window_is_needed_and_holds_back_every_pair_it_must) {
  // Pairs whose exact angle rounds to another output than the CORDIC's: without the window the
  // shortcut would return them wrong. There must be some, and rounded() must decline each.
  const mf::cordic_atan2 atan2{mf::cordic_atan2_config::sized(12, 12)};
  const auto& e = atan2.estimate();
  std::uint64_t differ = 0, taken = 0;
  for (std::int64_t hi = 1; hi < 2048; ++hi)
    for (std::int64_t lo = 0; lo <= hi; ++lo) {
      const auto cordic = static_cast<std::int64_t>(atan2(lo, hi).angle);
      const auto exact = static_cast<std::int64_t>(std::floor(e.exact_lsb(lo, hi) + 0.5));
      if (exact == cordic) continue;
      ++differ;
      taken += e.rounded(lo, hi) >= 0 ? 1U : 0U;
    }
  std::printf("%llu first-octant pairs round differently from the exact angle\n",
              static_cast<unsigned long long>(differ));
  EXPECT_GT(differ, 100U);
  EXPECT_EQ(taken, 0U);
}

TEST(CordicAngle, out_of_range_input_is_rejected_with_its_value) {
  const mf::cordic_atan2 atan2{mf::cordic_atan2_config::sized(16, 16)};
  try {
    (void)atan2.angle(0, 32768);
    FAIL() << "no exception";
  } catch (const std::out_of_range& ex) {
    EXPECT_NE(std::string(ex.what()).find("x = 32768"), std::string::npos) << ex.what();
  }
  EXPECT_THROW((void)atan2.angle(-32769, 0), std::out_of_range);
  EXPECT_EQ(atan2.angle(0, 0), 0U);
  EXPECT_EQ(atan2.angle(-32768, -32768), atan2(-32768, -32768).angle);
}
