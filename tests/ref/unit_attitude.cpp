// Unit tests of attitude conventions and conversions (magfx/ref/attitude.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "magfx/ref/attitude.hpp"
#include "magfx/ref/attitude_io.hpp"
#include "magfx/ref/simulator.hpp"
#include "support/seed.hpp"

using namespace magfx::ref;

namespace {
std::uint64_t seed() {
  return magfx::test_support::test_seed(4242);
}
constexpr double pi = std::numbers::pi;
}  // namespace

TEST(attitude_angles, elementary_rotations_are_right_handed) {
  EXPECT_LT((rot_z(pi / 2) * vec3::UnitX() - vec3::UnitY()).norm(), 1e-15);
  EXPECT_LT((rot_x(pi / 2) * vec3::UnitY() - vec3::UnitZ()).norm(), 1e-15);
  EXPECT_LT((rot_y(pi / 2) * vec3::UnitZ() - vec3::UnitX()).norm(), 1e-15);
}

TEST(attitude_angles, pose_round_trips_through_rotation_matrix) {
  const auto s = seed();
  for (const body_pose& p : random_rotations(2000, s)) {
    const body_pose q = pose_from_rotation(body_to_level(p));
    EXPECT_NEAR(q.heading, p.heading, 1e-9);
    EXPECT_NEAR(q.attitude.pitch, p.attitude.pitch, 1e-9);
    EXPECT_NEAR(q.attitude.roll, p.attitude.roll, 1e-9);
    EXPECT_LE(std::abs(q.attitude.roll), pi / 2);
  }
}

TEST(attitude_angles, nose_up_pitch_raises_the_body_x_axis) {
  // Level frame z is down: the nose (body x) of a vehicle pitched up has a negative level z.
  const vec3 nose = body_to_level({0.0, {deg2rad(20.0), 0.0}}) * vec3::UnitX();
  EXPECT_NEAR(nose.z(), -std::sin(deg2rad(20.0)), 1e-15);
}

TEST(attitude_angles, right_wing_down_roll_lowers_the_body_y_axis) {
  const vec3 wing = body_to_level({0.0, {0.0, deg2rad(20.0)}}) * vec3::UnitY();
  EXPECT_NEAR(wing.z(), std::sin(deg2rad(20.0)), 1e-15);
}

TEST(attitude_angles, zyx_and_zxy_agree_when_one_tilt_angle_is_zero) {
  for (double a : {-1.2, -0.3, 0.4, 1.1}) {
    const attitude_angles p = attitude_from_zyx(a, 0.0);
    EXPECT_NEAR(p.pitch, a, 1e-12);
    EXPECT_NEAR(p.roll, 0.0, 1e-12);
    const attitude_angles r = attitude_from_zyx(0.0, a);
    EXPECT_NEAR(r.pitch, 0.0, 1e-12);
    EXPECT_NEAR(r.roll, a, 1e-12);
    const body_pose y = pose_from_zyx(0.7, a, 0.0);
    EXPECT_NEAR(y.heading, 0.7, 1e-12);
  }
}

TEST(attitude_angles, zyx_conversion_keeps_the_orientation) {
  const auto s = seed();
  std::mt19937_64 rng(s);
  for (int i = 0; i < 500; ++i) {
    const double yaw = pi * (2 * uniform01(rng) - 1), pitch = 0.49 * pi * (2 * uniform01(rng) - 1),
                 roll = pi * (2 * uniform01(rng) - 1);
    const body_pose p = pose_from_zyx(yaw, pitch, roll);
    EXPECT_LT((body_to_level(p) - rotation_zyx(yaw, pitch, roll)).norm(), 1e-12);
  }
  // Both angles non-zero: the conventions differ (here by more than a degree in each angle).
  const attitude_angles a = attitude_from_zyx(deg2rad(30.0), deg2rad(40.0));
  EXPECT_GT(std::abs(rad2deg(a.pitch) - 30.0), 1.0);
  EXPECT_GT(std::abs(rad2deg(a.roll) - 40.0), 1.0);
}

TEST(attitude_angles, accelerometer_reads_minus_one_g_on_z_when_level) {
  EXPECT_EQ(accel_at_rest({}), vec3(0.0, 0.0, -1.0));
  const vec3 up = accel_at_rest({deg2rad(30.0), 0.0});  // nose up: +x reads +g sin(pitch)
  EXPECT_NEAR(up.x(), 0.5, 1e-15);
  const vec3 rw = accel_at_rest({0.0, deg2rad(30.0)});  // right wing down: y reads -g sin(roll)
  EXPECT_NEAR(rw.y(), -0.5, 1e-15);
}

TEST(attitude_angles, accelerometer_pitch_roll_round_trips) {
  const auto s = seed();
  std::mt19937_64 rng(s);
  for (int i = 0; i < 2000; ++i) {
    const attitude_angles a{0.999 * pi * (2 * uniform01(rng) - 1),
                            0.499 * pi * (2 * uniform01(rng) - 1)};
    const double g = 0.1 + 20.0 * uniform01(rng);  // any unit: only the direction matters
    const attitude_angles b = attitude_from_accel(accel_at_rest(a, g));
    EXPECT_NEAR(b.pitch, a.pitch, 1e-12);
    EXPECT_NEAR(b.roll, a.roll, 1e-12);
  }
}

TEST(attitude_angles, accelerometer_gives_gravity_of_the_simulated_rotation) {
  const auto s = seed();
  for (const body_pose& p : random_rotations(500, s)) {
    const vec3 g_level =
        body_to_level(p) * gravity_body(attitude_from_accel(accel_at_rest(p.attitude)));
    EXPECT_LT((g_level - vec3::UnitZ()).norm(), 1e-12);
  }
}

TEST(attitude_angles, accelerometer_refuses_zero_nan_and_inf) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(attitude_from_accel(vec3::Zero()), std::invalid_argument);
  EXPECT_THROW(attitude_from_accel(vec3(nan, 0, -1)), std::invalid_argument);
  EXPECT_THROW(attitude_from_accel(vec3(0, inf, -1)), std::invalid_argument);
}

TEST(attitude_angles, pose_from_rotation_refuses_non_rotations) {
  EXPECT_THROW(pose_from_rotation(2.0 * mat3::Identity()), std::invalid_argument);
  EXPECT_THROW(pose_from_rotation(vec3(1, 1, -1).asDiagonal()), std::invalid_argument);
}

namespace {
std::string parse_error(const std::string& text) {
  std::istringstream in(text);
  try {
    parse_attitudes_deg(in, "att.txt");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST(AttitudeIo, reads_degrees_with_header_comments_and_commas) {
  std::istringstream in("pitch,roll\n# level\n0, 0\n\n30 -45  # banked\n");
  const std::vector<attitude_angles> a = parse_attitudes_deg(in, "att.txt");
  ASSERT_EQ(a.size(), 2u);
  EXPECT_DOUBLE_EQ(a[1].pitch, deg2rad(30.0));
  EXPECT_DOUBLE_EQ(a[1].roll, deg2rad(-45.0));
}

TEST(AttitudeIo, errors_name_file_line_and_field) {
  EXPECT_EQ(parse_error("1 2\n3\n"), "att.txt:2: expected 2 fields (pitch roll, degrees), found 1");
  EXPECT_EQ(parse_error("1 2\n3 x\n"), "att.txt:2: field 2: 'x': not a number");
  EXPECT_EQ(parse_error("1 2\nnan 1\n"), "att.txt:2: field 1: 'nan': not a finite number");
  EXPECT_EQ(parse_error(""), "att.txt: no attitudes (empty file)");
}
