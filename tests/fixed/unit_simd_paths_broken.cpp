// The path comparison of unit_simd_paths.cpp catches a broken path: this executable is compiled
// with MAGFX_TEST_BREAK_SIMD_PATH, which makes the sse2 lanes (every CPU has them) perturb the
// angle and x registers after the micro-rotations (cordic_lanes.hpp), and the same comparison
// must then report differences on sse2 and none on the other paths.
#define MAGFX_TEST_BREAK_SIMD_PATH sse2
#include <gtest/gtest.h>

#include "simd_path_outputs.hpp"

namespace {

using magfx::fixed::simd_path;
namespace ft = magfx::fixed::test;

TEST(SimdPathsBroken, the_comparison_reports_the_broken_path_only) {
  // Without the shared sin/cos tables: one built on the broken path would be reused by the others.
  const ft::lanes_outputs scalar = ft::compute_lanes_outputs(simd_path::sse2, true, false);
  for (const simd_path p : magfx::fixed::all_simd_paths) {
    if (!magfx::fixed::simd_path_supported(p)) continue;
    const ft::lanes_outputs out = ft::compute_lanes_outputs(p, false, false);
    std::size_t first = 0;
    const std::size_t atan2 = ft::count_differences(out.atan2, scalar.atan2, first);
    const std::size_t sincos = ft::count_differences(out.sincos, scalar.sincos, first);
    const std::size_t pipeline = ft::count_differences(out.pipeline, scalar.pipeline, first);
    std::printf("%s: %zu atan2, %zu sin/cos, %zu pipeline outputs differ\n",
                magfx::fixed::simd_path_name(p), atan2, sincos, pipeline);
    if (p == simd_path::sse2) {
      EXPECT_GT(atan2, 0U);
      EXPECT_GT(sincos, 0U);
      EXPECT_GT(pipeline, 0U);
      EXPECT_FALSE(out == scalar);
    } else {
      EXPECT_TRUE(out == scalar) << magfx::fixed::simd_path_name(p);
    }
  }
}

}  // namespace
