// Properties of the static qfixed type: result-width rules, exact arithmetic, conversions,
// printing.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <sstream>
#include <type_traits>

#include "fixed_test_support.hpp"
#include "magfx/fixed/qfixed.hpp"
#include "support/seed.hpp"

namespace mf = magfx::fixed;
using mf::overflow;
using mf::qfixed;
using mf::rounding;
using mf::sq;
using mf::uq;

// Result types follow the documented ac_fixed rules (checked on type, at compile time).
static_assert(std::is_same_v<mf::sum_t<sq<4, 4>, sq<2, 6>>, qfixed<11, 5, true>>);
static_assert(std::is_same_v<mf::sum_t<uq<4, 4>, uq<2, 6>>, qfixed<11, 5, false>>);
static_assert(std::is_same_v<mf::sum_t<uq<4, 4>, sq<4, 4>>, qfixed<10, 6, true>>);
static_assert(std::is_same_v<mf::difference_t<uq<4, 4>, uq<4, 4>>, qfixed<9, 5, true>>);
static_assert(std::is_same_v<mf::product_t<sq<4, 4>, uq<2, 6>>, qfixed<16, 6, true>>);
static_assert(std::is_same_v<mf::negate_t<uq<4, 4>>, qfixed<9, 5, true>>);
// Lossless conversions are implicit, lossy ones explicit only.
static_assert(std::is_convertible_v<sq<4, 4>, sq<5, 6>>);
static_assert(std::is_convertible_v<uq<4, 4>, sq<5, 4>>);
static_assert(!std::is_convertible_v<uq<4, 4>, sq<4, 4>>);
static_assert(!std::is_convertible_v<sq<4, 4>, sq<4, 3>>);
static_assert(!std::is_convertible_v<sq<4, 4>, uq<8, 8>>);
static_assert(std::is_constructible_v<sq<4, 3>, sq<4, 4>>);
static_assert(!std::is_convertible_v<double, sq<4, 4>>);
// Values at compile time.
static_assert((sq<4, 4>::from_raw(-24) + sq<4, 4>::from_raw(8)).raw() == -16);
static_assert((sq<4, 4>::from_raw(-128) * sq<4, 4>::from_raw(-128)).raw() == 16384);
static_assert((-sq<4, 4>::from_raw(-128)).raw() == 128);

namespace {

// Every value of two small types: sums, differences and products equal exact rational arithmetic
// done on integers scaled to the common fraction.
template <class A, class B>
void check_all_pairs() {
  for (std::int64_t ra = A::format.min_raw(); ra <= A::format.max_raw(); ++ra) {
    for (std::int64_t rb = B::format.min_raw(); rb <= B::format.max_raw(); ++rb) {
      const A a = A::from_raw(ra);
      const B b = B::from_raw(rb);
      constexpr int f = std::max(A::frac_bits, B::frac_bits);
      const std::int64_t xa = ra * (std::int64_t{1} << (f - A::frac_bits));
      const std::int64_t xb = rb * (std::int64_t{1} << (f - B::frac_bits));
      ASSERT_EQ((a + b).raw(), xa + xb);
      ASSERT_EQ((a - b).raw(), xa - xb);
      ASSERT_EQ((a * b).raw(), ra * rb);
      ASSERT_EQ(a < b, xa < xb);
      ASSERT_EQ(a == b, xa == xb);
    }
  }
}

}  // namespace

TEST(QFixed, arithmetic_is_exact_for_every_pair_of_small_values) {
  check_all_pairs<sq<3, 3>, sq<2, 4>>();
  check_all_pairs<uq<3, 3>, sq<4, 1>>();
  check_all_pairs<uq<2, 4>, uq<5, 1>>();
}

TEST(QFixed, negation_of_most_negative_value_is_representable) {
  const auto m = sq<4, 4>::min();
  EXPECT_EQ((-m).raw(), 128);
  EXPECT_EQ((-m).to_double(), 8.0);
}

TEST(QFixed, construction_from_double_uses_the_type_rounding) {
  using E = sq<4, 0, rounding::half_to_even, overflow::saturate>;
  using A = sq<4, 0, rounding::half_away_from_zero, overflow::saturate>;
  using T = sq<4, 0>;  // trunc_to_neg_inf, wrap
  EXPECT_EQ(E(2.5).raw(), 2);
  EXPECT_EQ(E(-2.5).raw(), -2);
  EXPECT_EQ(A(-2.5).raw(), -3);
  EXPECT_EQ(T(-2.5).raw(), -3);
  EXPECT_EQ(T(2.5).raw(), 2);
  EXPECT_EQ(E(100.0).raw(), 7);  // saturate
  EXPECT_EQ(T(9.0).raw(), -7);   // wrap: 9 - 16
}

TEST(QFixed, widening_conversion_preserves_value) {
  const std::uint64_t seed = magfx::test_support::test_seed(5, "qfixed widening");
  std::mt19937_64 rng(seed);
  for (int i = 0; i < 1000; ++i) {
    const auto a = sq<6, 10>::from_raw(static_cast<std::int64_t>(rng() % 65536) - 32768);
    const sq<20, 20> w = a;
    EXPECT_EQ(w, a);
    EXPECT_EQ(w.to_double(), a.to_double());
  }
}

TEST(QFixed, requantize_rounds_and_saturates_like_the_runtime_layer) {
  using To = sq<3, 2, rounding::half_to_even, overflow::saturate_symmetric>;
  for (std::int64_t r = -512; r < 512; ++r) {
    const auto x = sq<4, 6>::from_raw(r);
    const To y = mf::requantize<To>(x);
    EXPECT_EQ(y.raw(), mf::requantize(mf::i128{r}, 6, To::format)) << x;
    EXPECT_EQ(To(x), y);      // explicit construction is the same conversion
    EXPECT_GE(y.raw(), -15);  // symmetric: the 5-bit minimum -16 is never produced
  }
  EXPECT_EQ(mf::requantize<To>(sq<4, 6>::min()).raw(), -15);
}

TEST(QFixed, from_raw_applies_the_type_overflow_mode) {
  EXPECT_EQ((sq<4, 4>::from_raw(200)).raw(), -56);
  EXPECT_EQ((sq<4, 4, rounding::trunc_to_neg_inf, overflow::saturate>::from_raw(200)).raw(), 127);
}

TEST(QFixed, printing_shows_value_raw_hex_and_q_format) {
  std::ostringstream os;
  os << sq<4, 4>(-1.5);
  EXPECT_EQ(os.str(), "-1.5 (0xE8, Q4.4)");
  EXPECT_EQ(mf::to_string(sq<6, 2>(-1.5)), "-1.5 (0xFA, Q6.2)");
  EXPECT_EQ(mf::to_string(uq<2, 6>(0.75)), "0.75 (0x30, UQ2.6)");
}

TEST(QFixed, comparison_orders_values_across_formats) {
  using A = sq<4, 4>;
  using U = uq<2, 6>;
  EXPECT_LT(A(-1.5), U(0.0));
  EXPECT_EQ(A(0.5), U(0.5));
  EXPECT_NE(A(0.5), U(0.515625));
  EXPECT_GT((uq<8, 0>(255.0)), (sq<2, 14>(1.5)));
}
