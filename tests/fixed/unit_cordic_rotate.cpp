// Unit tests of cordic_rotate: sin/cos error bound (every 16-bit angle), sin^2 + cos^2, exact
// quarter turns, vector rotation accuracy and length preservation, inverse rotation, errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <numbers>
#include <random>
#include <string>

#include "magfx/fixed/binary_angle.hpp"
#include "magfx/fixed/cordic_rotate.hpp"
#include "support/seed.hpp"

namespace mf = magfx::fixed;

namespace {

std::uint64_t test_seed() {
  return magfx::test_support::test_seed(20261213);
}

double radians(std::uint64_t a, int w) {
  return static_cast<double>(a) * 2 * std::numbers::pi / std::ldexp(1.0, w);
}

const mf::cordic_rotate rot16{mf::cordic_rotate_config::sized(16, 16)};

}  // namespace

TEST(CordicRotate, default_config_equals_sizing_for_16_bits) {
  const mf::cordic_rotate_config def;
  const auto s = mf::cordic_rotate_config::sized(16, 16);
  EXPECT_EQ(def.iterations, s.iterations);
  EXPECT_EQ(def.xy_guard_bits, s.xy_guard_bits);
  EXPECT_EQ(def.angle_guard_bits, s.angle_guard_bits);
}

TEST(CordicRotate, sincos_error_is_within_its_bound_for_every_16_bit_angle) {
  const int f = rot16.config().sincos_frac_bits();
  const double one = std::ldexp(1.0, f);
  const double bound = rot16.error_bound_lsb(one);
  double worst = 0;
  for (std::uint64_t a = 0; a < 65536; ++a) {
    const auto sc = rot16.sincos(a);
    const double t = radians(a, 16);
    const double ec = std::fabs(static_cast<double>(sc.x) - std::cos(t) * one);
    const double es = std::fabs(static_cast<double>(sc.y) - std::sin(t) * one);
    worst = std::max({worst, ec, es});
    ASSERT_LE(ec, bound) << "angle=" << a;
    ASSERT_LE(es, bound) << "angle=" << a;
  }
  std::printf("sincos Q2.%d: max error %.4f LSB (bound %.4f)\n", f, worst, bound);
}

TEST(CordicRotate, sin_squared_plus_cos_squared_is_one_within_bound) {
  const int f = rot16.config().sincos_frac_bits();
  const double one = std::ldexp(1.0, f);
  const double e = rot16.error_bound_lsb(one);
  // |s^2 + c^2 - 1| <= 2 (|s| + |c|) e + 2 e^2 in units of 2^-2f, with |s| + |c| <= sqrt 2.
  const double bound = (2 * std::numbers::sqrt2 * one * e + 2 * e * e) / (one * one);
  for (std::uint64_t a = 0; a < 65536; ++a) {
    const auto sc = rot16.sincos(a);
    const double c = static_cast<double>(sc.x), s = static_cast<double>(sc.y);
    ASSERT_LE(std::fabs((c * c + s * s) / (one * one) - 1.0), bound) << "angle=" << a;
  }
}

TEST(CordicRotate, quarter_turns_are_exact) {
  const std::int64_t one = std::int64_t{1} << rot16.config().sincos_frac_bits();
  EXPECT_EQ(rot16.sincos(0), (mf::cordic_vec2{one, 0}));
  EXPECT_EQ(rot16.sincos(16384), (mf::cordic_vec2{0, one}));
  EXPECT_EQ(rot16.sincos(32768), (mf::cordic_vec2{-one, 0}));
  EXPECT_EQ(rot16.sincos(49152), (mf::cordic_vec2{0, -one}));
  EXPECT_EQ(rot16.rotate(1234, -567, 16384), (mf::cordic_vec2{567, 1234}));
  EXPECT_EQ(rot16.rotate(-32768, -32768, 32768), (mf::cordic_vec2{32768, 32768}));
}

TEST(CordicRotate, rotation_matches_the_rotation_matrix_and_preserves_length) {
  std::mt19937_64 gen(test_seed());
  std::uniform_int_distribution<std::int64_t> v(-32768, 32767);
  std::uniform_int_distribution<std::uint64_t> ang(0, 65535);
  for (int k = 0; k < 200000; ++k) {
    const std::int64_t x = v(gen), y = v(gen);
    const std::uint64_t a = ang(gen);
    const auto r = rot16.rotate(x, y, a);
    const double t = radians(a, 16), c = std::cos(t), s = std::sin(t);
    const double xd = static_cast<double>(x), yd = static_cast<double>(y);
    const double len = std::hypot(xd, yd);
    const double e = rot16.error_bound_lsb(len);
    ASSERT_LE(std::fabs(static_cast<double>(r.x) - (c * xd - s * yd)), e)
        << "x=" << x << " y=" << y << " angle=" << a;
    ASSERT_LE(std::fabs(static_cast<double>(r.y) - (s * xd + c * yd)), e)
        << "x=" << x << " y=" << y << " angle=" << a;
    // Length: each component within e, so the length within sqrt(2) e.
    ASSERT_LE(std::fabs(std::hypot(static_cast<double>(r.x), static_cast<double>(r.y)) - len),
              std::numbers::sqrt2 * e)
        << "x=" << x << " y=" << y << " angle=" << a;
  }
}

TEST(CordicRotate, rotating_back_returns_the_input_within_twice_the_bound) {
  auto cfg = mf::cordic_rotate_config::sized(17, 16);  // the rotated vector needs B + 1 bits
  const mf::cordic_rotate rot17{cfg};
  std::mt19937_64 gen(test_seed() + 1);
  std::uniform_int_distribution<std::int64_t> v(-32768, 32767);
  std::uniform_int_distribution<std::uint64_t> ang(0, 65535);
  for (int k = 0; k < 50000; ++k) {
    const std::int64_t x = v(gen), y = v(gen);
    const std::uint64_t a = ang(gen);
    const auto r = rot17.rotate(x, y, a);
    const auto back = rot17.rotate(r.x, r.y, mf::negate_angle(a, 16));
    const double len = std::hypot(static_cast<double>(x), static_cast<double>(y));
    const double e = 2 * rot17.error_bound_lsb(len + 1);
    ASSERT_LE(std::fabs(static_cast<double>(back.x - x)), e) << "x=" << x << " angle=" << a;
    ASSERT_LE(std::fabs(static_cast<double>(back.y - y)), e) << "y=" << y << " angle=" << a;
  }
}

TEST(CordicRotate, invalid_config_and_input_are_rejected_with_field_and_value) {
  auto cfg = mf::cordic_rotate_config::sized(16, 16);
  cfg.vector_bits = 40;
  try {
    mf::cordic_rotate r{cfg};
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("vector_bits = 40"), std::string::npos) << e.what();
  }
  try {
    (void)rot16.rotate(0, -32769, 0);
    FAIL() << "no exception";
  } catch (const std::out_of_range& e) {
    EXPECT_NE(std::string(e.what()).find("y = -32769"), std::string::npos) << e.what();
  }
}
