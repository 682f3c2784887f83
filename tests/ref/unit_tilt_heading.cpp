// Unit tests of tilt compensation (eq. 5) and heading (eq. 6) on known attitudes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "magfx/ref/heading.hpp"
#include "magfx/ref/simulator.hpp"
#include "magfx/ref/tilt.hpp"
#include "support/seed.hpp"

using namespace magfx::ref;

namespace {
std::uint64_t seed() {
  return magfx::test_support::test_seed(777);
}
const earth_field earth{48.0, 65.0, 0.0};

// The calibrated body-axis field a perfect sensor sees at `pose`.
vec3 body_field(double heading_deg_, double pitch_deg, double roll_deg) {
  const body_pose p{deg2rad(heading_deg_), {deg2rad(pitch_deg), deg2rad(roll_deg)}};
  return body_to_level(p).transpose() * earth.level_magnetic();
}

double heading_at(double h, double pitch, double roll) {
  return heading_deg(tilt_compensate(body_field(h, pitch, roll), {deg2rad(pitch), deg2rad(roll)}));
}
}  // namespace

TEST(TiltHeading, eq5_equals_the_rotation_rx_ry) {
  const auto s = seed();
  std::mt19937_64 rng(s);
  for (const body_pose& p : random_rotations(1000, s)) {
    const vec3 m(gaussian(rng), gaussian(rng), gaussian(rng));
    EXPECT_LT((tilt_compensate(m, p.attitude) - tilt_rotation(p.attitude) * m).norm(), 1e-14);
  }
}

TEST(TiltHeading, level_cardinal_headings_have_the_conventional_sign) {
  const double h = earth.level_magnetic().x();
  EXPECT_DOUBLE_EQ(heading_deg(vec3(h, 0.0, 1.0)), 0.0);     // north
  EXPECT_DOUBLE_EQ(heading_deg(vec3(0.0, -h, 1.0)), 90.0);   // east: My2 = -H
  EXPECT_DOUBLE_EQ(heading_deg(vec3(-h, 0.0, 1.0)), 180.0);  // south
  EXPECT_DOUBLE_EQ(heading_deg(vec3(0.0, h, 1.0)), 270.0);   // west
  for (double psi : {0.0, 90.0, 180.0, 270.0}) EXPECT_NEAR(heading_at(psi, 0, 0), psi, 1e-12);
}

TEST(TiltHeading, heading_is_quadrant_correct) {
  for (double psi : {30.0, 120.0, 210.0, 300.0, 359.5, 0.5})
    EXPECT_NEAR(heading_at(psi, 0, 0), psi, 1e-11) << psi;
}

TEST(TiltHeading, roll_only_is_compensated) {
  for (double psi : {0.0, 45.0, 90.0, 180.0, 270.0})
    for (double roll : {-60.0, -20.0, 15.0, 45.0, 80.0})
      EXPECT_NEAR(wrap_deg_signed(heading_at(psi, 0, roll) - psi), 0.0, 1e-10)
          << psi << " " << roll;
}

TEST(TiltHeading, pitch_only_is_compensated) {
  for (double psi : {0.0, 45.0, 90.0, 180.0, 270.0})
    for (double pitch : {-80.0, -30.0, 10.0, 60.0, 89.0})
      EXPECT_NEAR(wrap_deg_signed(heading_at(psi, pitch, 0) - psi), 0.0, 1e-10)
          << psi << " " << pitch;
}

TEST(TiltHeading, combined_pitch_and_roll_are_compensated) {
  const auto s = seed();
  for (const body_pose& p : random_rotations(2000, s)) {
    if (std::abs(std::cos(p.attitude.roll)) < 1e-3) continue;  // near gimbal lock
    const vec3 m1 = body_to_level(p).transpose() * earth.level_magnetic();
    const double psi = heading_deg(tilt_compensate(m1, p.attitude));
    EXPECT_NEAR(wrap_deg_signed(psi - rad2deg(p.heading)), 0.0, 1e-8);
  }
}

TEST(TiltHeading, uncompensated_heading_is_wrong_under_tilt) {
  // Without eq. 5, 30 degrees of roll at heading 90 with 65 degrees of dip is off by tens of
  // degrees.
  const vec3 m1 = body_field(90.0, 0.0, 30.0);
  EXPECT_GT(std::abs(wrap_deg_signed(heading_deg(m1) - 90.0)), 20.0);
}

TEST(TiltHeading, tilt_keeps_the_field_magnitude) {
  const vec3 m(3.0, -4.0, 12.0);
  EXPECT_NEAR(tilt_compensate(m, {0.7, -1.1}).norm(), 13.0, 1e-13);
}

TEST(TiltHeading, wrap_deg_lands_in_0_360) {
  EXPECT_EQ(wrap_deg(360.0), 0.0);
  EXPECT_EQ(wrap_deg(725.0), 5.0);
  EXPECT_EQ(wrap_deg(-90.0), 270.0);
  EXPECT_EQ(wrap_deg(-1e-20), 0.0);  // would round to 360
  EXPECT_FALSE(std::signbit(wrap_deg(-0.0)));
  EXPECT_TRUE(std::isnan(wrap_deg(NAN)));
  for (double x = -1000.0; x < 1000.0; x += 0.37) {
    const double w = wrap_deg(x);
    EXPECT_GE(w, 0.0);
    EXPECT_LT(w, 360.0);
  }
}

TEST(TiltHeading, wrap_deg_signed_lands_in_minus_180_180) {
  EXPECT_EQ(wrap_deg_signed(180.0), -180.0);
  EXPECT_EQ(wrap_deg_signed(359.0), -1.0);
  EXPECT_EQ(wrap_deg_signed(-181.0), 179.0);
}

TEST(TiltHeading, no_horizontal_field_gives_zero) {
  EXPECT_EQ(heading_deg(vec3(0.0, 0.0, 40.0)), 0.0);
  EXPECT_EQ(heading_deg(vec3(0.0, -0.0, 40.0)), 0.0);
}
