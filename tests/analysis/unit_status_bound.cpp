// The budget's envelope is "status bit 4 clear" (docs/error-budget.md): over random noisy
// samples with strong soft iron, concentrated at the weakest field, every sample whose bit 4 is
// clear stays within the stated datapath and end-to-end bounds, while some samples do set bit 4
// (so the check has something to exclude), and no other status bit is set in the envelope.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "magfx/analysis/cross_check.hpp"
#include "magfx/analysis/error_budget.hpp"
#include "magfx/analysis/spec_json.hpp"
#include "support/seed.hpp"
#include "support/test_name.hpp"

namespace {

using namespace magfx::analysis;

/// The hard case: noise 2 counts sd, soft iron and scale up to 8 %, and half the samples
/// at the envelope's corners (|B| min, |dip| max), where H is smallest.
envelope noisy_soft_iron(const magfx::fixed::pipeline_spec& spec) {
  envelope env = default_envelope(spec);
  env.noise_counts = 2.0;
  env.max_soft_offdiag = 0.08;
  env.max_scale_dev = 0.08;
  env.corner_fraction = 0.5;
  return env;
}

class StatusBound : public ::testing::TestWithParam<std::string> {};

TEST_P(StatusBound, samples_with_bit_4_clear_stay_within_the_stated_bound) {
  const magfx::fixed::pipeline_spec spec = load_spec(GetParam());
  const envelope env = noisy_soft_iron(spec);
  const error_budget b = analyse(spec, conditions_for(env));
  cross_check_options opt;
  opt.samples = 60000;
  opt.seed = magfx::test_support::test_seed(20261223, "status_bound");
  const cross_check_result r = run_cross_check(spec, env, opt);
  std::printf("%s", cross_check_table(spec, b, r).c_str());
  std::printf("%s: weakest bit-4-clear H %.3f (datapath) %.3f (end to end) counts, H_min %.3f\n",
              spec.name.c_str(), b.clear_h_datapath, b.clear_h_end_to_end, env.h_min());
  // The bound is evaluated below H_min: the datapath and the noise can both lower H under a
  // clear bit 4.
  EXPECT_LT(b.clear_h_end_to_end, b.clear_h_datapath);
  EXPECT_LT(b.clear_h_datapath, env.h_min());
  ASSERT_EQ(r.evaluated + r.clipped, opt.samples);
  ASSERT_GT(r.evaluated, opt.samples * 9 / 10);
  EXPECT_GT(r.status_counts[4], 0U) << "no sample below the threshold: the test excludes nothing";
  EXPECT_LT(r.status_counts[4], r.evaluated / 2);
  EXPECT_LE(r.worst_clear_datapath_lsb, b.datapath.heading_lsb);
  EXPECT_LE(r.worst_clear_truth_lsb, b.end_to_end.heading_lsb);
  for (int bit : {0, 1, 2, 3, 5, 6, 7})
    EXPECT_EQ(r.status_counts[static_cast<std::size_t>(bit)], 0U) << "bit " << bit;
}

INSTANTIATE_TEST_SUITE_P(Specs, StatusBound, ::testing::Values("default-16", "precise-24"),
                         [](const auto& p) { return magfx::test_support::gtest_name(p.param); });

}  // namespace
