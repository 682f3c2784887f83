// Q-format matrix x vector / matrix x matrix: bit-exact against a cpp_int reference, both
// accumulation modes, narrow accumulators, corners (most negative values, saturation).
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <random>
#include <vector>

#include "fixed_test_support.hpp"
#include "magfx/fixed/matrix.hpp"
#include "support/seed.hpp"

namespace mf = magfx::fixed;
using mf::accumulation;
using mf::mac_config;
using mf::overflow;
using mf::qformat;
using mf::rounding;
using mf::test::big;

namespace {

// The documented formula, on big integers, one row at a time.
std::int64_t ref_dot(const std::vector<std::int64_t>& a, const std::vector<std::int64_t>& b,
                     const mac_config& c) {
  const int pfrac = c.a.frac + c.b.frac;
  big s = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    big p = big(a[k]) * big(b[k]);
    if (c.acc.round_products) {
      p = mf::test::ref_round_big(p, pfrac - c.acc.product.frac, c.acc.product.round);
      p = mf::test::ref_fit_big(p, c.acc.product.width, c.acc.product.is_signed, c.acc.product.ovf);
    }
    s += p;
    if (c.acc.acc_width > 0) s = mf::test::ref_fit_big(s, c.acc.acc_width, true, c.acc.acc_ovf);
  }
  const int sfrac = c.acc.round_products ? c.acc.product.frac : pfrac;
  const big r = mf::test::ref_round_big(s, sfrac - c.out.frac, c.out.round);
  return static_cast<std::int64_t>(
      mf::test::ref_fit_big(r, c.out.width, c.out.is_signed, c.out.ovf));
}

qformat random_format(std::mt19937_64& rng, int max_width) {
  return {static_cast<int>(2 + rng() % static_cast<unsigned>(max_width - 1)),
          static_cast<int>(rng() % 40) - 8, (rng() % 4U) != 0U, mf::all_roundings[rng() % 8],
          mf::all_overflows[rng() % 4]};
}

// A raw entry of format f: often a corner (min, max, min + 1, 0, -1), else uniform.
std::int64_t random_entry(std::mt19937_64& rng, const qformat& f) {
  const std::int64_t lo = f.min_raw();
  const std::int64_t hi = f.max_raw();
  switch (rng() % 8U) {
    case 0:
      return lo;
    case 1:
      return hi;
    case 2:
      return lo + 1;
    case 3:
      return f.is_signed ? -1 : 0;
    default:
      break;
  }
  const auto span = static_cast<std::uint64_t>(hi - lo) + 1U;
  return lo + static_cast<std::int64_t>(rng() % span);
}

accumulation random_accumulation(std::mt19937_64& rng, const qformat& a, const qformat& b) {
  accumulation acc;
  switch (rng() % 3U) {
    case 0:
      break;  // full precision
    case 1:
      acc.round_products = true;
      acc.product = random_format(rng, 63);
      acc.product.frac = a.frac + b.frac - static_cast<int>(rng() % 20);
      break;
    default:
      acc.acc_width = static_cast<int>(8 + rng() % 56);
      acc.acc_ovf = mf::all_overflows[rng() % 4];
      break;
  }
  return acc;
}

}  // namespace

TEST(Matrix, matvec_is_bit_exact_against_big_integer_reference_on_random_formats) {
  const std::uint64_t seed = magfx::test_support::test_seed(42, "matvec random");
  std::mt19937_64 rng(seed);
  int saturated = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    mac_config c{random_format(rng, 40), random_format(rng, 40), random_format(rng, 40)};
    c.acc = random_accumulation(rng, c.a, c.b);
    const int rows = static_cast<int>(1 + rng() % 5);
    const int cols = static_cast<int>(1 + rng() % 8);
    ASSERT_EQ(c.validate(cols), "");
    std::vector<std::int64_t> m(static_cast<std::size_t>(rows * cols));
    std::vector<std::int64_t> x(static_cast<std::size_t>(cols));
    std::vector<std::int64_t> y(static_cast<std::size_t>(rows));
    for (auto& v : m) v = random_entry(rng, c.a);
    for (auto& v : x) v = random_entry(rng, c.b);
    mf::matvec(m.data(), x.data(), y.data(), rows, cols, c);
    for (int i = 0; i < rows; ++i) {
      const auto first = m.begin() + std::ptrdiff_t{i} * cols;
      const std::vector<std::int64_t> row(first, first + cols);
      const std::int64_t want = ref_dot(row, x, c);
      ASSERT_EQ(y[static_cast<std::size_t>(i)], want)
          << "trial " << trial << " row " << i << " a " << c.a.name() << " b " << c.b.name()
          << " out " << c.out.name() << " round_products " << c.acc.round_products << " acc_width "
          << c.acc.acc_width;
      if (want == c.out.max_raw() || want == c.out.min_raw()) ++saturated;
    }
  }
  EXPECT_GT(saturated, 100);  // the corners really reach the output limits
}

TEST(Matrix, matmul_is_bit_exact_against_big_integer_reference) {
  const std::uint64_t seed = magfx::test_support::test_seed(43, "matmul random");
  std::mt19937_64 rng(seed);
  for (int trial = 0; trial < 500; ++trial) {
    mac_config c{random_format(rng, 32), random_format(rng, 32), random_format(rng, 48)};
    c.acc = random_accumulation(rng, c.a, c.b);
    const int n = static_cast<int>(1 + rng() % 4);
    const int k = static_cast<int>(1 + rng() % 6);
    const int m = static_cast<int>(1 + rng() % 4);
    std::vector<std::int64_t> a(static_cast<std::size_t>(n * k));
    std::vector<std::int64_t> b(static_cast<std::size_t>(k * m));
    std::vector<std::int64_t> out(static_cast<std::size_t>(n * m));
    for (auto& v : a) v = random_entry(rng, c.a);
    for (auto& v : b) v = random_entry(rng, c.b);
    mf::matmul(a.data(), b.data(), out.data(), n, k, m, c);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < m; ++j) {
        std::vector<std::int64_t> row;
        std::vector<std::int64_t> col;
        for (int t = 0; t < k; ++t) {
          row.push_back(a[static_cast<std::size_t>(i) * static_cast<std::size_t>(k) +
                          static_cast<std::size_t>(t)]);
          col.push_back(b[static_cast<std::size_t>(t) * static_cast<std::size_t>(m) +
                          static_cast<std::size_t>(j)]);
        }
        ASSERT_EQ(out[static_cast<std::size_t>(i * m + j)], ref_dot(row, col, c))
            << "trial " << trial << " (" << i << ", " << j << ")";
      }
    }
  }
}

TEST(Matrix, full_precision_sum_of_most_negative_values_is_exact_before_output_rounding) {
  // 3 x (-2^15)(-2^15) = 3 * 2^30 needs 33 bits: product width 32 + ceil(log2 3) = 34.
  const qformat q16{16, 15, true, rounding::half_to_even, overflow::saturate};
  const qformat wide{40, 30, true, rounding::half_to_even, overflow::saturate};
  const mac_config c{q16, q16, wide};
  EXPECT_EQ(c.full_acc_width(3), 34);
  const std::array<std::int64_t, 9> m{-32768, -32768, -32768, 0, 0, 0, 0, 0, 0};
  const std::array<std::int64_t, 3> x{-32768, -32768, -32768};
  const auto y = mf::matvec<3, 3>(m, x, c);
  EXPECT_EQ(y[0], std::int64_t{3} << 30);  // 3.0 in Q10.30, exact
  // The same into Q1.15 saturates to the maximum.
  const mac_config s{q16, q16, q16};
  mf::overflow_site site("y");
  EXPECT_EQ((mf::matvec<3, 3>(m, x, s, &site))[0], 32767);
  EXPECT_EQ(site.saturations, 1U);
  EXPECT_EQ(site.excess_bits(), 2);  // 3.0 needs Q3.15
}

TEST(Matrix, rounded_products_differ_from_full_precision_by_at_most_n_half_lsb) {
  // Rounding each of N products to the output LSB before summing adds up to N/2 LSB of error
  // (nearest modes); full precision has one rounding, at most 1/2 LSB.
  const std::uint64_t seed = magfx::test_support::test_seed(44, "rounded products bound");
  std::mt19937_64 rng(seed);
  const qformat q{16, 14, true, rounding::half_to_even, overflow::saturate};
  const qformat out{24, 14, true, rounding::half_to_even, overflow::saturate};
  const mac_config full{q, q, out};
  const mac_config rp{
      q, q, out,
      accumulation::rounded_products({32, 14, true, rounding::half_to_even, overflow::saturate})};
  int differ = 0;
  for (int t = 0; t < 20000; ++t) {
    std::array<std::int64_t, 9> m{};
    std::array<std::int64_t, 3> x{};
    for (auto& v : m) v = random_entry(rng, q);
    for (auto& v : x) v = random_entry(rng, q);
    const auto a = mf::matvec<3, 3>(m, x, full);
    const auto b = mf::matvec<3, 3>(m, x, rp);
    for (std::size_t i = 0; i < 3; ++i) {
      // |error| of rp <= 3/2 LSB, of full <= 1/2 LSB, so they differ by at most 2.
      ASSERT_LE(std::abs(a[i] - b[i]), 2) << "row " << i;
      differ += a[i] != b[i] ? 1 : 0;
    }
  }
  EXPECT_GT(differ, 0);  // the cheaper datapath really is different
}

TEST(Matrix, narrow_wrapping_accumulator_equals_wrapping_the_exact_sum) {
  // Wrap is modular, so wrapping at every addition equals wrapping once at the end.
  const std::uint64_t seed = magfx::test_support::test_seed(45, "wrap accumulator");
  std::mt19937_64 rng(seed);
  const qformat q{16, 15, true, rounding::trunc_to_neg_inf, overflow::wrap};
  const qformat out{20, 30, true, rounding::trunc_to_neg_inf, overflow::wrap};
  mac_config narrow{q, q, out};
  narrow.acc.acc_width = 20;
  for (int t = 0; t < 5000; ++t) {
    std::array<std::int64_t, 9> m{};
    std::array<std::int64_t, 3> x{};
    for (auto& v : m) v = random_entry(rng, q);
    for (auto& v : x) v = random_entry(rng, q);
    const auto y = mf::matvec<3, 3>(m, x, narrow);
    for (std::size_t i = 0; i < 3; ++i) {
      mf::i128 s = 0;
      for (std::size_t k = 0; k < 3; ++k) s += mf::i128{m[i * 3 + k]} * x[k];
      ASSERT_EQ(y[i], mf::fit_to_width(s, 20, true, overflow::wrap));
    }
  }
}

TEST(Matrix, typed_wrapper_equals_runtime_kernel) {
  using T = mf::sq<2, 14>;
  using O = mf::sq<4, 12, rounding::half_to_even, overflow::saturate>;
  const std::uint64_t seed = magfx::test_support::test_seed(46, "typed matvec");
  std::mt19937_64 rng(seed);
  const mac_config c{T::format, T::format, O::format};
  for (int t = 0; t < 2000; ++t) {
    std::array<std::array<T, 3>, 3> m{};
    std::array<T, 3> x{};
    std::array<std::int64_t, 9> mr{};
    std::array<std::int64_t, 3> xr{};
    for (std::size_t i = 0; i < 9; ++i) {
      mr[i] = random_entry(rng, T::format);
      m[i / 3][i % 3] = T::from_raw(mr[i]);
    }
    for (std::size_t i = 0; i < 3; ++i) {
      xr[i] = random_entry(rng, T::format);
      x[i] = T::from_raw(xr[i]);
    }
    const auto y = mf::matvec<O>(m, x);
    const auto yr = mf::matvec<3, 3>(mr, xr, c);
    const auto mm = mf::matmul<O>(m, m);
    std::array<std::int64_t, 9> mmr{};
    mf::matmul(mr.data(), mr.data(), mmr.data(), 3, 3, 3, c);
    for (std::size_t i = 0; i < 3; ++i) {
      ASSERT_EQ(y[i].raw(), yr[i]);
      for (std::size_t j = 0; j < 3; ++j) ASSERT_EQ(mm[i][j].raw(), mmr[i * 3 + j]);
    }
  }
}

TEST(Matrix, validate_reports_bad_lengths_and_accumulators) {
  const qformat q{16, 15, true};
  mac_config c{q, q, q};
  EXPECT_EQ(c.validate(3), "");
  EXPECT_NE(c.validate(0).find("length 0"), std::string::npos);
  c.acc.acc_width = 70;
  EXPECT_NE(c.validate(3).find("acc_width 70"), std::string::npos);
  c.acc.acc_width = 0;
  c.out.width = 0;
  EXPECT_NE(c.validate(3).find("out: width 0"), std::string::npos);
  const qformat w{63, 0, true};
  const mac_config big_c{w, w, w};
  EXPECT_NE(big_c.validate(4).find("128"), std::string::npos);  // 126 + 2 bits
}
