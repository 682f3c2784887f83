// Unit tests of the dual-sensor combination: an equal-and-opposite disturbance cancels, a same-sign
// one does not.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "magfx/ref/dual_sensor.hpp"
#include "magfx/ref/heading.hpp"
#include "magfx/ref/simulator.hpp"
#include "magfx/ref/tilt.hpp"
#include "support/seed.hpp"

using namespace magfx::ref;

namespace {
std::uint64_t seed() {
  return magfx::test_support::test_seed(99);
}
const earth_field earth{50.0, 60.0, 0.0};
const vec3 disturbance(4.0, -3.0, 2.0);  // body axes, field units, as seen by sensor 1
const mat3 mount2 = rot_z(std::numbers::pi) * rot_x(0.1);  // sensor 2 axes -> body axes

double error_deg(const vec3& m1, const body_pose& p) {
  return std::abs(
      wrap_deg_signed(heading_deg(tilt_compensate(m1, p.attitude)) - rad2deg(p.heading)));
}
}  // namespace

TEST(dual_sensor, equal_and_opposite_disturbance_cancels) {
  const auto s = seed();
  const dual_sensor dual{mount2};
  double worst_single = 0.0, worst_dual = 0.0;
  for (const body_pose& p : random_rotations(500, s)) {
    if (std::abs(std::cos(p.attitude.roll)) < 1e-2) continue;
    const vec3 b = body_to_level(p).transpose() * earth.level_magnetic();
    const vec3 m1 = b + disturbance;                         // sensor 1, body axes
    const vec3 m2 = mount2.transpose() * (b - disturbance);  // sensor 2, its own axes
    const vec3 c = dual.combine(m1, m2);
    EXPECT_LT((c - b).norm(), 1e-12);
    EXPECT_LT((dual.disturbance(m1, m2) - disturbance).norm(), 1e-12);
    worst_single = std::max(worst_single, error_deg(m1, p));
    worst_dual = std::max(worst_dual, error_deg(c, p));
  }
  std::printf("worst heading error: one sensor %.3f deg, dual %.2e deg\n", worst_single,
              worst_dual);
  EXPECT_GT(worst_single, 5.0);
  EXPECT_LT(worst_dual, 1e-8);
}

// The limitation: the same disturbance on both sensors passes through the mean unchanged.
TEST(dual_sensor, same_sign_disturbance_is_not_cancelled) {
  const auto s = seed();
  const dual_sensor dual{mount2};
  for (const body_pose& p : random_rotations(200, s)) {
    const vec3 b = body_to_level(p).transpose() * earth.level_magnetic();
    const vec3 m1 = b + disturbance;
    const vec3 m2 = mount2.transpose() * (b + disturbance);
    const vec3 c = dual.combine(m1, m2);
    EXPECT_LT((c - m1).norm(), 1e-12);                  // identical to one sensor alone
    EXPECT_LT(dual.disturbance(m1, m2).norm(), 1e-12);  // and invisible in the half-difference
  }
}

// Through the simulator: two sensors whose hard iron (left uncalibrated) is equal and opposite in
// body axes; the combined calibrated field is the true one.
TEST(dual_sensor, cancels_simulated_opposite_hard_iron) {
  const auto s = seed();
  sensor_model s1, s2;
  s2.misalignment = mount2.transpose();  // body -> sensor-2 axes
  s1.hard_iron = disturbance;
  s2.hard_iron = s2.misalignment * -disturbance;
  sensor_simulator sim1(earth, s1, s), sim2(earth, s2, s + 1);
  const auto poses = random_rotations(100, s + 2);
  const sim_run r1 = sim1.run(poses), r2 = sim2.run(poses);
  const dual_sensor dual{mount2};
  for (std::size_t i = 0; i < poses.size(); ++i) {
    // Otherwise ideal sensors: the raw reading is the body field plus the disturbance.
    const vec3 c = dual.combine(r1.samples[i].raw, r2.samples[i].raw);
    EXPECT_LT((c - r1.samples[i].body_field).norm(), 1e-12);
  }
}
