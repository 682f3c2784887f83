// End to end: simulated sensor -> full-sphere calibration fit -> eq. 7 -> tilt (eq. 5) -> heading
// (eq. 6); the heading error in level flight with roll and pitch, against the simulator's truth.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "magfx/ref/fit.hpp"
#include "magfx/ref/heading.hpp"
#include "magfx/ref/simulator.hpp"
#include "magfx/ref/tilt.hpp"
#include "support/seed.hpp"

namespace {

using namespace magfx::ref;

constexpr double deg = 3.14159265358979323846 / 180.0;

// RMS heading error (degrees) of a calibration fitted on a noisy full-sphere run of `sensor`, over
// a separate noise-free level-flight run (roll +-20, pitch +-15 degrees, two turns; 16-bit
// quantisation kept) with the true attitude.
double heading_rms_deg(const sensor_model& sensor, std::uint64_t seed, fit_method method) {
  const earth_field earth{50.0, 60.0, 0.0};
  sensor_simulator sim(earth, sensor, seed);
  std::vector<vec3> raw;
  for (const auto& s : sim.run(random_rotations(2000, seed + 1)).samples) raw.push_back(s.raw);
  const sensor_calibration cal = fit(raw, method).calibration;
  sensor_model quiet = sensor;  // the flight run without noise: what remains is the fit's error
  quiet.noise_sd = 0.0;
  sensor_simulator flight_sim(earth, quiet, seed + 100);
  const sim_run flight = flight_sim.run(level_flight(1000, 20 * deg, 15 * deg, 2.0));
  double ss = 0;
  for (const auto& s : flight.samples) {
    const double psi = heading_deg(tilt_compensate(cal.apply(s.raw), s.truth.attitude));
    const double e = wrap_deg_signed(psi - s.magnetic_heading_deg);
    ss += e * e;
  }
  return std::sqrt(ss / static_cast<double>(flight.samples.size()));
}

// The sensor (offsets up to 30 %, soft-iron off-diagonals up to 0.1, 0.5 % noise, 16-bit)
// without misalignment and with equal axis gains, so the true MR is symmetric: a sphere fit sees
// MR only up to a rotation and returns the symmetric solution (calibration_decomposition), so only
// a symmetric truth is recoverable from magnetometer data alone.
// Why the flight run is noise-free: 0.5 % noise of the total field, on a horizontal component of
// cos(60 deg) = 0.5 of it, is 0.005 / 0.5 rad = 0.57 deg per sample across the horizontal field,
// about 0.6 deg RMS of heading noise whatever the calibration (measured: 0.59 deg). The 0.2 deg
// bound is on what the calibration contributes: offset error ~2e-4 R and matrix error ~5e-4
// (unit_fit_simulated) rotate the horizontal field by at most ~1e-3 rad = 0.06 deg.
TEST(CalibratedHeading, full_fit_heading_error_at_most_0_2_deg_rms) {
  const std::uint64_t seed = magfx::test_support::test_seed(31);
  const earth_field earth{50.0, 60.0, 0.0};
  for (std::uint64_t k = 0; k < 3; ++k) {
    SCOPED_TRACE("seed " + std::to_string(seed + k));
    random_sensor_spec spec;
    spec.max_misalignment_deg = 0.0;
    spec.max_scale_dev = 0.0;
    const sensor_model sensor = random_sensor(spec, earth, seed + k);
    const double rms = heading_rms_deg(sensor, seed + k, fit_method::ellipsoid_lm);
    std::printf("seed %llu: calibrated heading error %.4f deg RMS\n",
                static_cast<unsigned long long>(seed) + k, rms);
    EXPECT_LE(rms, 0.2);
  }
}

// With the paper's six-parameter fit, soft iron leaves degrees of heading error.
TEST(CalibratedHeading, six_parameter_fit_heading_error_is_larger_with_soft_iron) {
  const std::uint64_t seed = magfx::test_support::test_seed(41);
  SCOPED_TRACE("seed " + std::to_string(seed));
  const earth_field earth{50.0, 60.0, 0.0};
  random_sensor_spec spec;
  spec.max_misalignment_deg = 0.0;
  spec.max_scale_dev = 0.0;
  const sensor_model sensor = random_sensor(spec, earth, seed);
  const double six = heading_rms_deg(sensor, seed, fit_method::six_parameter);
  const double full = heading_rms_deg(sensor, seed, fit_method::ellipsoid_lm);
  std::printf("six %.4f deg RMS, full %.4f deg RMS\n", six, full);
  EXPECT_GT(six, 2 * full);
}

}  // namespace
