// All 2^32 pairs of 16-bit inputs through the default 16-bit cordic_atan2, folded by the eight
// symmetries of the square (cordic_sweep_folded; the fold is proven on every 12-bit pair in
// exhaustive_cordic_atan2.cpp): the accuracy requirements and the error budget on every
// pair, batch == scalar and angle() == scalar on every representative (both fold and unfold as
// operator() does, so equal representatives mean equal orbits). The debug (ASan) preset leaves it
// out by name (CordicAtan2Exhaustive16) and checks the 8..12-bit sweeps instead.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <thread>

#include "magfx/analysis/cordic_accuracy.hpp"
#include "magfx/fixed/cordic_atan2.hpp"

namespace mf = magfx::fixed;

TEST(CordicAtan2Exhaustive16, all_16_bit_pairs_meet_the_accuracy_requirements) {
  const mf::cordic_atan2 atan2{mf::cordic_atan2_config::sized(16, 16)};
  const unsigned threads = std::max(std::thread::hardware_concurrency(), 1U);
  const auto r = magfx::analysis::cordic_sweep_folded(atan2, threads);
  std::printf("%llu pairs (folded) in %.1f s (%u threads, %s lanes)\n%s",
              static_cast<unsigned long long>(r.pairs), r.seconds, threads,
              mf::simd_path_name(mf::active_simd_path()),
              magfx::analysis::format_octave_table(r, 16).c_str());
  EXPECT_EQ(r.pairs, std::uint64_t{1} << 32);
  EXPECT_EQ(r.batch_mismatches, 0U) << "first at y=" << r.first_bad_y << " x=" << r.first_bad_x;
  EXPECT_EQ(r.angle_mismatches, 0U) << "first at y=" << r.first_bad_y << " x=" << r.first_bad_x;
  EXPECT_EQ(r.budget_violations, 0U) << "first at y=" << r.first_bad_y << " x=" << r.first_bad_x;
  // Issue 3: <= 0.6 LSB for |v| >= 2^14, faithful (< 1 LSB) for |v| >= 2^10.
  EXPECT_LE(r.max_error_from(14), 0.6);
  EXPECT_LT(r.max_error_from(10), 1.0);
}
