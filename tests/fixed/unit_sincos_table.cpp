// sincos_table against the CORDIC it memoises: every angle of every shipped spec's sin/cos units
// and of sized units from 6 to 16 angle bits (int16 and int32 entries), compared with == to
// sincos(); refusal above 16 bits.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "magfx/analysis/quantise.hpp"
#include "magfx/analysis/spec_json.hpp"
#include "magfx/fixed/heading_pipeline.hpp"
#include "magfx/fixed/sincos_table.hpp"

namespace {

using namespace magfx;

void expect_table_equals_unit(const fixed::cordic_rotate& unit, const std::string& what) {
  const fixed::sincos_table table(unit);
  const std::size_t n = std::size_t{1} << unit.config().angle_bits;
  ASSERT_EQ(table.size(), n) << what;
  for (std::uint64_t a = 0; a < n; ++a) {
    const fixed::cordic_vec2 want = unit.sincos(a);
    const fixed::cordic_vec2 got = table(a);
    ASSERT_EQ(got.x, want.x) << what << ": cos of angle " << a;
    ASSERT_EQ(got.y, want.y) << what << ": sin of angle " << a;
    ASSERT_TRUE(table(a + n) == got) << what << ": angle " << a << " + one turn";
  }
}

TEST(SincosTable, equals_the_cordic_on_every_angle_of_sized_units) {
  for (int w = 6; w <= 16; ++w)
    for (const int b : {8, 14, 16, 17, 20})
      expect_table_equals_unit(fixed::cordic_rotate(fixed::cordic_rotate_config::sized(b, w)),
                               "sized(" + std::to_string(b) + ", " + std::to_string(w) + ")");
}

TEST(SincosTable, equals_the_cordic_on_every_angle_of_the_shipped_units) {
  for (const std::string name : {"low-power-12", "default-16", "precise-24"}) {
    const auto spec = analysis::load_spec(name);
    const fixed::heading_pipeline p(spec, analysis::quantise(spec, {}));
    if (fixed::sincos_table::fits(p.tilt_sincos_unit().config()))
      expect_table_equals_unit(p.tilt_sincos_unit(), name + " tilt");
    if (p.deviation_unit() != nullptr && fixed::sincos_table::fits(p.deviation_unit()->config()))
      expect_table_equals_unit(*p.deviation_unit(), name + " deviation");
  }
}

TEST(SincosTable, shared_tables_are_built_once_per_configuration) {
  const fixed::cordic_rotate a(fixed::cordic_rotate_config::sized(16, 12));
  const fixed::cordic_rotate b(fixed::cordic_rotate_config::sized(16, 12));
  const fixed::cordic_rotate other(fixed::cordic_rotate_config::sized(14, 12));
  const auto ta = fixed::sincos_table::shared(a);
  EXPECT_EQ(fixed::sincos_table::shared(b), ta) << "same configuration, same table";
  const auto to = fixed::sincos_table::shared(other);
  EXPECT_NE(to, ta);
  EXPECT_EQ((*to)(1000).x, other.sincos(1000).x);
  // More configurations than the cache keeps: the first is evicted and rebuilt, still exact.
  for (int w = 6; w < 6 + static_cast<int>(fixed::sincos_table::cache_entries); ++w)
    (void)fixed::sincos_table::shared(
        fixed::cordic_rotate(fixed::cordic_rotate_config::sized(10, w)));
  const auto again = fixed::sincos_table::shared(a);
  EXPECT_NE(again, ta) << "evicted configuration was not rebuilt";
  for (std::uint64_t x = 0; x < 4096; ++x) ASSERT_TRUE((*again)(x) == a.sincos(x)) << x;
}

TEST(SincosTable, refuses_angles_wider_than_16_bits) {
  const fixed::cordic_rotate unit(fixed::cordic_rotate_config::sized(16, 17));
  EXPECT_FALSE(fixed::sincos_table::fits(unit.config()));
  try {
    const fixed::sincos_table t(unit);
    FAIL() << "a 17-bit table was built";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("angle_bits = 17"), std::string::npos) << e.what();
  }
}

}  // namespace
