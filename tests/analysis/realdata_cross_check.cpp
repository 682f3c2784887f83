// The bit-exact pipeline against the reference on the shipped recordings: every sample within
// the datapath bound at its own field, no overflow.
#include <gtest/gtest.h>

#include <cstdio>

#include "magfx/analysis/cross_check.hpp"
#include "magfx/analysis/spec_json.hpp"
#include "magfx/ref/datasets.hpp"

namespace {

using namespace magfx::analysis;

void check(const magfx::ref::recording& rec) {
  std::size_t checked = 0;
  for (const std::string& name : shipped_spec_names()) {
    const auto spec = load_spec(name);
    // A recording holds one sensor with angles: dual-sensor and accelerometer specs have no
    // real data to run on (budget_report.cpp budgets them on the simulation only).
    if (spec.sensors != 1 || spec.attitude != magfx::fixed::attitude_source::angles) continue;
    ++checked;
    const envelope env = default_envelope(spec);
    const cross_check_result r = cross_check_recording(spec, rec, env);
    std::printf("%s", cross_check_table(spec, analyse(spec, conditions_for(env)), r).c_str());
    EXPECT_EQ(r.evaluated, rec.samples.size());
    EXPECT_EQ(r.bound_violations, 0U)
        << name << ": worst error / own bound " << r.worst_bound_ratio;
    EXPECT_GT(r.datapath.heading.max, 0.0) << name << ": a datapath with no rounding at all?";
    for (const auto& [site, c] : r.overflow)
      EXPECT_EQ(c.saturations + c.wraps, 0U) << name << " " << site;
  }
  EXPECT_GE(checked, 4U);  // low-power-12, default-16, precise-24, rounded-16
}

TEST(RealDataCrossCheck, sunsided_full_sphere_is_within_the_datapath_bound) {
  const magfx::ref::recording rec =
      magfx::ref::load_sunsided(std::string(MAGFX_DATA_DIR) + "/sunsided-fullsphere");
  EXPECT_EQ(rec.samples.size(), 7741U);  // paired within 10 ms (magfx/ref/datasets.hpp)
  check(rec);
}

TEST(RealDataCrossCheck, bazhin_is_within_the_datapath_bound) {
  const magfx::ref::recording rec =
      magfx::ref::load_bazhin(std::string(MAGFX_DATA_DIR) + "/bazhin/mag_out.txt");
  EXPECT_EQ(rec.samples.size(), 347U);
  check(rec);
}

}  // namespace
