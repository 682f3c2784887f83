// Exhaustive verification of cordic_atan2 for 8, 10 and 12-bit inputs (every pair): error
// against the reference within the documented budget, the sizing targets met, batch == scalar,
// and exact odd symmetry in y; prints max and RMS error by magnitude octave. At 12 bits, the proof
// of the symmetry fold that the 16-bit sweep uses (exhaustive_cordic_atan2_16.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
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
  EXPECT_EQ(r.angle_mismatches, 0U) << "first at y=" << r.first_bad_y << " x=" << r.first_bad_x;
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

namespace {

/// The first-octant angle of (lo, hi), 0 <= lo <= hi <= 2^(N-1), from the unit's micro-steps
/// (hi = 2^(N-1) is no input, so the state is built as pre_rotate would).
std::uint64_t first_octant_angle(const mf::cordic_atan2& u, std::int64_t lo, std::int64_t hi) {
  const int g = u.config().xy_guard_bits;
  mf::cordic_atan2_state s{hi << g, lo << g, 0, false, false, false, lo == 0, lo == hi && lo != 0};
  for (int i = 0; i < u.config().iterations; ++i) s = u.iterate(s, i);
  return u.finish(s).angle;
}

}  // namespace

// The fold of cordic_sweep_folded (docs/cordic.md, "Folded sweep"), on every 12-bit pair: the
// datapath's angle is the first-octant angle of (min, max)(|x|, |y|) unfolded exactly, and the
// folded sweep's statistics equal the direct sweep's.
TEST(CordicFold, every_12_bit_angle_is_the_unfolded_first_octant_angle) {
  const mf::cordic_atan2 u{mf::cordic_atan2_config::sized(12, 12)};
  const int w = 12;
  const std::int64_t quarter = 1 << (w - 2), half = 1 << (w - 1), top = 1 << 11;
  std::uint64_t failures = 0;
  for (std::int64_t y = -top; y < top; ++y)
    for (std::int64_t x = -top; x < top; ++x) {
      const std::int64_t ax = x < 0 ? -x : x, ay = y < 0 ? -y : y;
      std::int64_t a =
          static_cast<std::int64_t>(first_octant_angle(u, std::min(ax, ay), std::max(ax, ay)));
      if (ay > ax) a = quarter - a;
      if (x < 0) a = half - a;
      if (y < 0) a = -a;
      failures += u(y, x).angle != mf::wrap_angle(a, w) ? 1U : 0U;
    }
  EXPECT_EQ(failures, 0U);
}

TEST(CordicFold, folded_sweep_equals_the_direct_sweep_on_every_12_bit_pair) {
  const mf::cordic_atan2 u{mf::cordic_atan2_config::sized(12, 12)};
  const auto direct = magfx::analysis::cordic_sweep_exhaustive(u, threads());
  const auto folded = magfx::analysis::cordic_sweep_folded(u, threads());
  EXPECT_EQ(folded.pairs, direct.pairs);
  EXPECT_EQ(folded.pairs, std::uint64_t{1} << 24);
  EXPECT_EQ(folded.batch_mismatches, 0U);
  EXPECT_EQ(folded.budget_violations, direct.budget_violations);
  ASSERT_EQ(folded.octaves.size(), direct.octaves.size());
  // The errors of one orbit are equal exactly; their double values differ by the reference's
  // rounding, reference_margin_lsb (docs/cordic.md).
  const double margin = 2 * magfx::analysis::reference_margin_lsb(12);
  for (std::size_t b = 0; b < direct.octaves.size(); ++b) {
    const auto &f = folded.octaves[b], &d = direct.octaves[b];
    EXPECT_EQ(f.count, d.count) << "octave " << b;
    EXPECT_NEAR(f.max_abs_lsb, d.max_abs_lsb, margin) << "octave " << b;
    EXPECT_NEAR(f.sum_sq_lsb, d.sum_sq_lsb, 1e-9 * (1 + d.sum_sq_lsb)) << "octave " << b;
    if (f.max_abs_lsb > 0) {  // the folded worst pair is a real input with the same error
      EXPECT_NEAR(std::fabs(magfx::analysis::atan2_error_lsb(u(f.worst_y, f.worst_x).angle, 12,
                                                             f.worst_y, f.worst_x)),
                  d.max_abs_lsb, margin)
          << "octave " << b;
    }
  }
  std::printf("folded %.3f s, direct %.3f s\n", folded.seconds, direct.seconds);
}
