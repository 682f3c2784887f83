// The status word of fixed::heading_pipeline (docs/status.md): each bit set by a directed input
// and clear beside it, the issue's saturation example, run_batch equal to run() on it, and the
// thresholds derived from the spec's status keys.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <vector>

#include "magfx/analysis/spec_json.hpp"
#include "magfx/fixed/binary_angle.hpp"
#include "magfx/fixed/heading_pipeline.hpp"
#include "magfx/fixed/status_word.hpp"
#include "support/scaled_identity.hpp"
#include "support/seed.hpp"

namespace {

using magfx::test_support::scaled_identity;
using namespace magfx;
using fixed::heading_pipeline;
using fixed::pipeline_input;
using fixed::pipeline_spec;
using fixed::status_bit;
using fixed::status_mask;

/// A level sample of raw magnetometer counts (angles source: pitch = roll = 0).
pipeline_input level_input(std::int64_t x, std::int64_t y, std::int64_t z) {
  pipeline_input in;
  in.mag[0] = {x, y, z};
  return in;
}

/// The status of one sample by run() and by run_batch() (which must agree).
std::uint8_t status_of(const heading_pipeline& p, const pipeline_input& in) {
  const fixed::pipeline_stages st = p.run(in);
  std::vector<pipeline_input> ins{in};
  std::vector<fixed::pipeline_stages> outs(1);
  p.run_batch(ins, outs);
  EXPECT_EQ(outs[0].status, st.status);
  return st.status;
}

double degrees(const heading_pipeline& p, const pipeline_input& in) {
  return fixed::angle_to_degrees(p.run(in).heading, p.spec().heading_bits);
}

TEST(StatusWord, bit_numbers_are_the_contract) {
  EXPECT_EQ(status_mask(status_bit::calibrated_clipped), 0x01);
  EXPECT_EQ(status_mask(status_bit::trig_clipped), 0x02);
  EXPECT_EQ(status_mask(status_bit::level_clipped), 0x04);
  EXPECT_EQ(status_mask(status_bit::correction_clipped), 0x08);
  EXPECT_EQ(status_mask(status_bit::weak_horizontal_field), 0x10);
  EXPECT_EQ(status_mask(status_bit::acceleration_out_of_window), 0x20);
  EXPECT_EQ(status_mask(status_bit::input_at_rail), 0x40);
  EXPECT_EQ(fixed::status_text(0), "ok");
  EXPECT_EQ(fixed::status_text(0x14), "level_clipped|weak_horizontal_field");
}

TEST(StatusWord, issue_saturation_example_sets_level_clipped) {
  // Issue 15: MR = 1.5 I, raw (30000, -20000, 0): the reference heading is atan2(20000, 30000) =
  // 33.69 deg, default-16 gives 42.47 deg because level_x (45000 counts) saturates at 2^15.
  const pipeline_spec s = analysis::load_spec("default-16");
  const heading_pipeline p(s, scaled_identity(s, 1.5));
  const pipeline_input in = level_input(30000, -20000, 0);
  EXPECT_NEAR(degrees(p, in), 42.47, 0.01);
  EXPECT_EQ(status_of(p, in), status_mask(status_bit::level_clipped));
  // The same reading with MR = I is inside every format: right heading, status clear.
  const heading_pipeline q(s, scaled_identity(s, 1.0));
  EXPECT_NEAR(degrees(q, in), std::atan2(20000.0, 30000.0) * 180 / std::numbers::pi, 0.01);
  EXPECT_EQ(status_of(q, in), 0);
}

TEST(StatusWord, calibrated_clipped_by_saturation_wrap_and_accumulator) {
  pipeline_spec s = analysis::load_spec("default-16");
  s.calibrated = {18, 12, true, fixed::rounding::half_to_even, fixed::overflow::saturate};  // +-32
  const auto k = scaled_identity(s, 1.0);
  EXPECT_EQ(status_of(heading_pipeline(s, k), level_input(31, 0, 0)) & 0x01, 0);
  EXPECT_EQ(status_of(heading_pipeline(s, k), level_input(33, 0, 0)) & 0x01, 0x01);
  EXPECT_EQ(status_of(heading_pipeline(s, k), level_input(0, 0, -40)) & 0x01, 0x01);
  s.calibrated.ovf = fixed::overflow::wrap;
  EXPECT_EQ(status_of(heading_pipeline(s, k), level_input(0, 0, -40)) & 0x01, 0x01);
  // A narrow wrapping accumulator (the running sum fitted at every addition) clips too.
  pipeline_spec a = analysis::load_spec("default-16");
  a.matrix_accumulation.acc_width = a.matrix.frac + a.offset.frac + 8;  // +-128 counts
  a.matrix_accumulation.acc_ovf = fixed::overflow::wrap;
  const auto ka = scaled_identity(a, 1.0);
  EXPECT_EQ(status_of(heading_pipeline(a, ka), level_input(100, 0, 0)), 0);
  EXPECT_EQ(status_of(heading_pipeline(a, ka), level_input(200, 0, 0)) & 0x01, 0x01);
  // Rounded products into a narrow product format.
  pipeline_spec r = analysis::load_spec("default-16");
  r.matrix_accumulation.round_products = true;
  r.matrix_accumulation.product = {r.offset.frac + 12, r.offset.frac, true,
                                   fixed::rounding::half_to_even, fixed::overflow::saturate};
  const auto kr = scaled_identity(r, 1.0);
  EXPECT_EQ(status_of(heading_pipeline(r, kr), level_input(2000, 0, 0)), 0);
  EXPECT_EQ(status_of(heading_pipeline(r, kr), level_input(3000, 0, 0)) & 0x01, 0x01);
}

TEST(StatusWord, trig_clipped_by_a_narrow_trig_product) {
  // sin(90) sin(90) = 1 does not fit Q1.17: the product saturates (or wraps).
  pipeline_spec s = analysis::load_spec("default-16");
  s.trig_product = {18, 17, true, fixed::rounding::half_to_even, fixed::overflow::saturate};
  const auto k = scaled_identity(s, 1.0);
  pipeline_input in = level_input(3000, 1000, 2000);
  EXPECT_EQ(status_of(heading_pipeline(s, k), in) & 0x02, 0);
  const std::uint64_t quarter = std::uint64_t{1} << (s.attitude_bits - 2);
  in.pitch = quarter;
  in.roll = quarter;
  EXPECT_EQ(status_of(heading_pipeline(s, k), in) & 0x02, 0x02);
  s.trig_product.ovf = fixed::overflow::wrap;
  EXPECT_EQ(status_of(heading_pipeline(s, k), in) & 0x02, 0x02);
  s.trig_product.ovf = fixed::overflow::saturate_symmetric;
  EXPECT_EQ(status_of(heading_pipeline(s, k), in) & 0x02, 0x02);
}

TEST(StatusWord, level_clipped_in_both_tilt_forms) {
  for (const char* name : {"default-16", "low-power-12"}) {
    const pipeline_spec s = analysis::load_spec(name);
    const std::int64_t full = (std::int64_t{1} << (s.mag_bits - 1)) - 2;
    // Pitch 45 deg: Mx2 = (x + z) / sqrt2 = sqrt2 full, beyond level's range when level holds
    // about the magnetometer's full scale.
    const double level_counts = std::ldexp(1.0, s.level.width - 1 - s.level.frac);
    pipeline_input in = level_input(full, 0, full);
    in.pitch = std::uint64_t{1} << (s.attitude_bits - 3);
    const auto k = scaled_identity(s, 1.0);
    const std::uint8_t st = status_of(heading_pipeline(s, k), in);
    EXPECT_EQ((st & 0x04) != 0, std::sqrt(2.0) * static_cast<double>(full) > level_counts)
        << name << " level holds " << level_counts << " counts";
    EXPECT_EQ(st & 0x03, 0) << name;
  }
}

TEST(StatusWord, weak_horizontal_field_at_the_threshold) {
  const pipeline_spec s = analysis::load_spec("default-16");
  const heading_pipeline p(s, scaled_identity(s, 1.0));
  const double h_min = s.status.min_horizontal;  // 300 cos 75 = 77.65 counts
  EXPECT_NEAR(h_min, 77.6457, 1e-3);
  const auto weak = status_mask(status_bit::weak_horizontal_field);
  // Level, along north and along a diagonal: below the threshold set, above it clear.
  EXPECT_EQ(status_of(p, level_input(77, 0, 3000)), weak);
  EXPECT_EQ(status_of(p, level_input(79, 0, 3000)), 0);
  EXPECT_EQ(status_of(p, level_input(54, -54, 3000)), weak);  // |H| = 76.4
  EXPECT_EQ(status_of(p, level_input(56, -56, -3000)), 0);    // |H| = 79.2
  // The issue's cases: inclination 89 deg in a 300-count field, and |B| = 10 counts.
  const double incl = 89.0 * std::numbers::pi / 180.0;
  EXPECT_EQ(status_of(p, level_input(std::llround(300 * std::cos(incl)), 0,
                                     std::llround(300 * std::sin(incl)))),
            weak);
  EXPECT_EQ(status_of(p, level_input(7, -7, 0)), weak);
  EXPECT_EQ(status_of(p, level_input(0, 0, 0)), weak);
  // A spec threshold of 0 never sets it; a higher one moves the edge.
  pipeline_spec z = s;
  z.status.min_horizontal = 0;
  EXPECT_EQ(status_of(heading_pipeline(z, scaled_identity(z, 1.0)), level_input(0, 0, 0)), 0);
  pipeline_spec h = s;
  h.status.min_horizontal = 1000;
  const heading_pipeline ph(h, scaled_identity(h, 1.0));
  EXPECT_EQ(status_of(ph, level_input(990, 0, 0)), weak);
  EXPECT_EQ(status_of(ph, level_input(1010, 0, 0)), 0);
}

TEST(StatusWord, threshold_is_k_n_h_min_in_level_lsbs) {
  for (const std::string& name : analysis::shipped_spec_names()) {
    const pipeline_spec s = analysis::load_spec(name);
    const fixed::elaborated_spec e(s);
    // K_n = prod sqrt(1 + 2^-2i), computed independently of inverse_gain().
    double kn = 1;
    for (int i = 0; i < s.heading_cordic.iterations; ++i)
      kn *= std::sqrt(1 + std::ldexp(1.0, -2 * i));
    const double want = kn * s.status.min_horizontal * std::ldexp(1.0, s.level.frac);
    EXPECT_NEAR(static_cast<double>(e.status.min_horizontal_magnitude), want, 1.0 + want * 1e-8)
        << name;
  }
}

TEST(StatusWord, acceleration_out_of_window) {
  const pipeline_spec s = analysis::load_spec("accel-16");
  const heading_pipeline p(s, scaled_identity(s, 1.0));
  const std::int64_t g = std::int64_t{1} << (s.accel_bits - 2);
  const auto out = status_mask(status_bit::acceleration_out_of_window);
  auto with_accel = [](double ax, double ay, double az) {
    pipeline_input in = level_input(3000, 1000, 2000);
    in.accel = {std::llround(ax), std::llround(ay), std::llround(az)};
    return in;
  };
  const double gd = static_cast<double>(g);
  EXPECT_EQ(status_of(p, with_accel(0, 0, -gd)), 0);                       // at rest
  EXPECT_EQ(status_of(p, with_accel(0, 0, 0)), out);                       // free fall
  EXPECT_EQ(status_of(p, with_accel(0.05 * gd, 0, -0.1 * gd)), out);       // nearly free fall
  EXPECT_EQ(status_of(p, with_accel(-1.2 * gd, 0, -1.3 * gd)), out);       // a 1.77 g shock
  EXPECT_EQ(status_of(p, with_accel(-0.9 * gd, 0.3 * gd, -0.9 * gd)), 0);  // 1.27 g in window
  // |(a_x, a_z)| = g cos(roll) at zero pitch: roll 70 deg stays inside [0.25, 1.5] g, 80 not.
  const double r70 = 70 * std::numbers::pi / 180, r80 = 80 * std::numbers::pi / 180;
  EXPECT_EQ(status_of(p, with_accel(0, gd * std::sin(r70), -gd * std::cos(r70))), 0);
  EXPECT_EQ(status_of(p, with_accel(0, gd * std::sin(r80), -gd * std::cos(r80))), out);
  // The raw window: ceil(0.25 g) and floor(1.5 g).
  EXPECT_EQ(p.elaborated().status.accel_lo, g / 4);
  EXPECT_EQ(p.elaborated().status.accel_hi, 3 * g / 2);
  // Angle inputs never set it.
  const pipeline_spec a = analysis::load_spec("default-16");
  std::mt19937_64 rng(magfx::test_support::test_seed(20261223, "angles_never_set_bit_5"));
  const heading_pipeline pa(a, scaled_identity(a, 1.0));
  for (int i = 0; i < 2000; ++i) {
    pipeline_input in =
        level_input(static_cast<std::int16_t>(rng()), static_cast<std::int16_t>(rng()),
                    static_cast<std::int16_t>(rng()));
    in.pitch = rng() & 0xFFFFU;
    in.roll = rng() & 0xFFFFU;
    EXPECT_EQ(status_of(pa, in) & out, 0);
  }
}

TEST(StatusWord, input_at_rail) {
  const pipeline_spec s = analysis::load_spec("default-16");
  const heading_pipeline p(s, scaled_identity(s, 1.0));
  const auto rail = status_mask(status_bit::input_at_rail);
  EXPECT_EQ(status_of(p, level_input(3000, 32766, -32767)) & rail, 0);
  EXPECT_EQ(status_of(p, level_input(3000, 32767, 0)) & rail, rail);
  EXPECT_EQ(status_of(p, level_input(-32768, 0, 0)) & rail, rail);
  EXPECT_EQ(status_of(p, level_input(0, 0, 32767)) & rail, rail);
  // The second magnetometer of a dual spec, and each accelerometer axis.
  pipeline_spec d = s;
  d.sensors = 2;
  pipeline_input in = level_input(3000, 0, 0);
  in.mag[1] = {3000, 0, -32768};
  EXPECT_EQ(status_of(heading_pipeline(d, scaled_identity(d, 1.0)), in) & rail, rail);
  in.mag[1] = {3000, 0, 0};
  EXPECT_EQ(status_of(heading_pipeline(d, scaled_identity(d, 1.0)), in) & rail, 0);
  const pipeline_spec a = analysis::load_spec("accel-16");
  const heading_pipeline pa(a, scaled_identity(a, 1.0));
  for (std::size_t axis = 0; axis < 3; ++axis)
    for (const std::int64_t v : {std::int64_t{-32768}, std::int64_t{32767}}) {
      pipeline_input ia = level_input(3000, 0, 0);
      ia.accel = {0, 0, -16384};
      ia.accel[axis] = v;
      EXPECT_EQ(status_of(pa, ia) & rail, rail) << axis << ' ' << v;
    }
}

TEST(StatusWord, correction_never_clips_and_reserved_bit_stays_clear) {
  // Every deviation constant at its format's extreme: the sum is exact in its derived width, so
  // bit 3 (and bit 7) stay clear whatever the heading.
  const pipeline_spec s = analysis::load_spec("default-16");
  std::mt19937_64 rng(magfx::test_support::test_seed(20261223, "correction_never_clips"));
  for (const std::int64_t c : {s.deviation_coef.max_raw(), s.deviation_coef.min_raw()}) {
    auto k = scaled_identity(s, 1.0);
    for (auto& d : k.deviation) d = c;
    k.declination = c;
    const heading_pipeline p(s, k);
    for (int i = 0; i < 3000; ++i) {
      const pipeline_input in =
          level_input(static_cast<std::int16_t>(rng()), static_cast<std::int16_t>(rng()),
                      static_cast<std::int16_t>(rng()));
      EXPECT_EQ(status_of(p, in) & 0x88, 0);
    }
  }
}

TEST(StatusWord, spec_keys_round_trip_and_are_validated) {
  pipeline_spec s = analysis::load_spec("accel-16");
  EXPECT_EQ(s.status, fixed::status_spec{});
  // Defaults are not written, so the shipped specs' canonical text is unchanged.
  EXPECT_EQ(analysis::spec_to_json(s).find("\"status\""), std::string::npos);
  s.status.min_horizontal = 120.5;
  s.status.accel_window_lo = 0.5;
  s.status.accel_window_hi = 1.25;
  const pipeline_spec back = analysis::parse_spec(analysis::spec_to_json(s), "round-trip");
  EXPECT_EQ(back.status, s.status);
  s.status.accel_window_lo = 2;
  EXPECT_THROW(s.validate(), fixed::spec_error);
  s.status.accel_window_lo = 0.5;
  s.status.min_horizontal = -1;
  EXPECT_THROW(s.validate(), fixed::spec_error);
}

}  // namespace
