// Unit tests of cordic_atan2 and binary_angle: symmetry, quadrants, exact axis/diagonal values,
// atan2(0, 0), magnitude bound, config and input errors, batch == scalar, radians output.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "magfx/fixed/binary_angle.hpp"
#include "magfx/fixed/cordic_atan2.hpp"
#include "support/seed.hpp"

namespace mf = magfx::fixed;

namespace {

std::uint64_t test_seed() {
  return magfx::test_support::test_seed(20261213);
}

struct pair {
  std::int64_t y, x;
};

// Seeded random pairs over the full signed range, plus the extremes.
std::vector<pair> random_pairs(int bits, std::size_t count, std::uint64_t seed) {
  std::mt19937_64 gen(seed);
  const std::int64_t lo = -(std::int64_t{1} << (bits - 1)), hi = -lo - 1;
  std::uniform_int_distribution<std::int64_t> d(lo, hi);
  std::vector<pair> v;
  for (const std::int64_t a : {lo, lo + 1, std::int64_t{-1}, std::int64_t{0}, std::int64_t{1}, hi})
    for (const std::int64_t b :
         {lo, lo + 1, std::int64_t{-1}, std::int64_t{0}, std::int64_t{1}, hi})
      v.push_back({a, b});
  while (v.size() < count) v.push_back({d(gen), d(gen)});
  return v;
}

const mf::cordic_atan2 atan16{mf::cordic_atan2_config::sized(16, 16)};

}  // namespace

TEST(CordicAtan2, atan2_of_zero_zero_is_angle_zero_and_magnitude_zero) {
  EXPECT_EQ(atan16(0, 0), (mf::cordic_atan2_result{0, 0}));
}

TEST(CordicAtan2, axis_inputs_are_exact) {
  const int w = 16;
  const std::uint64_t q = 1U << (w - 2);
  for (std::int64_t v = 1; v <= 32768; ++v) {
    if (v <= 32767) {
      ASSERT_EQ(atan16(0, v).angle, 0U) << "x=" << v;
      ASSERT_EQ(atan16(v, 0).angle, q) << "y=" << v;
    }
    ASSERT_EQ(atan16(0, -v).angle, 2 * q) << "x=" << -v;
    ASSERT_EQ(atan16(-v, 0).angle, 3 * q) << "y=" << -v;
  }
}

TEST(CordicAtan2, diagonal_inputs_are_exact) {
  const std::uint64_t e = 1U << 13;  // 45 degrees at W = 16
  for (std::int64_t v = 1; v <= 32767; ++v) {
    ASSERT_EQ(atan16(v, v).angle, e);
    ASSERT_EQ(atan16(v, -v).angle, 3 * e);
    ASSERT_EQ(atan16(-v, -v).angle, 5 * e);
    ASSERT_EQ(atan16(-v, v).angle, 7 * e);
  }
  EXPECT_EQ(atan16(-32768, -32768).angle, 5 * e);
}

TEST(CordicAtan2, atan2_is_odd_in_y) {
  // Exact: the octant fold makes the algorithm symmetric, so angle(-y, x) == -angle(y, x) mod 2^W.
  for (const auto& p : random_pairs(16, 200000, test_seed())) {
    if (p.y == -32768) continue;  // -y not representable
    ASSERT_EQ(atan16(-p.y, p.x).angle, mf::negate_angle(atan16(p.y, p.x).angle, 16))
        << "y=" << p.y << " x=" << p.x;
  }
}

TEST(CordicAtan2, atan2_mirrors_about_the_y_axis_and_swap_is_complementary) {
  for (const auto& p : random_pairs(16, 200000, test_seed() + 1)) {
    if (p.x == 0 && p.y == 0) continue;  // documented value 0, not a mirror image
    const std::uint64_t a = atan16(p.y, p.x).angle;
    if (p.x != -32768) {
      ASSERT_EQ(atan16(p.y, -p.x).angle, mf::wrap_angle(32768 - static_cast<std::int64_t>(a), 16))
          << "y=" << p.y << " x=" << p.x;
    }
    ASSERT_EQ(atan16(p.x, p.y).angle, mf::wrap_angle(16384 - static_cast<std::int64_t>(a), 16))
        << "y=" << p.y << " x=" << p.x;
  }
}

TEST(CordicAtan2, quadrant_is_correct) {
  for (const auto& p : random_pairs(16, 200000, test_seed() + 2)) {
    if (p.x == 0 || p.y == 0) continue;
    const std::uint64_t a = atan16(p.y, p.x).angle;
    const std::uint64_t quadrant = (p.y > 0) ? (p.x > 0 ? 0 : 1) : (p.x < 0 ? 2 : 3);
    // Closed quadrant [q 90, (q+1) 90] degrees, mod 2^16.
    const std::uint64_t rel = mf::wrap_angle(static_cast<std::int64_t>(a - quadrant * 16384), 16);
    ASSERT_LE(rel, 16384U) << "y=" << p.y << " x=" << p.x << " angle=" << a;
  }
}

TEST(CordicAtan2, error_is_within_the_budget_on_random_inputs) {
  const auto& c = atan16.config();
  for (const auto& p : random_pairs(16, 200000, test_seed() + 3)) {
    if (p.x == 0 && p.y == 0) continue;
    const std::uint64_t a = atan16(p.y, p.x).angle;
    const double ref = std::atan2(static_cast<double>(p.y), static_cast<double>(p.x)) /
                       (2 * std::numbers::pi) * 65536.0;
    const double err = std::remainder(static_cast<double>(a) - ref, 65536.0);
    const double bound = mf::cordic_atan2_error_bound_lsb(
        16, c.iterations, c.xy_guard_bits, c.angle_guard_bits, c.final_rounding,
        std::hypot(static_cast<double>(p.x), static_cast<double>(p.y)));
    ASSERT_LE(std::fabs(err), bound + 1e-6) << "y=" << p.y << " x=" << p.x;
  }
}

TEST(CordicAtan2, magnitude_is_within_its_bound) {
  for (const bool comp : {true, false}) {
    auto cfg = mf::cordic_atan2_config::sized(16, 16);
    cfg.compensate_gain = comp;
    const mf::cordic_atan2 c{cfg};
    double k = 1;  // K_n
    for (int i = 0; i < cfg.iterations; ++i) k *= std::sqrt(1 + std::ldexp(1.0, -2 * i));
    const double n = cfg.iterations;
    for (const auto& p : random_pairs(16, 100000, test_seed() + 4)) {
      const double m = std::hypot(static_cast<double>(p.x), static_cast<double>(p.y));
      const double want = comp ? m : k * m;
      // Budget: rounding 1/2, floor shifts n K 2^-G (divided by K when compensated), residual
      // angle cos term |v| 2^-(2n-1), constant rounding |v| 2^-31 K.
      const double bound = 0.5 + (comp ? n : n * k) * std::ldexp(1.0, -cfg.xy_guard_bits) +
                           want * std::ldexp(1.0, -(2 * cfg.iterations - 1)) +
                           (comp ? m * k * std::ldexp(1.0, -31) : 0.0);
      ASSERT_LE(std::fabs(static_cast<double>(c(p.y, p.x).magnitude) - want), bound)
          << "y=" << p.y << " x=" << p.x << " compensate_gain=" << comp;
    }
  }
}

TEST(CordicAtan2, pre_rotate_folds_into_first_octant) {
  for (const auto& p : random_pairs(16, 20000, test_seed() + 5)) {
    const auto s = atan16.pre_rotate(p.y, p.x);
    ASSERT_GE(s.y, 0);
    ASSERT_LE(s.y, s.x);
    ASSERT_EQ(s.z, 0);
    ASSERT_EQ(s.x_negative, p.x < 0);
    ASSERT_EQ(s.y_negative, p.y < 0);
  }
}

TEST(CordicAtan2, micro_steps_compose_to_operator_call) {
  for (const auto& p : random_pairs(16, 2000, test_seed() + 6)) {
    auto s = atan16.pre_rotate(p.y, p.x);
    for (int i = 0; i < atan16.config().iterations; ++i) {
      const auto next = atan16.iterate(s, i);
      // One micro-rotation moves z by exactly one table entry.
      ASSERT_EQ(std::abs(next.z - s.z), atan16.angle_table()[static_cast<std::size_t>(i)]);
      s = next;
    }
    ASSERT_EQ(atan16.finish(s), atan16(p.y, p.x));
  }
}

TEST(CordicAtan2, batch_equals_scalar_in_every_rounding_mode) {
  const auto pairs = random_pairs(16, 10000, test_seed() + 7);
  std::vector<std::int32_t> y, x;
  for (const auto& p : pairs) {
    y.push_back(static_cast<std::int32_t>(p.y));
    x.push_back(static_cast<std::int32_t>(p.x));
  }
  for (const mf::rounding r : mf::all_roundings) {
    auto cfg = mf::cordic_atan2_config::sized(16, 16);
    cfg.final_rounding = r;
    const mf::cordic_atan2 c{cfg};
    ASSERT_TRUE(c.batch_uses_int32());
    std::vector<std::uint32_t> a(y.size());
    c.batch(y, x, a);
    for (std::size_t k = 0; k < a.size(); ++k)
      ASSERT_EQ(a[k], c(y[k], x[k]).angle) << "y=" << y[k] << " x=" << x[k] << " " << name(r);
  }
}

TEST(CordicAtan2, batch_equals_scalar_on_the_wide_fallback_path) {
  const mf::cordic_atan2 c{mf::cordic_atan2_config::sized(24, 24)};
  ASSERT_FALSE(c.batch_uses_int32());
  const auto pairs = random_pairs(24, 5000, test_seed() + 8);
  std::vector<std::int32_t> y, x;
  for (const auto& p : pairs) {
    y.push_back(static_cast<std::int32_t>(p.y));
    x.push_back(static_cast<std::int32_t>(p.x));
  }
  std::vector<std::uint32_t> a(y.size());
  c.batch(y, x, a);
  for (std::size_t k = 0; k < a.size(); ++k) ASSERT_EQ(a[k], c(y[k], x[k]).angle);
}

TEST(CordicAtan2, invalid_config_names_the_field_and_value) {
  auto cfg = mf::cordic_atan2_config::sized(16, 16);
  cfg.iterations = 0;
  try {
    mf::cordic_atan2 c{cfg};
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("iterations = 0"), std::string::npos) << e.what();
  }
  cfg = mf::cordic_atan2_config::sized(16, 16);
  cfg.angle_bits = 2;
  EXPECT_THROW(mf::cordic_atan2{cfg}, std::invalid_argument);
  cfg = mf::cordic_atan2_config::sized(16, 16);
  cfg.xy_guard_bits = 50;
  EXPECT_THROW(mf::cordic_atan2{cfg}, std::invalid_argument);
}

TEST(CordicAtan2, out_of_range_input_is_rejected_with_its_value) {
  try {
    (void)atan16(32768, 0);
    FAIL() << "no exception";
  } catch (const std::out_of_range& e) {
    EXPECT_NE(std::string(e.what()).find("y = 32768"), std::string::npos) << e.what();
  }
  std::vector<std::int32_t> y{0, 1}, x{5, -40000};
  std::vector<std::uint32_t> a(2);
  EXPECT_THROW(atan16.batch(y, x, a), std::out_of_range);
  std::vector<std::uint32_t> short_out(1);
  EXPECT_THROW(atan16.batch(y, x, short_out), std::invalid_argument);
}

TEST(BinaryAngle, wrap_negate_and_signed_view_agree) {
  EXPECT_EQ(mf::wrap_angle(-1, 16), 65535U);
  EXPECT_EQ(mf::negate_angle(0, 16), 0U);
  EXPECT_EQ(mf::negate_angle(1, 16), 65535U);
  EXPECT_EQ(mf::signed_angle(32768, 16), -32768);
  EXPECT_EQ(mf::signed_angle(32767, 16), 32767);
  EXPECT_EQ(mf::add_angle(65535, 2, 16), 1U);
  for (std::uint64_t a = 0; a < 65536; a += 97)
    ASSERT_EQ(mf::add_angle(a, mf::negate_angle(a, 16), 16), 0U);
}

TEST(BinaryAngle, degrees_round_trip_to_nearest_lsb) {
  for (std::uint64_t a = 0; a < 65536; a += 13)
    ASSERT_EQ(mf::angle_from_degrees(mf::angle_to_degrees(a, 16), 16), a);
  EXPECT_EQ(mf::angle_from_degrees(-90.0, 16), 49152U);
  EXPECT_EQ(mf::angle_from_degrees(360.0, 16), 0U);
  EXPECT_THROW((void)mf::angle_from_degrees(std::nan(""), 16), std::invalid_argument);
}

TEST(BinaryAngle, radians_output_is_within_half_lsb) {
  for (std::uint64_t a = 0; a < 65536; a += 7) {
    const std::int64_t q = mf::angle_to_radians_q(a, 16, 28, mf::rounding::half_to_even);
    const double want = static_cast<double>(mf::signed_angle(a, 16)) * 2 * std::numbers::pi /
                        65536.0 * std::ldexp(1.0, 28);
    ASSERT_LE(std::fabs(static_cast<double>(q) - want), 0.5 + 1e-6) << "a=" << a;
  }
}
