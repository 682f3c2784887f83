// Seeded magnetometer + accelerometer simulator with known truth: Earth field, attitude sequences,
// a sensor model (hard iron, symmetric soft iron, misalignment, per-axis scale, noise, N-bit ADC).
//
//   earth_field earth{50.0, 60.0, 3.0};                       // 50 uT, dip 60 deg, declination +3
//   sensor_model sensor = random_sensor(random_sensor_spec{}, earth, seed);   // or fill it by hand
//   sensor_simulator sim(earth, sensor, seed);
//   sim_run run = sim.run(random_rotations(2000, seed + 1));
//   // run.samples[i].raw: counts; .accel: specific force in g; .truth: pose; run.calibration:
//   // the calibration that exactly inverts the sensor model (noise and quantisation aside).
//
// Sensor model, per sample, with b the true field in body axes (field units):
//   analog = diag(scale) * soft_iron * misalignment * b + hard_iron + noise      (field units)
//   raw    = clip(round_half_even(analog / lsb))       lsb = full_scale / 2^(N-1), N = adc_bits
// so the true calibration (eq. 7, docs/conventions.md normalisation) is
//   offset = hard_iron / lsb,  matrix = misalignment^T soft_iron^-1 diag(scale)^-1,
//   field_radius = strength / lsb,  and matrix * (raw - offset) = b / lsb (+ noise).
// A sphere fit sees only matrix^T matrix, so it recovers this matrix up to the rotation factor of
// its polar decomposition (unobservable_rotation; fit_equivalent_calibration is what it can find).
// With adc_bits = 0 there is no quantisation and lsb = 1 (raw readings in field units).
// The accelerometer reads the static specific force -g * gravity_body (no vehicle acceleration)
// plus optional Gaussian noise.
//
// Reproducibility: std::mt19937_64 is fully specified by the standard, but the std distributions
// are not, so uniform and Gaussian variates are derived here by fixed formulas (53-bit uniforms,
// Box-Muller): the same seed gives the same samples with any standard library.
#pragma once

#include <cstddef>
#include <cstdint>
#include <random>
#include <span>
#include <vector>

#include "magfx/ref/attitude.hpp"
#include "magfx/ref/calibration.hpp"
#include "magfx/ref/types.hpp"

namespace magfx::ref {

/// The geomagnetic field at the site.
struct earth_field {
  double strength = 50.0;         ///< |B| in field units (e.g. microtesla), > 0
  double inclination_deg = 60.0;  ///< dip below the horizontal, positive down (northern hemisphere)
  double declination_deg = 0.0;   ///< magnetic north east of true north: true = magnetic + decl.
  /// Field in the magnetic-north local level frame (x magnetic north, y east, z down): (H, 0, V).
  vec3 level_magnetic() const;
};

/// The magnetometer's errors (see the file comment for the exact formula).
struct sensor_model {
  vec3 hard_iron = vec3::Zero();         ///< field units, sensor axes
  mat3 soft_iron = mat3::Identity();     ///< symmetric positive definite, dimensionless
  mat3 misalignment = mat3::Identity();  ///< proper rotation, body axes -> sensor axes
  vec3 scale = vec3::Ones();             ///< per-axis gain, > 0
  double noise_sd = 0.0;                 ///< Gaussian noise per axis, field units, before the ADC
  int adc_bits = 0;                      ///< 0: no ADC; else 2..31-bit signed counts
  double full_scale = 0.0;               ///< field units that map to 2^(N-1) counts (adc_bits > 0)
  double accel_noise_sd = 0.0;           ///< Gaussian accelerometer noise per axis, in g

  /// Field units per count (1 when adc_bits == 0).
  double lsb() const;
  /// Throws std::invalid_argument naming the field if the model is not physical.
  void validate() const;
  /// The calibration that inverts this model for `earth` (file comment).
  sensor_calibration true_calibration(const earth_field& earth) const;
  /// Q of the polar decomposition MR = Q P of the true matrix: the rotation no sphere fit can
  /// see. It is the identity only if misalignment = I and soft_iron commutes with diag(scale)
  /// (e.g. equal scales); otherwise even an unrotated sensor has a non-symmetric MR.
  mat3 unobservable_rotation() const;
  /// The truth as a sphere fit sees it: true_calibration with MR replaced by its symmetric factor
  /// P = Q^T MR (what every magfx fit returns, docs: calibration.hpp).
  sensor_calibration fit_equivalent_calibration(const earth_field& earth) const;
};

/// Ranges for random_sensor, as fractions of the field strength where not stated.
struct random_sensor_spec {
  double max_offset_frac = 0.3;       ///< hard iron per axis uniform in +-this * strength
  double max_soft_offdiag = 0.1;      ///< soft-iron off-diagonals uniform in +-this (diagonal 1)
  double max_scale_dev = 0.1;         ///< scale per axis uniform in 1 +- this
  double max_misalignment_deg = 2.0;  ///< rotation about a random axis, angle uniform up to this
  double noise_frac = 0.005;          ///< noise_sd = this * strength
  int adc_bits = 16;                  ///< 0 for none
  double full_scale_frac = 2.5;       ///< full_scale = this * strength (no clipping at defaults)
  double accel_noise_sd = 0.0;        ///< in g
};

/// A random sensor_model within `spec` (seeded, reproducible).
sensor_model random_sensor(const random_sensor_spec& spec, const earth_field& earth,
                           std::uint64_t seed);

/// One simulated sample and its truth.
struct sim_sample {
  vec3 raw;                     ///< magnetometer reading, counts (field units if adc_bits == 0)
  vec3 accel;                   ///< accelerometer specific force, g, body axes
  body_pose truth;              ///< magnetic heading and attitude, radians
  double magnetic_heading_deg;  ///< truth.heading in [0, 360)
  double true_heading_deg;      ///< magnetic + declination in [0, 360)
  vec3 body_field;              ///< the true field in body axes, field units
  bool clipped = false;         ///< an axis hit the ADC limit
};

/// A simulated run: samples, the true calibration, and the ADC clip count.
struct sim_run {
  std::vector<sim_sample> samples;
  sensor_calibration calibration;  ///< sensor_model::true_calibration
  std::size_t clipped_samples = 0;
  std::uint64_t seed = 0;
};

/// The simulator: owns the seeded generator; every call draws from it in order.
class sensor_simulator {
 public:
  /// Throws std::invalid_argument if the sensor model or the field is not physical.
  sensor_simulator(const earth_field& earth, const sensor_model& sensor, std::uint64_t seed);
  /// One sample at `pose` (draws noise).
  sim_sample sample(const body_pose& pose);
  /// One sample per pose, in order.
  sim_run run(std::span<const body_pose> poses);

  const earth_field& earth() const { return earth_; }
  const sensor_model& sensor() const { return sensor_; }
  std::uint64_t seed() const { return seed_; }

 private:
  earth_field earth_;
  sensor_model sensor_;
  std::uint64_t seed_;
  std::mt19937_64 rng_;
};

/// Uniform variate in [0, 1) from the top 53 bits of one draw.
double uniform01(std::mt19937_64& rng);
/// Standard normal variate (Box-Muller, two draws).
double gaussian(std::mt19937_64& rng);

/// n rotations uniform on SO(3) (Shoemake's random quaternion), as poses.
std::vector<body_pose> random_rotations(std::size_t n, std::uint64_t seed);
/// n poses on a deterministic full-sphere spiral: heading turns `turns` times while pitch runs
/// once from -180 to +180 degrees and roll swings +-30 degrees, so the body field covers the
/// sphere.
std::vector<body_pose> spiral_rotations(std::size_t n, double turns = 8.0);
/// The classic 8-heading swing: magnetic headings 0, 45, ..., 315 degrees at `attitude`,
/// `per_heading` samples each.
std::vector<body_pose> swing_8(const attitude_angles& attitude = {}, std::size_t per_heading = 1);
/// n poses of level flight: heading turns `turns` times, roll = roll_amp sin(2 pi 5 t),
/// pitch = pitch_amp sin(2 pi 3 t) for t in [0, 1); amplitudes in radians.
std::vector<body_pose> level_flight(std::size_t n, double roll_amp, double pitch_amp,
                                    double turns = 1.0);

}  // namespace magfx::ref
