// The bit-exact pipeline against the reference over the simulated envelope (default-suite size):
// within the analytic budget, reproducible bit for bit across runs, thread counts and shards,
// no overflow in range, saturation out of range.
#include <gtest/gtest.h>

#include <boost/json.hpp>
#include <cmath>

#include "cross_check_support.hpp"
#include "magfx/analysis/cross_check_json.hpp"
#include "magfx/analysis/quantise.hpp"
#include "magfx/fixed/heading_pipeline.hpp"
#include "support/seed.hpp"

namespace {

using namespace magfx;
using namespace magfx::analysis;

TEST(CrossCheck, default16_datapath_error_is_within_budget_and_two_lsb) {
  test::check_spec_against_budget("default-16", 200000);
}

TEST(CrossCheck, low_power12_datapath_error_is_within_budget) {
  test::check_spec_against_budget("low-power-12", 50000);
}

TEST(CrossCheck, precise24_datapath_error_is_within_budget) {
  test::check_spec_against_budget("precise-24", 50000);
}

TEST(CrossCheck, accel16_datapath_error_is_within_budget) {
  // Attitude from the accelerometer: the budget carries the attitude CORDIC term (pitch, roll and
  // the rounded magnitude); without it the bound (1.83 LSB) fell below the errors seen (1.98).
  test::check_spec_against_budget("accel-16", 100000);
}

TEST(CrossCheck, rounded16_datapath_error_is_within_budget) {
  test::check_spec_against_budget("rounded-16", 50000);
}

cross_check_result small_run(int threads, int shard = 0, int shards = 1) {
  const auto spec = load_spec("default-16");
  cross_check_options o;
  o.samples = 9000;
  o.chunk_size = 1000;
  o.seed = magfx::test_support::test_seed(7);
  o.threads = threads;
  o.shard_index = shard;
  o.shard_count = shards;
  return run_cross_check(spec, default_envelope(spec), o);
}

TEST(CrossCheck, raw_outputs_are_identical_across_runs_and_thread_counts) {
  const cross_check_result a = small_run(1), b = small_run(2), c = small_run(2), d = small_run(3);
  EXPECT_NE(a.output_hash, 0U);
  EXPECT_EQ(a.output_hash, b.output_hash);
  EXPECT_EQ(b.output_hash, c.output_hash);
  EXPECT_EQ(a.output_hash, d.output_hash);
  EXPECT_TRUE(a == b && b == c && a == d) << "statistics differ between thread counts";
}

TEST(CrossCheck, shards_merge_through_json_to_the_unsharded_result) {
  const cross_check_result whole = small_run(2);
  cross_check_result merged;
  for (int i = 0; i < 3; ++i) {
    const cross_check_result part = small_run(1, i, 3);
    EXPECT_LT(part.evaluated, whole.evaluated);
    // Round trip through the file format, as `magfx budget --merge` reads it.
    const cross_check_result back =
        result_from_json(boost::json::parse(boost::json::serialize(to_json(part))), "shard");
    ASSERT_TRUE(back == part) << "JSON is not lossless";
    if (i == 0)
      merged = back;
    else
      merge(merged, back);
  }
  merged.shard_count = 1;  // the unsharded run calls itself shard 0/1
  merged.shards = {0};
  EXPECT_TRUE(merged == whole);
  EXPECT_EQ(boost::json::serialize(to_json(merged)), boost::json::serialize(to_json(whole)));
}

TEST(CrossCheck, merging_a_shard_twice_is_refused) {
  cross_check_result a = small_run(1, 0, 2);
  const cross_check_result b = small_run(1, 0, 2);
  EXPECT_THROW(merge(a, b), std::invalid_argument);
}

TEST(CrossCheck, out_of_range_field_saturates_calibrated_as_documented) {
  // A calibrated format of 16 integer bits and a matrix gain of 1.9: a full-scale reading gives
  // |M1| = 1.9 * 32767 > 2^15, outside the format; saturate mode clamps it to the format's max
  // and the telemetry counts it.
  auto spec = load_spec("default-16");
  spec.calibrated.width = 16 + spec.calibrated.frac;
  reference_constants rc;
  rc.calibration[0].matrix = ref::mat3::Identity() * 1.9;
  fixed::heading_pipeline p(spec, quantise(spec, rc));
  fixed::overflow_telemetry t;
  p.attach_telemetry(&t);
  fixed::pipeline_input in;
  in.mag[0] = {32767, -32768, 100};
  const fixed::pipeline_stages st = p.run(in);
  EXPECT_EQ(st.calibrated[0], spec.calibrated.max_raw());
  EXPECT_EQ(st.calibrated[1], spec.calibrated.min_raw());
  ASSERT_NE(t.find("calibrated"), nullptr);
  EXPECT_EQ(t.find("calibrated")->saturations, 2U);
  // In range, the same pipeline records no event.
  t.reset();
  in.mag[0] = {10000, -10000, 100};
  (void)p.run(in);
  EXPECT_EQ(t.find("calibrated")->saturations, 0U);
  EXPECT_FALSE(t.any_overflow());
}

TEST(CrossCheck, dual_sensor_default16_is_within_budget) {
  // Two independently drawn sensors averaged (the paper's dual mode): the single-sensor budget
  // holds term by term for the mean, and must still be approached (4x).
  auto spec = load_spec("default-16");
  spec.sensors = 2;
  test::check_spec_against_budget(spec, 50000);
}

}  // namespace
