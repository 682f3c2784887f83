// End-to-end tests of the reference pipeline on simulated data with known truth: simulator ->
// calibration fit -> eq. 5 -> eq. 6 -> eq. 4 + declination.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "magfx/ref/fit.hpp"
#include "magfx/ref/heading.hpp"
#include "magfx/ref/heading_pipeline.hpp"
#include "magfx/ref/simulator.hpp"
#include "magfx/ref/tilt.hpp"
#include "support/seed.hpp"

using namespace magfx::ref;

namespace {
std::uint64_t seed() {
  return magfx::test_support::test_seed(2013);
}
const earth_field earth{50.0, 60.0, 4.0};

// RMS heading error (degrees) of `cal` over noise-free samples of `sensor` at random attitudes
// away from gimbal lock (|roll| < 80 deg).
double rms_heading_error(const sensor_calibration& cal, sensor_model sensor, std::uint64_t s) {
  sensor.noise_sd = 0.0;
  sensor_simulator sim(earth, sensor, s);
  pipeline_config cfg;
  cfg.calibration = cal;
  cfg.declination_deg = earth.declination_deg;
  const heading_pipeline p(cfg);
  double ss = 0.0;
  int n = 0;
  for (const body_pose& pose : random_rotations(2000, s)) {
    if (std::abs(pose.attitude.roll) > deg2rad(80.0)) continue;
    const sim_sample x = sim.sample(pose);
    const double e =
        wrap_deg_signed(p.run_accel(x.raw, x.accel).true_heading_deg - x.true_heading_deg);
    ss += e * e;
    ++n;
  }
  return std::sqrt(ss / n);
}
}  // namespace

TEST(heading_pipeline, stages_match_the_individual_functions) {
  const auto s = seed();
  const sensor_model sensor = random_sensor(random_sensor_spec{}, earth, s);
  sensor_simulator sim(earth, sensor, s);
  pipeline_config cfg{
      sensor.true_calibration(earth), {1.0, -0.5, 0.3, 0.2, -0.1}, earth.declination_deg, {}};
  const heading_pipeline p(cfg);
  for (const body_pose& pose : random_rotations(200, s + 1)) {
    const sim_sample x = sim.sample(pose);
    const stage_outputs o = p.run(x.raw, pose.attitude);
    EXPECT_EQ(o.calibrated, cfg.calibration.apply(x.raw));
    EXPECT_EQ(o.level, tilt_compensate(o.calibrated, pose.attitude));
    EXPECT_EQ(o.compass_heading_deg, heading_deg(o.level));
    EXPECT_EQ(o.magnetic_heading_deg, cfg.deviation.apply(o.compass_heading_deg));
    EXPECT_EQ(o.true_heading_deg, wrap_deg(o.magnetic_heading_deg + cfg.declination_deg));
  }
}

// With the true calibration only the ADC's 16-bit rounding remains: the heading error is a few
// lsb over the horizontal field, ~ (0.5 lsb / H) rad = 0.5 * 2.5 F / 2^15 / (F cos 60) = 4.4e-3
// deg.
TEST(heading_pipeline, true_calibration_gives_the_true_heading) {
  const auto s = seed();
  random_sensor_spec spec;
  const sensor_model sensor = random_sensor(spec, earth, s);
  const double rms = rms_heading_error(sensor.true_calibration(earth), sensor, s + 1);
  std::printf("true calibration: heading error %.5f deg RMS\n", rms);
  EXPECT_LT(rms, 0.01);
}

// The case: offsets up to +-30 % of the field, soft-iron off-diagonals up to 0.1, noise
// 0.5 % of the field, 16-bit counts (no scale error or misalignment: the true MR is then symmetric
// and a sphere fit can match it with no rotation ambiguity). Fitted from 2000 noisy samples, the
// calibration is evaluated on noise-free ones, so the figure is the calibration's own error; the
// bound is 0.2 deg RMS.
TEST(heading_pipeline, full_fit_heading_error_is_within_0_2_deg_rms) {
  const auto s = seed();
  random_sensor_spec spec;
  spec.max_misalignment_deg = 0.0;
  spec.max_scale_dev = 0.0;
  for (std::uint64_t k = 0; k < 3; ++k) {
    const sensor_model sensor = random_sensor(spec, earth, s + 10 * k);
    ASSERT_LT((sensor.unobservable_rotation() - mat3::Identity()).norm(), 1e-12);
    sensor_simulator sim(earth, sensor, s + 10 * k + 1);
    const sim_run run = sim.run(random_rotations(2000, s + 10 * k + 2));
    std::vector<vec3> raw;
    for (const sim_sample& x : run.samples) raw.push_back(x.raw);
    const double full =
        rms_heading_error(fit(raw, fit_method::ellipsoid_lm).calibration, sensor, s + 3);
    const double six =
        rms_heading_error(fit(raw, fit_method::six_parameter).calibration, sensor, s + 3);
    std::printf(
        "sensor %llu: heading error full fit %.4f deg RMS, six-parameter fit %.3f deg RMS\n",
        static_cast<unsigned long long>(k), full, six);
    EXPECT_LT(full, 0.2);
    EXPECT_GT(six, 5.0 * full);  // the paper's fit cannot represent soft iron
  }
}

// With per-axis scale errors and misalignment the true MR = Q P is not symmetric: the fit finds P,
// and the heading is right once the unobservable rotation Q (from an attitude reference in
// practice, from the simulator's truth here) is applied.
TEST(heading_pipeline, full_fit_matches_truth_up_to_the_unobservable_rotation) {
  const auto s = seed();
  const sensor_model sensor = random_sensor(random_sensor_spec{}, earth, s);
  sensor_simulator sim(earth, sensor, s + 1);
  const sim_run run = sim.run(random_rotations(2000, s + 2));
  std::vector<vec3> raw;
  for (const sim_sample& x : run.samples) raw.push_back(x.raw);
  const sensor_calibration fitted = fit(raw, fit_method::ellipsoid_lm).calibration;
  sensor_calibration aligned = fitted;
  aligned.matrix = sensor.unobservable_rotation() * fitted.matrix;
  const double before = rms_heading_error(fitted, sensor, s + 3);
  const double after = rms_heading_error(aligned, sensor, s + 3);
  std::printf("random sensor: heading error %.3f deg RMS as fitted, %.4f deg RMS rotated by Q\n",
              before, after);
  EXPECT_LT(after, 0.2);
  const sensor_calibration eq = sensor.fit_equivalent_calibration(earth);
  EXPECT_LT((fitted.offset - eq.offset).norm(), 0.01 * eq.field_radius);
  // Same unit-sphere matrix MR / R (the split of scale between MR and R is a normalisation choice).
  EXPECT_LT(
      (fitted.matrix / fitted.field_radius - eq.matrix / eq.field_radius).norm() * eq.field_radius,
      0.01);
}

// Misalignment is invisible to a sphere fit: the heading error it leaves equals the rotation's
// effect, which only the true calibration (or an attitude reference) removes.
TEST(heading_pipeline, misalignment_is_not_recovered_by_a_sphere_fit) {
  const auto s = seed();
  sensor_model sensor;
  sensor.misalignment = rot_z(deg2rad(3.0));
  sensor_simulator sim(earth, sensor, s);
  const sim_run run = sim.run(random_rotations(2000, s + 1));
  std::vector<vec3> raw;
  for (const sim_sample& x : run.samples) raw.push_back(x.raw);
  const double fitted =
      rms_heading_error(fit(raw, fit_method::ellipsoid_lm).calibration, sensor, s + 2);
  const double truth = rms_heading_error(run.calibration, sensor, s + 2);
  std::printf("3 deg yaw misalignment: fitted %.3f deg RMS, true calibration %.5f deg RMS\n",
              fitted, truth);
  EXPECT_GT(fitted, 1.0);
  EXPECT_LT(truth, 1e-9);
}
