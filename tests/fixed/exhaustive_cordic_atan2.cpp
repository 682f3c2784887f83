// Exhaustive verification of cordic_atan2 for 8, 10 and 12-bit inputs (every pair): error
// against the reference within the documented budget, the sizing targets met, batch == scalar,
// and exact odd symmetry in y; prints max and RMS error by magnitude octave.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <thread>
#include <vector>

#include "magfx/analysis/cordic_accuracy.hpp"
#include "magfx/fixed/binary_angle.hpp"
#include "magfx/fixed/cordic_atan2.hpp"

namespace mf = magfx::fixed;

namespace {

unsigned threads() {
  return std::clamp(std::thread::hardware_concurrency(), 1U, 2U);
}

class CordicExhaustive : public ::testing::TestWithParam<int> {};

}  // namespace

TEST_P(CordicExhaustive, every_pair_is_within_budget_and_meets_the_sizing_targets) {
  const int n = GetParam();
  const mf::cordic_atan2 atan2{mf::cordic_atan2_config::sized(n, n)};
  const auto& c = atan2.config();
  const auto r = magfx::analysis::cordic_sweep_exhaustive(atan2, threads());
  std::printf("input_bits=%d angle_bits=%d iterations=%d G=%d Ga=%d: %llu pairs in %.2f s\n%s", n,
              c.angle_bits, c.iterations, c.xy_guard_bits, c.angle_guard_bits,
              static_cast<unsigned long long>(r.pairs), r.seconds,
              magfx::analysis::format_octave_table(r, c.angle_bits).c_str());
  EXPECT_EQ(r.pairs, std::uint64_t{1} << (2 * n));
  EXPECT_EQ(r.batch_mismatches, 0U) << "first at y=" << r.first_bad_y << " x=" << r.first_bad_x;
  EXPECT_EQ(r.budget_violations, 0U) << "first at y=" << r.first_bad_y << " x=" << r.first_bad_x;
  // The default sizing targets (cordic_sizing.hpp): <= 0.6 LSB from 2^(N-2), <= 0.95 from 2^(N-6).
  EXPECT_LE(r.max_error_from(n - 2), 0.6);
  EXPECT_LE(r.max_error_from(n - 6), 0.95);
}

TEST_P(CordicExhaustive, atan2_is_odd_in_y_on_every_pair) {
  const int n = GetParam();
  const mf::cordic_atan2 atan2{mf::cordic_atan2_config::sized(n, n)};
  const int w = atan2.config().angle_bits;
  const std::int32_t lo = -(1 << (n - 1)), hi = -lo - 1;
  const auto len = static_cast<std::size_t>(1) << n;
  std::vector<std::int32_t> x(len), yp(len), ym(len);
  std::vector<std::uint32_t> ap(len), am(len);
  for (std::size_t k = 0; k < len; ++k) x[k] = lo + static_cast<std::int32_t>(k);
  std::uint64_t failures = 0;
  for (std::int32_t y = 0; y <= hi; ++y) {  // -y for y = lo is not representable
    std::fill(yp.begin(), yp.end(), y);
    std::fill(ym.begin(), ym.end(), -y);
    atan2.batch(yp, x, ap);
    atan2.batch(ym, x, am);
    for (std::size_t k = 0; k < len; ++k)
      failures += (am[k] != mf::negate_angle(ap[k], w)) ? 1U : 0U;
  }
  EXPECT_EQ(failures, 0U);
}

INSTANTIATE_TEST_SUITE_P(InputBits, CordicExhaustive, ::testing::Values(8, 10, 12));
