// The bit-exact heading pipeline on known attitudes: signs, quadrants, tilt, deviation, dual
// sensor, input and constant checking.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "magfx/analysis/quantise.hpp"
#include "magfx/analysis/spec_json.hpp"
#include "magfx/fixed/binary_angle.hpp"
#include "magfx/fixed/heading_pipeline.hpp"
#include "magfx/ref/attitude.hpp"
#include "support/test_name.hpp"

namespace {

using namespace magfx;
using fixed::heading_pipeline;
using fixed::pipeline_input;

constexpr double deg = std::numbers::pi / 180.0;

/// Body-frame field of a vehicle with heading psi, pitch, roll (paper's order, docs/conventions.md)
/// in a field of horizontal strength h and down component v: M1 = R^T (h cos psi, -h sin psi, v)
/// in level axes, i.e. body = (Rx(roll) Ry(pitch))^T level.
ref::vec3 body_field(double psi_deg, double pitch_deg, double roll_deg, double h, double v) {
  const ref::vec3 level(h * std::cos(psi_deg * deg), -h * std::sin(psi_deg * deg), v);
  const ref::mat3 r = ref::rot_x(roll_deg * deg) * ref::rot_y(pitch_deg * deg);
  return r.transpose() * level;
}

pipeline_input input_for(const fixed::pipeline_spec& s, const ref::vec3& field, double pitch_deg,
                         double roll_deg, const ref::vec3& offset = ref::vec3::Zero()) {
  pipeline_input in;
  for (int i = 0; i < 3; ++i)
    in.mag[0][static_cast<std::size_t>(i)] = std::llround(field[i] + offset[i]);
  in.pitch = fixed::angle_from_degrees(pitch_deg, s.attitude_bits);
  in.roll = fixed::angle_from_degrees(roll_deg, s.attitude_bits);
  return in;
}

/// Signed difference of two binary angles, in LSBs.
std::int64_t angle_diff(std::uint64_t a, std::uint64_t b, int bits) {
  return fixed::signed_angle(a - b, bits);
}

class FixedPipeline : public ::testing::TestWithParam<std::string> {};

TEST_P(FixedPipeline, heading_is_clockwise_from_north_on_level_quadrants) {
  const auto spec = analysis::load_spec(GetParam());
  const double h = std::ldexp(1.0, spec.mag_bits - 3), v = h;  // a comfortable field
  analysis::reference_constants rc;
  const heading_pipeline p(spec, analysis::quantise(spec, rc));
  for (double psi : {0.0, 30.0, 90.0, 135.0, 180.0, 225.0, 270.0, 315.0}) {
    const auto st = p.run(input_for(spec, body_field(psi, 0, 0, h, v), 0, 0));
    const auto expect = fixed::angle_from_degrees(psi, spec.heading_bits);
    // Field rounded to whole counts moves the angle by at most 0.5/h rad.
    const double bound = 0.5 / h / (2 * std::numbers::pi) * std::ldexp(1.0, spec.heading_bits) + 1;
    EXPECT_LE(std::abs(angle_diff(st.heading, expect, spec.heading_bits)), bound) << "psi " << psi;
  }
}

TEST_P(FixedPipeline, tilt_compensation_removes_pitch_and_roll) {
  const auto spec = analysis::load_spec(GetParam());
  const double h = std::ldexp(1.0, spec.mag_bits - 3), v = 2 * h;
  const heading_pipeline p(spec, analysis::quantise(spec, {}));
  for (double psi : {10.0, 100.0, 200.0, 290.0})
    for (auto [pitch, roll] : {std::pair{30.0, 0.0}, {0.0, -40.0}, {-25.0, 35.0}, {60.0, 60.0}}) {
      const auto st = p.run(input_for(spec, body_field(psi, pitch, roll, h, v), pitch, roll));
      const auto expect = fixed::angle_from_degrees(psi, spec.heading_bits);
      const double bound =
          2.0 / h / (2 * std::numbers::pi) * std::ldexp(1.0, spec.heading_bits) + 2;
      EXPECT_LE(std::abs(angle_diff(st.heading, expect, spec.heading_bits)), bound)
          << "psi " << psi << " pitch " << pitch << " roll " << roll;
    }
}

TEST_P(FixedPipeline, offset_is_removed) {
  const auto spec = analysis::load_spec(GetParam());
  const double h = std::ldexp(1.0, spec.mag_bits - 4);
  analysis::reference_constants rc;
  rc.calibration[0].offset = ref::vec3(0.3 * h, -0.2 * h, 0.25 * h);
  const heading_pipeline p(spec, analysis::quantise(spec, rc));
  const heading_pipeline p0(spec, analysis::quantise(spec, {}));
  const auto with =
      p.run(input_for(spec, body_field(77, 0, 0, h, h), 0, 0, rc.calibration[0].offset));
  const auto without = p0.run(input_for(spec, body_field(77, 0, 0, h, h), 0, 0));
  // Each reading is rounded to whole counts (|error| <= sqrt(3)/2 counts), moving each heading by
  // at most that over h radians; the datapath adds at most a few LSB.
  const double bound =
      2 * (std::sqrt(3.0) / 2 / h) / (2 * std::numbers::pi) * std::ldexp(1.0, spec.heading_bits) +
      2;
  EXPECT_LE(std::abs(angle_diff(with.heading, without.heading, spec.heading_bits)), bound);
}

TEST_P(FixedPipeline, deviation_constant_term_shifts_heading_exactly) {
  const auto spec = analysis::load_spec(GetParam());
  const double h = std::ldexp(1.0, spec.mag_bits - 3);
  const double lsb_deg = 360.0 / std::ldexp(1.0, spec.heading_bits);
  analysis::reference_constants rc;
  rc.deviation.A = 7 * lsb_deg;       // exactly 7 LSB
  rc.declination_deg = -3 * lsb_deg;  // exactly -3 LSB
  const heading_pipeline p(spec, analysis::quantise(spec, rc));
  const auto st = p.run(input_for(spec, body_field(123, 0, 0, h, h), 0, 0));
  EXPECT_EQ(st.correction, 4);
  EXPECT_EQ(st.heading, fixed::wrap_angle(static_cast<std::int64_t>(st.magnetic_heading) + 4,
                                          spec.heading_bits));
}

TEST_P(FixedPipeline, out_of_range_input_is_refused_by_name) {
  const auto spec = analysis::load_spec(GetParam());
  const heading_pipeline p(spec, analysis::quantise(spec, {}));
  pipeline_input in;
  in.mag[0][1] = std::int64_t{1} << (spec.mag_bits - 1);
  try {
    (void)p.run(in);
    FAIL() << "accepted";
  } catch (const std::out_of_range& e) {
    EXPECT_NE(std::string(e.what()).find("mag[0][1]"), std::string::npos) << e.what();
  }
}

TEST_P(FixedPipeline, coefficient_outside_its_format_is_refused_not_clipped) {
  const auto spec = analysis::load_spec(GetParam());
  analysis::reference_constants rc;
  rc.calibration[0].matrix(1, 2) = 1e6;
  try {
    (void)analysis::quantise(spec, rc);
    FAIL() << "accepted";
  } catch (const fixed::spec_error& e) {
    EXPECT_NE(std::string(e.what()).find("matrix[1][2]"), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(Shipped, FixedPipeline,
                         ::testing::Values("default-16", "low-power-12", "precise-24"),
                         [](const auto& p) { return magfx::test_support::gtest_name(p.param); });

}  // namespace
