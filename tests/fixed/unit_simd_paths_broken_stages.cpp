// The path comparison of unit_simd_paths.cpp also catches a broken stage lane loop of run_batch
// (calibrate, tilt products, level sums: heading_pipeline_batch.hpp), not only a broken CORDIC
// kernel: this executable is compiled with MAGFX_TEST_BREAK_STAGE_LANES, which puts every
// requantisation of the sse2 lane loops one LSB off, and the comparison must then report pipeline
// differences on sse2 only, with the CORDIC kernels still equal everywhere.
#define MAGFX_TEST_BREAK_STAGE_LANES sse2
#include <gtest/gtest.h>

#include "simd_path_outputs.hpp"

namespace {

using magfx::fixed::simd_path;
namespace ft = magfx::fixed::test;

TEST(SimdPathsBrokenStages, the_comparison_reports_the_broken_stage_lanes_only) {
  const ft::lanes_outputs scalar = ft::compute_lanes_outputs(simd_path::sse2, true);
  for (const simd_path p : magfx::fixed::all_simd_paths) {
    if (!magfx::fixed::simd_path_supported(p)) continue;
    const ft::lanes_outputs out = ft::compute_lanes_outputs(p);
    std::size_t first = 0;
    EXPECT_EQ(ft::count_differences(out.atan2, scalar.atan2, first), 0U);
    EXPECT_EQ(ft::count_differences(out.sincos, scalar.sincos, first), 0U);
    const std::size_t pipeline = ft::count_differences(out.pipeline, scalar.pipeline, first);
    std::printf("%s: %zu of %zu pipeline outputs differ\n", magfx::fixed::simd_path_name(p),
                pipeline, scalar.pipeline.size());
    if (p == simd_path::sse2)
      EXPECT_GT(pipeline, scalar.pipeline.size() / 4);
    else
      EXPECT_EQ(pipeline, 0U) << magfx::fixed::simd_path_name(p);
  }
}

}  // namespace
