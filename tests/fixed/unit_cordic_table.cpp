// Unit tests of the computed CORDIC constants (angle table, pi, inverse gain) and of the sizing
// helper's formula.
#include <gtest/gtest.h>

#include <boost/math/constants/constants.hpp>
#include <boost/multiprecision/cpp_bin_float.hpp>
#include <cmath>

#include "magfx/fixed/cordic_atan2.hpp"
#include "magfx/fixed/cordic_sizing.hpp"
#include "magfx/fixed/cordic_table.hpp"

namespace mf = magfx::fixed;
using mp = boost::multiprecision::cpp_bin_float_50;

namespace {
// round(v) of a positive multiprecision value, as an integer.
std::int64_t round_mp(const mp& v) {
  return static_cast<std::int64_t>(floor(v + mp(0.5)));
}
}  // namespace

// Compile time: the table is usable in constant expressions (atan(1) = 1/8 turn exactly).
static_assert(mf::atan_pow2_turns(0, 16) == 8192);
static_assert(mf::atan_pow2_turns(1, 16) == 4836);  // 0.0737918 turn * 65536 = 4836.04

TEST(CordicTable, angle_table_is_correctly_rounded_against_50_digit_atan) {
  const mp two_pi = 2 * boost::math::constants::pi<mp>();
  for (int bits : {8, 16, 26, 40, 62}) {
    for (int i = 0; i < 48; ++i) {
      const mp exact = atan(ldexp(mp(1), -i)) / two_pi * ldexp(mp(1), bits);
      EXPECT_EQ(mf::atan_pow2_turns(i, bits), round_mp(exact)) << "i=" << i << " bits=" << bits;
    }
  }
}

TEST(CordicTable, two_pi_constant_is_correctly_rounded) {
  const mp two_pi = 2 * boost::math::constants::pi<mp>();
  for (int f : {0, 3, 30, 62, 80}) {
    const mf::i128 got = mf::two_pi_scaled(f);
    const mp want = floor(two_pi * ldexp(mp(1), f) + mp(0.5));
    const mp got_mp = mp(static_cast<std::uint64_t>(got >> 64)) * ldexp(mp(1), 64) +
                      mp(static_cast<std::uint64_t>(got));
    EXPECT_EQ(got_mp, want) << "frac_bits=" << f;
  }
}

TEST(CordicTable, inverse_gain_is_correctly_rounded) {
  for (int n = 1; n <= 40; ++n) {
    mp k = 1;
    for (int i = 0; i < n; ++i) k *= sqrt(1 + ldexp(mp(1), -2 * i));
    EXPECT_EQ(mf::inverse_gain(n), round_mp(ldexp(mp(1), mf::inverse_gain_bits) / k)) << "n=" << n;
  }
}

TEST(CordicTable, bad_arguments_throw) {
  EXPECT_THROW((void)mf::atan_pow2_turns(-1, 16), std::invalid_argument);
  EXPECT_THROW((void)mf::atan_pow2_turns(3, 63), std::invalid_argument);
  EXPECT_THROW((void)mf::inverse_gain(0), std::invalid_argument);
  EXPECT_THROW((void)mf::cordic_angle_table(0, 16), std::invalid_argument);
}

TEST(CordicSizing, default_config_equals_sizing_for_16_bits) {
  const mf::cordic_atan2_config def;
  const mf::cordic_atan2_config sized = mf::cordic_atan2_config::sized(16, 16);
  EXPECT_EQ(def.iterations, sized.iterations);
  EXPECT_EQ(def.xy_guard_bits, sized.xy_guard_bits);
  EXPECT_EQ(def.angle_guard_bits, sized.angle_guard_bits);
}

TEST(CordicSizing, sized_config_meets_its_targets_under_the_budget) {
  for (int n : {8, 10, 12, 16, 20, 24}) {
    const auto c = mf::cordic_atan2_config::sized(n, n);
    const double at_big = mf::cordic_atan2_error_bound_lsb(
        c.angle_bits, c.iterations, c.xy_guard_bits, c.angle_guard_bits, c.final_rounding,
        std::ldexp(1.0, n - 2));
    const double at_small = mf::cordic_atan2_error_bound_lsb(
        c.angle_bits, c.iterations, c.xy_guard_bits, c.angle_guard_bits, c.final_rounding,
        std::ldexp(1.0, n - 6));
    EXPECT_LE(at_big, 0.6) << "input_bits=" << n;
    EXPECT_LE(at_small, 0.95) << "input_bits=" << n;
    EXPECT_NO_THROW(c.validate());
  }
}

TEST(CordicSizing, more_accuracy_needs_no_fewer_iterations_or_guard_bits) {
  const mf::cordic_accuracy_target loose[] = {{0.9, 10}};
  const mf::cordic_accuracy_target tight[] = {{0.55, 10}};
  const auto a = mf::size_cordic_atan2(16, loose, mf::rounding::half_to_even);
  const auto b = mf::size_cordic_atan2(16, tight, mf::rounding::half_to_even);
  EXPECT_LE(a.iterations, b.iterations);
  EXPECT_LE(a.xy_guard_bits, b.xy_guard_bits);
  EXPECT_LE(a.angle_guard_bits, b.angle_guard_bits);
}

TEST(CordicSizing, target_below_final_rounding_error_is_rejected) {
  const mf::cordic_accuracy_target bad[] = {{0.5, 10}};
  EXPECT_THROW((void)mf::size_cordic_atan2(16, bad, mf::rounding::half_to_even),
               std::invalid_argument);
  const mf::cordic_accuracy_target trunc[] = {{0.9, 10}};
  EXPECT_THROW((void)mf::size_cordic_atan2(16, trunc, mf::rounding::trunc_to_neg_inf),
               std::invalid_argument);
}
