// Tests of the budget for where the unit flies (magfx/analysis/region_field.hpp): the WMM over a
// region as the envelope, a high-latitude region's larger bound than an equatorial one's, the
// spec search there choosing a wider spec that its cross-check confirms, and the refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "magfx/analysis/budget_report.hpp"
#include "magfx/analysis/region_field.hpp"
#include "magfx/analysis/search_report.hpp"
#include "magfx/analysis/spec_json.hpp"

using namespace magfx;
using namespace magfx::analysis;

namespace {

const std::vector<ref::wmm_model>& models() {
  static const std::vector<ref::wmm_model> m = ref::load_wmm_models(MAGFX_DATA_DIR "/wmm");
  return m;
}

region_conditions conditions_of(const std::string& region) {
  return {sample_region(models(), parse_region(region), ref::parse_date("2026-06-01")),
          kDefaultCountsPerMicrotesla};
}

std::string refusal(const std::string& text) {
  try {
    parse_region(text);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

const region_conditions& arctic() {
  static const region_conditions rc = conditions_of("60,80,-180,180");
  return rc;
}
const region_conditions& equator() {
  static const region_conditions rc = conditions_of("-10,10,-180,180");
  return rc;
}

}  // namespace

TEST(BudgetRegion, grid_covers_the_region_with_both_ends) {
  const region_field& f = arctic().field;
  EXPECT_EQ(f.points, 21U * 361U);  // 1-degree steps, ends included
  EXPECT_EQ(f.model, "WMM-2025");
  EXPECT_LT(f.min_total_nt, f.max_total_nt);
  // A site is one point.
  const region_field s =
      sample_region(models(), region_of({45, 10, 0}), ref::parse_date("2026-06-01"));
  EXPECT_EQ(s.points, 1U);
  EXPECT_EQ(s.min_total_nt, s.max_total_nt);
}

TEST(BudgetRegion, envelope_weakest_field_is_below_every_grid_point) {
  const fixed::pipeline_spec spec = load_spec("default-16");
  for (const region_conditions* rc : {&arctic(), &equator()}) {
    const envelope e = region_envelope(spec, *rc);
    const double k = rc->counts_per_ut * 1e-3;
    EXPECT_LE(e.h_min(), rc->field.min_horizontal_nt * k);
    EXPECT_DOUBLE_EQ(e.min_field_counts, rc->field.min_total_nt * k);
    EXPECT_DOUBLE_EQ(e.max_field_counts, rc->field.max_total_nt * k);
    EXPECT_DOUBLE_EQ(e.max_inclination_deg, rc->field.max_abs_inclination_deg);
  }
}

TEST(BudgetRegion, high_latitudes_have_a_larger_bound_than_the_equator) {
  const fixed::pipeline_spec spec = load_spec("default-16");
  const error_budget hi = analyse(spec, conditions_for(region_envelope(spec, arctic())));
  const error_budget eq = analyse(spec, conditions_for(region_envelope(spec, equator())));
  EXPECT_GT(hi.datapath.heading_lsb, 2 * eq.datapath.heading_lsb);
  EXPECT_GT(hi.implementation.heading_lsb, eq.implementation.heading_lsb);
  EXPECT_GT(arctic().field.blackout_points, 0U);  // 60-80 N reaches NOAA's blackout zone
  EXPECT_EQ(equator().field.blackout_points + equator().field.caution_points, 0U);
}

TEST(BudgetRegion, measured_error_stays_within_the_region_bound) {
  budget_request q;
  q.specs = {"default-16"};
  q.simulation.samples = 20000;
  q.region = arctic();
  const std::vector<budget_run> runs = run_budgets(q);
  ASSERT_EQ(runs.size(), 1U);
  EXPECT_TRUE(within_bound(runs[0])) << budget_run_text(runs[0]);
  EXPECT_DOUBLE_EQ(runs[0].budget.conditions.h_min_counts,
                   region_envelope(runs[0].spec, arctic()).h_min());
}

TEST(BudgetRegion, search_picks_a_wider_spec_at_high_latitude_and_its_cross_check_confirms) {
  search_request q;
  q.target_deg = 0.05;
  q.confirm_samples = 20000;
  cross_check_options sim;
  sim.samples = 20000;
  q.region = arctic();
  const search_report hi = run_search(q, sim, nullptr);
  q.region = equator();
  const search_report eq = run_search(q, sim, nullptr);
  ASSERT_TRUE(hi.found && eq.found) << hi.text << eq.text;
  EXPECT_TRUE(hi.meets_target) << hi.text;
  EXPECT_TRUE(eq.meets_target) << eq.text;
  EXPECT_GT(cost_of(hi.chosen).area, cost_of(eq.chosen).area) << hi.text << eq.text;
  EXPECT_GT(cost_of(hi.chosen).bits, cost_of(eq.chosen).bits) << hi.text << eq.text;
  EXPECT_GT(hi.chosen.level.frac, eq.chosen.level.frac) << hi.text << eq.text;
}

TEST(BudgetRegion, malformed_regions_and_scales_are_refused_by_name) {
  EXPECT_EQ(refusal("60,80,0"), "region '60,80,0': expected LAT0,LAT1,LON0,LON1 (degrees)");
  EXPECT_EQ(refusal("60,x,0,1"), "region '60,x,0,1': LAT1 'x' is not a number");
  EXPECT_EQ(refusal("60,inf,0,1"), "region '60,inf,0,1': LAT1 'inf' is not a finite number");
  EXPECT_EQ(refusal("60,80,1e999,1"),
            "region '60,80,1e999,1': LON0 '1e999' is out of range for a double");
  EXPECT_EQ(refusal("80,60,0,1"), "region '80,60,0,1': need -90 <= LAT0 <= LAT1 <= 90");
  EXPECT_EQ(refusal("0,1,10,0"), "region '0,1,10,0': need LON0 <= LON1 <= LON0 + 360");
  const fixed::pipeline_spec spec = load_spec("low-power-12");
  region_conditions rc = arctic();
  rc.counts_per_ut = 100;  // 6200 counts: beyond a 12-bit magnetometer
  try {
    region_envelope(spec, rc);
    FAIL() << "accepted a field that does not fit";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("12-bit magnetometer of low-power-12"), std::string::npos)
        << e.what();
  }
  rc.counts_per_ut = 0;
  EXPECT_THROW(region_envelope(spec, rc), std::invalid_argument);
}
