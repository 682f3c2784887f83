// Tests of the two field pictures: the simulated heeling deviation (magfx/analysis/
// heeling_plot.hpp) against its closed form, and the world map of the analytic bound
// (magfx/analysis/world_map.hpp) against the budget of a one-point region.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "magfx/analysis/heeling_plot.hpp"
#include "magfx/analysis/spec_json.hpp"
#include "magfx/analysis/world_map.hpp"

using namespace magfx;
using namespace magfx::analysis;

TEST(HeelingDeviation, matches_the_closed_form_and_eq5_removes_it) {
  constexpr double deg = std::numbers::pi / 180.0;
  const heeling_options o{60.0, 40.0, 0.0};
  const auto rows = heeling_deviation(o);
  ASSERT_EQ(rows.size(), 81U);
  for (const heeling_row& r : rows) {
    // Rolled by g on a northerly heading, the body y axis picks up Z sin g against H: a level
    // compass reads atan2(-tan(I) sin g, 1); on a southerly heading the error flips sign.
    const double closed = std::atan(std::tan(o.inclination_deg * deg) * std::sin(r.roll_deg * deg));
    EXPECT_NEAR(r.north_uncompensated, -closed / deg, 1e-9) << "roll " << r.roll_deg;
    EXPECT_NEAR(r.south_uncompensated, closed / deg, 1e-9) << "roll " << r.roll_deg;
    EXPECT_NEAR(r.north_compensated, 0.0, 1e-9) << "roll " << r.roll_deg;
    EXPECT_NEAR(r.south_compensated, 0.0, 1e-9) << "roll " << r.roll_deg;
  }
}

TEST(WorldMap, bound_at_a_point_is_the_budget_of_that_site) {
  const auto models = ref::load_wmm_models(MAGFX_DATA_DIR "/wmm");
  const fixed::pipeline_spec spec = load_spec("default-16");
  const ref::calendar_date date = ref::parse_date("2026-01-01");
  const world_map m = bound_map(spec, models, date, kDefaultCountsPerMicrotesla);
  ASSERT_EQ(m.points.size(), static_cast<std::size_t>(m.latitudes * m.longitudes));
  ASSERT_EQ(m.latitudes, 181);
  // The weakest horizontal field has the largest bound (the angle terms go as 1 / H).
  const auto weakest = std::min_element(m.points.begin(), m.points.end(), [](auto& a, auto& b) {
    return a.horizontal_nt < b.horizontal_nt;
  });
  const auto loosest = std::max_element(m.points.begin(), m.points.end(),
                                        [](auto& a, auto& b) { return a.bound_lsb < b.bound_lsb; });
  EXPECT_EQ(weakest, loosest);
  EXPECT_EQ(weakest->zone, ref::compass_zone::blackout);
  // A mid-latitude point: the analytic budget of the one-point region there.
  const std::size_t row = static_cast<std::size_t>(m.longitudes), lat45 = 90 + 45, lon10 = 190;
  const world_map_point& p = m.points[lat45 * row + lon10];
  ASSERT_EQ(p.latitude_deg, 45);
  ASSERT_EQ(p.longitude_deg, 10);
  const region_conditions site{sample_region(models, region_of({45, 10, 0}), date),
                               kDefaultCountsPerMicrotesla};
  const error_budget b = analyse(spec, conditions_for(region_envelope(spec, site)));
  // analyse() states its bound at the weakest H a sample with status bit 4 clear can have, a hair
  // below the site's own H (the datapath's magnitude error), so it is the larger, by < 1e-4.
  EXPECT_GE(b.datapath.heading_lsb, p.bound_lsb);
  EXPECT_NEAR(p.bound_lsb, b.datapath.heading_lsb, 1e-4 * b.datapath.heading_lsb);
  // The summary names the share of the surface and the band around the equator.
  const std::string s = map_summary(m, 2.0);
  EXPECT_NE(s.find("default-16 keeps its 2-LSB"), std::string::npos) << s;
  EXPECT_NE(s.find("of the equator"), std::string::npos) << s;
}
