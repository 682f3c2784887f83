// Properties of opt-in overflow telemetry: counts, observed range, excess, report, null site.
#include <gtest/gtest.h>

#include <string>

#include "magfx/fixed/qformat.hpp"
#include "magfx/fixed/telemetry.hpp"

namespace mf = magfx::fixed;
using mf::i128;
using mf::overflow;
using mf::qformat;
using mf::rounding;

TEST(Telemetry, saturations_and_wraps_are_counted_separately) {
  mf::overflow_telemetry t;
  auto& sat = t.site("sat");
  auto& wr = t.site("wrap");
  const qformat fs{8, 0, true, rounding::trunc_to_neg_inf, overflow::saturate};
  const qformat fw{8, 0, true, rounding::trunc_to_neg_inf, overflow::wrap};
  for (int v = -300; v <= 300; ++v) {
    (void)mf::requantize(i128{v}, 0, fs, &sat);
    (void)mf::requantize(i128{v}, 0, fw, &wr);
  }
  // Out of [-128, 127]: -300..-129 (172 values) and 128..300 (173 values).
  EXPECT_EQ(sat.saturations, 345U);
  EXPECT_EQ(sat.wraps, 0U);
  EXPECT_EQ(wr.wraps, 345U);
  EXPECT_EQ(wr.saturations, 0U);
  EXPECT_EQ(sat.samples, 601U);
  EXPECT_TRUE(t.any_overflow());
}

TEST(Telemetry, observed_range_is_pre_overflow_and_excess_is_in_lsb_and_bits) {
  mf::overflow_site s("y");
  const qformat f{8, 4, true, rounding::half_to_even, overflow::saturate};
  (void)mf::requantize(i128{-5000}, 8, f, &s);  // -5000 / 16 = -312.5 -> -312 (even)
  (void)mf::requantize(i128{100}, 4, f, &s);
  EXPECT_EQ(s.min_seen, -312);
  EXPECT_EQ(s.max_seen, 100);
  EXPECT_EQ(s.max_excess_lsb(), -128 - -312);
  EXPECT_EQ(s.excess_bits(), 2);  // [-312, 100] needs 10 bits, the format has 8
}

TEST(Telemetry, symmetric_saturation_counts_the_most_negative_value) {
  mf::overflow_site s("sym");
  const qformat f{8, 0, true, rounding::trunc_to_neg_inf, overflow::saturate_symmetric};
  EXPECT_EQ(mf::requantize(i128{-128}, 0, f, &s), -127);
  EXPECT_EQ(s.saturations, 1U);
}

TEST(Telemetry, in_range_values_report_no_overflow) {
  mf::overflow_telemetry t;
  auto& s = t.site("ok");
  const qformat f{12, 0, false, rounding::trunc_to_neg_inf, overflow::saturate};
  for (int v = 0; v < 4096; ++v) (void)mf::requantize(i128{v}, 0, f, &s);
  EXPECT_FALSE(t.any_overflow());
  EXPECT_EQ(s.max_excess_lsb(), 0);
  EXPECT_EQ(s.excess_bits(), 0);
}

TEST(Telemetry, null_site_gives_the_same_result_as_a_recording_site) {
  mf::overflow_site s("z");
  const qformat f{6, 2, true, rounding::half_away_from_zero, overflow::saturate_to_zero};
  for (int v = -1000; v <= 1000; ++v) {
    ASSERT_EQ(mf::requantize(i128{v}, 5, f), mf::requantize(i128{v}, 5, f, &s));
  }
  EXPECT_EQ(s.samples, 2001U);
}

TEST(Telemetry, report_names_each_site_and_flags_overflow) {
  mf::overflow_telemetry t;
  const qformat f{8, 0, true, rounding::trunc_to_neg_inf, overflow::saturate};
  (void)mf::requantize(i128{1000}, 0, f, &t.site("tilt.my2"));
  (void)mf::requantize(i128{3}, 0, f, &t.site("cal.x"));
  (void)t.site("unused");
  const std::string r = t.report();
  EXPECT_NE(r.find("tilt.my2 1 1 0 1000 1000 -128 127 873 3 OVERFLOW"), std::string::npos) << r;
  EXPECT_NE(r.find("cal.x 1 0 0 3 3 -128 127 0 0 ok"), std::string::npos) << r;
  EXPECT_NE(r.find("unused 0 0 0 - - - - 0 0 unused"), std::string::npos) << r;
  ASSERT_NE(t.find("cal.x"), nullptr);
  EXPECT_EQ(t.find("nope"), nullptr);
  t.reset();
  EXPECT_FALSE(t.any_overflow());
  EXPECT_EQ(t.find("tilt.my2")->samples, 0U);
  EXPECT_EQ(t.find("tilt.my2")->name, "tilt.my2");
}

TEST(Telemetry, site_addresses_are_stable_as_sites_are_added) {
  mf::overflow_telemetry t;
  mf::overflow_site* first = &t.site("a");
  for (int i = 0; i < 100; ++i) {
    std::string name = "s";
    name += std::to_string(i);
    (void)t.site(name);
  }
  EXPECT_EQ(first, &t.site("a"));
  EXPECT_EQ(t.sites().size(), 101U);
}
