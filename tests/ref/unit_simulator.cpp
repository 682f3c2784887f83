// Unit tests of the seeded sensor simulator (magfx/ref/simulator.hpp).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "magfx/ref/heading.hpp"
#include "magfx/ref/simulator.hpp"
#include "support/seed.hpp"

using namespace magfx::ref;

namespace {
std::uint64_t seed() {
  return magfx::test_support::test_seed(20261213);
}
const earth_field earth{50.0, 60.0, 3.0};
}  // namespace

TEST(sensor_simulator, same_seed_gives_identical_samples) {
  const auto s = seed();
  const sensor_model sensor = random_sensor(random_sensor_spec{}, earth, s);
  const auto poses = random_rotations(200, s + 1);
  sensor_simulator a(earth, sensor, s), b(earth, sensor, s);
  const sim_run ra = a.run(poses), rb = b.run(poses);
  for (std::size_t i = 0; i < poses.size(); ++i)
    EXPECT_EQ(ra.samples[i].raw, rb.samples[i].raw) << i;
}

TEST(sensor_simulator, different_seeds_give_different_noise) {
  const auto s = seed();
  const sensor_model sensor = random_sensor(random_sensor_spec{}, earth, s);
  const auto poses = swing_8();
  sensor_simulator a(earth, sensor, s), b(earth, sensor, s + 1);
  const sim_run ra = a.run(poses), rb = b.run(poses);
  int differ = 0;
  for (std::size_t i = 0; i < poses.size(); ++i) differ += ra.samples[i].raw != rb.samples[i].raw;
  EXPECT_GT(differ, 4);
}

TEST(sensor_simulator, true_calibration_inverts_noise_free_model) {
  const auto s = seed();
  random_sensor_spec spec;
  spec.noise_frac = 0.0;
  spec.adc_bits = 0;
  const sensor_model sensor = random_sensor(spec, earth, s);
  sensor_simulator sim(earth, sensor, s);
  const sim_run run = sim.run(random_rotations(500, s + 1));
  EXPECT_DOUBLE_EQ(run.calibration.field_radius, earth.strength);
  for (const sim_sample& x : run.samples)
    EXPECT_LT((run.calibration.apply(x.raw) - x.body_field).norm(), 1e-12 * earth.strength);
}

// With an ADC, each axis is off by at most lsb/2 (round to nearest), so the calibrated field is off
// by at most ||MR||_2 * sqrt(3)/2 counts.
TEST(sensor_simulator, quantisation_error_is_within_half_an_lsb_per_axis) {
  const auto s = seed();
  random_sensor_spec spec;
  spec.noise_frac = 0.0;
  spec.adc_bits = 12;
  const sensor_model sensor = random_sensor(spec, earth, s);
  sensor_simulator sim(earth, sensor, s);
  const sim_run run = sim.run(random_rotations(2000, s + 1));
  ASSERT_EQ(run.clipped_samples, 0u);
  const double lsb = sensor.lsb();
  const double norm2 = Eigen::JacobiSVD<mat3>(run.calibration.matrix).singularValues()[0];
  double worst = 0.0;
  for (const sim_sample& x : run.samples) {
    for (int i = 0; i < 3; ++i) EXPECT_EQ(x.raw[i], std::nearbyint(x.raw[i]));
    worst = std::max(worst, (run.calibration.apply(x.raw) - x.body_field / lsb).norm());
  }
  EXPECT_LE(worst, norm2 * std::sqrt(3.0) / 2.0);
  EXPECT_GT(worst, 0.05);  // quantisation is really there
}

TEST(sensor_simulator, level_field_follows_heading_convention) {
  const auto s = seed();
  sensor_simulator sim(earth, sensor_model{}, s);
  const double h = earth.level_magnetic().x(), v = earth.level_magnetic().z();
  for (double psi_deg : {0.0, 90.0, 180.0, 270.0, 33.0}) {
    const sim_sample x = sim.sample({deg2rad(psi_deg), {}});
    const double p = deg2rad(psi_deg);
    EXPECT_NEAR(x.raw.x(), h * std::cos(p), 1e-12);
    EXPECT_NEAR(x.raw.y(), -h * std::sin(p), 1e-12);
    EXPECT_NEAR(x.raw.z(), v, 1e-12);
    EXPECT_NEAR(x.true_heading_deg, wrap_deg(psi_deg + earth.declination_deg), 1e-12);
    EXPECT_EQ(x.accel, vec3(0.0, 0.0, -1.0));
  }
  EXPECT_GT(v, 0.0);  // northern hemisphere: field points down (z down)
}

TEST(sensor_simulator, random_rotations_are_uniform_in_direction) {
  const auto s = seed();
  const std::size_t n = 20000;
  vec3 mean = vec3::Zero();
  for (const body_pose& p : random_rotations(n, s)) mean += body_to_level(p).col(0);
  mean /= static_cast<double>(n);
  // Each component of a uniform unit vector has variance 1/3: 5 standard errors.
  EXPECT_LT(mean.cwiseAbs().maxCoeff(), 5.0 * std::sqrt(1.0 / (3.0 * n)));
}

TEST(sensor_simulator, spiral_covers_every_octant_of_the_sphere) {
  sensor_simulator sim(earth, sensor_model{}, 1);
  int count[8] = {};
  for (const body_pose& p : spiral_rotations(2000)) {
    const vec3 b = sim.sample(p).body_field;
    ++count[(b.x() > 0) + 2 * (b.y() > 0) + 4 * (b.z() > 0)];
  }
  for (int c : count) EXPECT_GT(c, 2000 / 8 / 4);
}

TEST(sensor_simulator, swing_has_eight_headings_45_degrees_apart) {
  const auto poses = swing_8({0.1, -0.2}, 3);
  ASSERT_EQ(poses.size(), 24u);
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const std::size_t heading_index = i / 3;  // three poses per heading
    EXPECT_DOUBLE_EQ(poses[i].heading, deg2rad(45.0 * static_cast<double>(heading_index)));
    EXPECT_EQ(poses[i].attitude.pitch, 0.1);
    EXPECT_EQ(poses[i].attitude.roll, -0.2);
  }
}

TEST(sensor_simulator, level_flight_stays_within_amplitudes) {
  for (const body_pose& p : level_flight(1000, 0.3, 0.1)) {
    EXPECT_LE(std::abs(p.attitude.roll), 0.3);
    EXPECT_LE(std::abs(p.attitude.pitch), 0.1);
  }
}

TEST(sensor_simulator, clipping_is_reported_and_clamped) {
  sensor_model sensor;
  sensor.adc_bits = 8;
  sensor.full_scale = 40.0;  // a 50-unit field clips on an axis near its direction only
  sensor_simulator sim(earth, sensor, 7);
  const sim_run run = sim.run(random_rotations(500, 8));
  EXPECT_GT(run.clipped_samples, 0u);
  EXPECT_LT(run.clipped_samples, 500u);
  for (const sim_sample& x : run.samples) {
    EXPECT_LE(x.raw.maxCoeff(), 127.0);
    EXPECT_GE(x.raw.minCoeff(), -128.0);
  }
}

TEST(sensor_simulator, noise_has_the_requested_standard_deviation) {
  const auto s = seed();
  sensor_model sensor;
  sensor.noise_sd = 0.25;
  sensor.accel_noise_sd = 0.01;
  sensor_simulator sim(earth, sensor, s);
  const std::size_t n = 20000;
  double ss = 0.0, sa = 0.0;
  const body_pose pose{0.5, {0.2, 0.1}};
  for (std::size_t i = 0; i < n; ++i) {
    const sim_sample x = sim.sample(pose);
    ss += (x.raw - x.body_field).squaredNorm();
    sa += (x.accel - accel_at_rest(pose.attitude)).squaredNorm();
  }
  // Sample variance of 3n normal draws has relative sd sqrt(2/(3n)) ~ 0.6 %: allow 5 %.
  EXPECT_NEAR(std::sqrt(ss / (3.0 * n)), 0.25, 0.05 * 0.25);
  EXPECT_NEAR(std::sqrt(sa / (3.0 * n)), 0.01, 0.05 * 0.01);
}

TEST(sensor_simulator, refuses_unphysical_sensor_models) {
  sensor_model m;
  m.soft_iron(0, 1) = 0.2;  // not symmetric
  EXPECT_THROW(sensor_simulator(earth, m, 1), std::invalid_argument);
  m = sensor_model{};
  m.soft_iron = -mat3::Identity();
  EXPECT_THROW(sensor_simulator(earth, m, 1), std::invalid_argument);
  m = sensor_model{};
  m.misalignment = vec3(1, 1, -1).asDiagonal();  // a reflection
  EXPECT_THROW(sensor_simulator(earth, m, 1), std::invalid_argument);
  m = sensor_model{};
  m.adc_bits = 16;  // no full scale
  EXPECT_THROW(sensor_simulator(earth, m, 1), std::invalid_argument);
  m = sensor_model{};
  m.scale.x() = 0.0;
  EXPECT_THROW(sensor_simulator(earth, m, 1), std::invalid_argument);
  EXPECT_THROW(sensor_simulator(earth_field{-1.0, 60.0, 0.0}, sensor_model{}, 1),
               std::invalid_argument);
}

TEST(sensor_simulator, random_sensor_respects_its_ranges) {
  const auto s = seed();
  const random_sensor_spec spec;
  for (std::uint64_t k = 0; k < 50; ++k) {
    const sensor_model m = random_sensor(spec, earth, s + k);
    EXPECT_LE(m.hard_iron.cwiseAbs().maxCoeff(), spec.max_offset_frac * earth.strength);
    EXPECT_LE((m.soft_iron - mat3::Identity()).cwiseAbs().maxCoeff(), spec.max_soft_offdiag);
    EXPECT_LE((m.scale - vec3::Ones()).cwiseAbs().maxCoeff(), spec.max_scale_dev);
    const double angle = Eigen::AngleAxisd(m.misalignment).angle();
    EXPECT_LE(angle, deg2rad(spec.max_misalignment_deg) + 1e-12);
  }
}

TEST(sensor_simulator, fit_equivalent_calibration_is_symmetric_and_keeps_magnitudes) {
  const auto s = seed();
  random_sensor_spec spec;
  spec.noise_frac = 0.0;
  spec.adc_bits = 0;
  const sensor_model sensor = random_sensor(spec, earth, s);
  const sensor_calibration t = sensor.true_calibration(earth),
                           f = sensor.fit_equivalent_calibration(earth);
  EXPECT_LT((f.matrix - f.matrix.transpose()).norm(), 1e-14);
  EXPECT_LT((sensor.unobservable_rotation() * f.matrix - t.matrix).norm(), 1e-12);
  sensor_simulator sim(earth, sensor, s);
  for (const sim_sample& x : sim.run(random_rotations(100, s)).samples)
    EXPECT_NEAR(f.apply(x.raw).norm(), t.apply(x.raw).norm(), 1e-12);
}

TEST(sensor_simulator, unobservable_rotation_vanishes_only_without_misalignment_and_unequal_scale) {
  sensor_model m;
  m.soft_iron << 1.0, 0.08, -0.05, 0.08, 1.0, 0.03, -0.05, 0.03, 1.0;
  EXPECT_LT((m.unobservable_rotation() - mat3::Identity()).norm(), 1e-14);
  m.scale = vec3(1.1, 0.9, 1.0);  // scale after soft iron: MR is no longer symmetric
  EXPECT_GT((m.unobservable_rotation() - mat3::Identity()).norm(), 1e-3);
}
