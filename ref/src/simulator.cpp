// Seeded sensor simulator: attitude sequences, sensor model, true calibration.
#include "magfx/ref/simulator.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

#include "magfx/ref/heading.hpp"

namespace magfx::ref {

namespace {
constexpr double two_pi = 2.0 * std::numbers::pi;

[[noreturn]] void bad(const std::string& what) {
  throw std::invalid_argument("simulator: " + what);
}

std::string str(const vec3& v) {
  std::ostringstream os;
  os << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return os.str();
}
}  // namespace

vec3 earth_field::level_magnetic() const {
  const double inc = deg2rad(inclination_deg);
  return {strength * std::cos(inc), 0.0, strength * std::sin(inc)};
}

double sensor_model::lsb() const {
  return adc_bits == 0 ? 1.0 : full_scale / std::ldexp(1.0, adc_bits - 1);
}

void sensor_model::validate() const {
  if (!hard_iron.allFinite()) bad("hard_iron " + str(hard_iron) + " is not finite");
  if (!soft_iron.allFinite() || (soft_iron - soft_iron.transpose()).norm() > 1e-12)
    bad("soft_iron must be a finite symmetric matrix");
  if (Eigen::SelfAdjointEigenSolver<mat3>(soft_iron).eigenvalues().minCoeff() <= 0.0)
    bad("soft_iron must be positive definite");
  if (!misalignment.allFinite() ||
      (misalignment.transpose() * misalignment - mat3::Identity()).norm() > 1e-9 ||
      misalignment.determinant() <= 0.0)
    bad("misalignment must be a proper rotation matrix");
  if (!scale.allFinite() || scale.minCoeff() <= 0.0) bad("scale " + str(scale) + " must be > 0");
  if (!(noise_sd >= 0.0) || !std::isfinite(noise_sd))
    bad("noise_sd " + std::to_string(noise_sd) + " must be finite and >= 0");
  if (!(accel_noise_sd >= 0.0) || !std::isfinite(accel_noise_sd))
    bad("accel_noise_sd " + std::to_string(accel_noise_sd) + " must be finite and >= 0");
  if (adc_bits != 0 && (adc_bits < 2 || adc_bits > 31))
    bad("adc_bits " + std::to_string(adc_bits) + " must be 0 or 2..31");
  if (adc_bits != 0 && !(full_scale > 0.0 && std::isfinite(full_scale)))
    bad("full_scale " + std::to_string(full_scale) + " must be > 0 when adc_bits > 0");
}

sensor_calibration sensor_model::true_calibration(const earth_field& earth) const {
  const double q = lsb();
  sensor_calibration c;
  c.offset = hard_iron / q;
  c.matrix = misalignment.transpose() * soft_iron.inverse() * scale.cwiseInverse().asDiagonal();
  c.field_radius = earth.strength / q;
  return c;
}

mat3 sensor_model::unobservable_rotation() const {
  const sensor_calibration c = true_calibration(earth_field{});
  const Eigen::JacobiSVD<mat3> svd(c.matrix, Eigen::ComputeFullU | Eigen::ComputeFullV);
  return svd.matrixU() * svd.matrixV().transpose();
}

sensor_calibration sensor_model::fit_equivalent_calibration(const earth_field& earth) const {
  sensor_calibration c = true_calibration(earth);
  c.matrix = unobservable_rotation().transpose() * c.matrix;
  c.matrix = 0.5 * (c.matrix + c.matrix.transpose()).eval();  // symmetric to rounding
  return c;
}

double uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

double gaussian(std::mt19937_64& rng) {
  const double u1 = 1.0 - uniform01(rng);  // (0, 1]: log is finite
  const double u2 = uniform01(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(two_pi * u2);
}

sensor_model random_sensor(const random_sensor_spec& spec, const earth_field& earth,
                           std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  auto sym = [&](double half) { return half * (2.0 * uniform01(rng) - 1.0); };
  sensor_model s;
  for (int i = 0; i < 3; ++i) s.hard_iron[i] = sym(spec.max_offset_frac * earth.strength);
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j)
      s.soft_iron(i, j) = s.soft_iron(j, i) = sym(spec.max_soft_offdiag);
  for (int i = 0; i < 3; ++i) s.scale[i] = 1.0 + sym(spec.max_scale_dev);
  vec3 axis(gaussian(rng), gaussian(rng), gaussian(rng));
  if (axis.norm() == 0.0) axis = vec3::UnitZ();
  const double angle = deg2rad(spec.max_misalignment_deg) * uniform01(rng);
  s.misalignment = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  s.noise_sd = spec.noise_frac * earth.strength;
  s.adc_bits = spec.adc_bits;
  s.full_scale = spec.full_scale_frac * earth.strength;
  s.accel_noise_sd = spec.accel_noise_sd;
  s.validate();
  return s;
}

sensor_simulator::sensor_simulator(const earth_field& earth, const sensor_model& sensor,
                                   std::uint64_t seed)
    : earth_(earth), sensor_(sensor), seed_(seed), rng_(seed) {
  sensor_.validate();
  if (!(earth.strength > 0.0) || !std::isfinite(earth.strength))
    bad("field strength " + std::to_string(earth.strength) + " must be > 0");
  if (!(std::abs(earth.inclination_deg) <= 90.0))
    bad("inclination " + std::to_string(earth.inclination_deg) + " must be in [-90, 90] degrees");
  if (!std::isfinite(earth.declination_deg))
    bad("declination " + std::to_string(earth.declination_deg) + " must be finite");
}

sim_sample sensor_simulator::sample(const body_pose& pose) {
  sim_sample s;
  s.truth = pose;
  const mat3 r = body_to_level(pose);
  s.body_field = r.transpose() * earth_.level_magnetic();
  s.magnetic_heading_deg = wrap_deg(rad2deg(pose.heading));
  s.true_heading_deg = wrap_deg(s.magnetic_heading_deg + earth_.declination_deg);

  vec3 analog =
      sensor_.scale.asDiagonal() * (sensor_.soft_iron * (sensor_.misalignment * s.body_field));
  analog += sensor_.hard_iron;
  for (int i = 0; i < 3; ++i) analog[i] += sensor_.noise_sd * gaussian(rng_);
  if (sensor_.adc_bits == 0) {
    s.raw = analog;
  } else {
    const double top = std::ldexp(1.0, sensor_.adc_bits - 1);
    const double q = sensor_.lsb();
    for (int i = 0; i < 3; ++i) {
      double c = std::nearbyint(analog[i] / q);  // default rounding mode: half to even
      if (c > top - 1.0) {
        c = top - 1.0;
        s.clipped = true;
      }
      if (c < -top) {
        c = -top;
        s.clipped = true;
      }
      s.raw[i] = c;
    }
  }
  s.accel = accel_at_rest(pose.attitude);
  for (int i = 0; i < 3; ++i) s.accel[i] += sensor_.accel_noise_sd * gaussian(rng_);
  return s;
}

sim_run sensor_simulator::run(std::span<const body_pose> poses) {
  sim_run out;
  out.seed = seed_;
  out.calibration = sensor_.true_calibration(earth_);
  out.samples.reserve(poses.size());
  for (const body_pose& p : poses) {
    out.samples.push_back(sample(p));
    if (out.samples.back().clipped) ++out.clipped_samples;
  }
  return out;
}

std::vector<body_pose> random_rotations(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<body_pose> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double u1 = uniform01(rng), u2 = uniform01(rng), u3 = uniform01(rng);
    const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
    const Eigen::Quaterniond q(b * std::cos(two_pi * u3), a * std::sin(two_pi * u2),
                               a * std::cos(two_pi * u2), b * std::sin(two_pi * u3));
    out.push_back(pose_from_rotation(q.normalized().toRotationMatrix()));
  }
  return out;
}

std::vector<body_pose> spiral_rotations(std::size_t n, double turns) {
  std::vector<body_pose> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = n > 1 ? static_cast<double>(i) / static_cast<double>(n - 1) : 0.0;
    body_pose p;
    p.heading = two_pi * turns * t;
    p.attitude.pitch = std::numbers::pi * (2.0 * t - 1.0);
    p.attitude.roll = deg2rad(30.0) * std::sin(two_pi * 3.0 * t);
    out.push_back(p);
  }
  return out;
}

std::vector<body_pose> swing_8(const attitude_angles& attitude, std::size_t per_heading) {
  std::vector<body_pose> out;
  out.reserve(8 * per_heading);
  for (int k = 0; k < 8; ++k)
    for (std::size_t j = 0; j < per_heading; ++j) out.push_back({deg2rad(45.0 * k), attitude});
  return out;
}

std::vector<body_pose> level_flight(std::size_t n, double roll_amp, double pitch_amp,
                                    double turns) {
  std::vector<body_pose> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / static_cast<double>(n == 0 ? 1 : n);
    out.push_back(
        {two_pi * turns * t,
         {pitch_amp * std::sin(two_pi * 3.0 * t), roll_amp * std::sin(two_pi * 5.0 * t)}});
  }
  return out;
}

}  // namespace magfx::ref
