// Every SIMD path this CPU supports (simd_path.hpp) against the scalar functions and against each
// other, with == on every output: cordic_atan2::batch, cordic_rotate::sincos_batch and
// heading_pipeline::run_batch (every stage field) on the shipped specs. Also MAGFX_SIMD's parser.
#include <gtest/gtest.h>

#include <cstdio>
#include <stdexcept>

#include "magfx/fixed/elaborated_spec.hpp"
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

// The comparison above covers run_batch's int64 stage forms only if the compared specs take them
// and clip in them: every int64 stage runs on some spec, and the status bits it computes
// (calibrated, trig, level clipped) are set on some samples of a spec that runs it.
TEST(SimdPaths, the_compared_specs_run_every_int64_stage_with_clipping) {
  const ft::lanes_inputs& in = ft::shared_lanes_inputs();
  const ft::lanes_outputs scalar = ft::compute_lanes_outputs(simd_path::sse2, true);
  std::size_t calibrate = 0, tilt = 0, correct = 0, cal_clips = 0, trig_clips = 0, level_clips = 0;
  for (std::size_t i = 0; i < in.specs.size(); ++i) {
    const magfx::fixed::int64_plan& plan = magfx::fixed::elaborated_spec(in.specs[i]).plan;
    const bool eq5 = in.specs[i].tilt == magfx::fixed::tilt_form::eq5_sincos;
    calibrate += plan.calibrate ? 1U : 0U;
    tilt += plan.tilt && eq5 ? 1U : 0U;
    correct += plan.correct && in.specs[i].deviation ? 1U : 0U;
    // Spec i's outputs: two runs (without and with memoised sin/cos) of in.count samples each.
    for (std::size_t k = 2 * i * in.count; k < 2 * (i + 1) * in.count; ++k) {
      const unsigned st = scalar.pipeline[k].status;
      cal_clips += plan.calibrate && (st & 1U) != 0 ? 1U : 0U;
      trig_clips += plan.tilt && eq5 && (st & 2U) != 0 ? 1U : 0U;
      level_clips += plan.tilt && eq5 && (st & 4U) != 0 ? 1U : 0U;
    }
  }
  std::printf(
      "int64 stages: calibrate on %zu, tilt on %zu, correct on %zu specs; clipped samples "
      "in them: %zu calibrated, %zu trig, %zu level\n",
      calibrate, tilt, correct, cal_clips, trig_clips, level_clips);
  EXPECT_GT(calibrate, 0U);
  EXPECT_GT(tilt, 0U);
  EXPECT_GT(correct, 0U);
  EXPECT_GT(cal_clips, 0U);
  EXPECT_GT(trig_clips, 0U);
  EXPECT_GT(level_clips, 0U);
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
