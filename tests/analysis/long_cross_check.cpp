// Millions of simulated samples per shipped spec through the cross-check (label `long`).
#include <gtest/gtest.h>

#include "cross_check_support.hpp"

namespace {

TEST(LongCrossCheck, default16_two_million_samples_within_budget) {
  magfx::analysis::test::check_spec_against_budget("default-16", 2000000);
}
TEST(LongCrossCheck, low_power12_two_million_samples_within_budget) {
  magfx::analysis::test::check_spec_against_budget("low-power-12", 2000000);
}
TEST(LongCrossCheck, precise24_two_million_samples_within_budget) {
  magfx::analysis::test::check_spec_against_budget("precise-24", 2000000);
}

}  // namespace
