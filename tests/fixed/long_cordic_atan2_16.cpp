// All 2^32 pairs of 16-bit inputs through the default 16-bit cordic_atan2 (label long): the
// issue's accuracy requirements, the error budget on every pair, batch == scalar on every pair.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <thread>

#include "magfx/analysis/cordic_accuracy.hpp"
#include "magfx/fixed/cordic_atan2.hpp"

namespace mf = magfx::fixed;

TEST(CordicAtan2Long, all_16_bit_pairs_meet_the_accuracy_requirements) {
  const mf::cordic_atan2 atan2{mf::cordic_atan2_config::sized(16, 16)};
  const unsigned threads = std::max(std::thread::hardware_concurrency(), 1U);
  std::uint64_t shown = 0;
  const auto r =
      magfx::analysis::cordic_sweep_exhaustive(atan2, threads, [&shown](std::uint64_t rows) {
        if (rows / 8192 == shown) return;
        shown = rows / 8192;
        std::printf("  %llu / 65536 rows\n", static_cast<unsigned long long>(rows));
        std::fflush(stdout);
      });
  std::printf("%llu pairs in %.1f s (%u threads)\n%s", static_cast<unsigned long long>(r.pairs),
              r.seconds, threads, magfx::analysis::format_octave_table(r, 16).c_str());
  EXPECT_EQ(r.pairs, std::uint64_t{1} << 32);
  EXPECT_EQ(r.batch_mismatches, 0U) << "first at y=" << r.first_bad_y << " x=" << r.first_bad_x;
  EXPECT_EQ(r.budget_violations, 0U) << "first at y=" << r.first_bad_y << " x=" << r.first_bad_x;
  // Issue 3: <= 0.6 LSB for |v| >= 2^14, faithful (< 1 LSB) for |v| >= 2^10.
  EXPECT_LE(r.max_error_from(14), 0.6);
  EXPECT_LT(r.max_error_from(10), 1.0);
}
