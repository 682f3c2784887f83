// Every SIMD path this CPU supports (simd_path.hpp) against the scalar functions and against each
// other, with == on every output: cordic_atan2::batch, cordic_rotate::sincos_batch and
// heading_pipeline::run_batch (every stage field) on the shipped specs. Also MAGFX_SIMD's parser.
#include <gtest/gtest.h>

#include <stdexcept>

#include "magfx/fixed/simd_path.hpp"
#include "simd_path_outputs.hpp"

namespace {

using magfx::fixed::simd_path;
namespace ft = magfx::fixed::test;

/// EXPECT every kernel's outputs of `got` equal to `want`, naming the first difference.
void expect_same(const ft::lanes_outputs& got, const ft::lanes_outputs& want, const char* what) {
  std::size_t first = 0;
  EXPECT_EQ(ft::count_differences(got.atan2, want.atan2, first), 0U)
      << what << ": cordic_atan2::batch, first at " << first;
  EXPECT_EQ(ft::count_differences(got.sincos, want.sincos, first), 0U)
      << what << ": sincos_batch, first at " << first;
  EXPECT_EQ(ft::count_differences(got.pipeline, want.pipeline, first), 0U)
      << what << ": run_batch, first at " << first;
}

TEST(SimdPaths, every_supported_path_equals_the_scalar_functions_and_every_other_path) {
  const ft::lanes_outputs scalar = ft::compute_lanes_outputs(simd_path::sse2, true);
  ASSERT_FALSE(scalar.pipeline.empty());
  const ft::lanes_outputs baseline = ft::compute_lanes_outputs(simd_path::sse2);
  expect_same(baseline, scalar, "sse2 vs scalar");
  int paths = 0;
  for (const simd_path p : magfx::fixed::all_simd_paths) {
    if (!magfx::fixed::simd_path_supported(p)) continue;
    ++paths;
    const ft::lanes_outputs out = ft::compute_lanes_outputs(p);
    expect_same(out, scalar, magfx::fixed::simd_path_name(p));
    EXPECT_TRUE(out == baseline) << magfx::fixed::simd_path_name(p) << " vs sse2";
  }
  std::printf("compared %d paths (widest %s)\n", paths,
              magfx::fixed::simd_path_name(magfx::fixed::widest_simd_path()));
  EXPECT_GE(paths, 1);
}

TEST(SimdPaths, magfx_simd_names_parse_and_bad_values_are_rejected) {
  for (const simd_path p : magfx::fixed::all_simd_paths) {
    if (magfx::fixed::simd_path_supported(p)) {
      EXPECT_EQ(magfx::fixed::parse_simd_path(magfx::fixed::simd_path_name(p)), p);
    }
  }
  try {
    (void)magfx::fixed::parse_simd_path("avx9");
    FAIL() << "avx9 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("MAGFX_SIMD = avx9"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)magfx::fixed::parse_simd_path("SSE2"), std::invalid_argument);
  EXPECT_TRUE(magfx::fixed::simd_path_supported(simd_path::sse2));
}

TEST(SimdPaths, set_simd_path_switches_the_active_path) {
  const simd_path before = magfx::fixed::active_simd_path();
  for (const simd_path p : magfx::fixed::all_simd_paths) {
    if (!magfx::fixed::simd_path_supported(p)) {
      EXPECT_THROW(magfx::fixed::set_simd_path(p), std::invalid_argument);
      continue;
    }
    magfx::fixed::set_simd_path(p);
    EXPECT_EQ(magfx::fixed::active_simd_path(), p);
  }
  magfx::fixed::set_simd_path(before);
}

}  // namespace
