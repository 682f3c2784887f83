// Shared checks of the cross-check tests: a shipped spec's measured errors against its budget.
#pragma once

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "magfx/analysis/cross_check.hpp"
#include "magfx/analysis/error_budget.hpp"
#include "magfx/analysis/spec_json.hpp"
#include "magfx/ref/simulator.hpp"
#include "support/seed.hpp"

namespace magfx::analysis::test {

/// Runs the simulated cross-check of `name` and asserts the budget both ways: every stage's
/// measured max within its bound, the final heading bound at most 4x the measured max, no sample
/// over its own bound, no overflow telemetry event.
inline void check_spec_against_budget(const fixed::pipeline_spec& spec, std::uint64_t samples) {
  const std::string name = spec.name;
  const std::uint64_t seed = magfx::test_support::test_seed(20261213);
  std::printf("spec %s (%d sensor%s), %llu samples, seed %llu\n", name.c_str(), spec.sensors,
              spec.sensors == 2 ? "s" : "", static_cast<unsigned long long>(samples),
              static_cast<unsigned long long>(seed));
  const envelope env = default_envelope(spec);
  const error_budget b = analyse(spec, conditions_for(env));
  cross_check_options opt;
  opt.samples = samples;
  opt.seed = seed;
  const cross_check_result r = run_cross_check(spec, env, opt);
  std::printf("%s", cross_check_table(spec, b, r).c_str());
  EXPECT_EQ(r.evaluated + r.clipped, samples);
  EXPECT_EQ(r.clipped, 0U);
  EXPECT_LE(r.datapath.calibrated.max, b.datapath.calibrated_counts);
  EXPECT_LE(r.datapath.level.max, b.datapath.level_counts);
  EXPECT_LE(r.datapath.magnetic.max, b.datapath.magnetic_lsb);
  EXPECT_LE(r.datapath.heading.max, b.datapath.heading_lsb);
  EXPECT_LE(b.datapath.heading_lsb, 4.0 * r.datapath.heading.max) << "a bound never approached";
  EXPECT_LE(r.implementation.heading.max, b.implementation.heading_lsb);
  EXPECT_LE(b.implementation.heading_lsb, 4.0 * r.implementation.heading.max);
  EXPECT_LE(r.fixed_truth.heading.max, b.end_to_end.heading_lsb);
  EXPECT_EQ(r.bound_violations, 0U) << "worst error / own bound " << r.worst_bound_ratio;
  for (const auto& [site, c] : r.overflow)
    EXPECT_EQ(c.saturations + c.wraps, 0U) << site << " overflowed on in-range inputs";
  for (const char* site : {"calibrated", "level"}) {
    ASSERT_TRUE(r.overflow.count(site)) << site;
    EXPECT_EQ(r.overflow.at(site).samples, (site == std::string("level") ? 2 : 3) * r.evaluated)
        << site;
  }
  if (name == "default-16" && spec.sensors == 1) {
    EXPECT_LE(r.datapath.heading.max, 2.0) << "issue 4: at most 2 LSB of a 16-bit heading";
    EXPECT_LE(b.datapath.heading_lsb, 2.0);
  }
}

inline void check_spec_against_budget(const std::string& name, std::uint64_t samples) {
  check_spec_against_budget(load_spec(name), samples);
}

}  // namespace magfx::analysis::test
