// Recorded samples as vectors and attitudes.
#include "magfx/ref/recording.hpp"

namespace magfx::ref {

vec3 recorded_sample::mag_vector() const {
  return {static_cast<double>(mag[0]), static_cast<double>(mag[1]), static_cast<double>(mag[2])};
}

vec3 recorded_sample::accel_g(double counts_per_g) const {
  if (!has_accel) return vec3::Zero();
  return vec3(static_cast<double>(accel[0]), static_cast<double>(accel[1]),
              static_cast<double>(accel[2])) /
         counts_per_g;
}

attitude_angles recording::attitude(std::size_t i) const {
  const recorded_sample& s = samples.at(i);
  return s.has_accel ? attitude_from_accel(s.accel_g(accel_counts_per_g)) : attitude_angles{};
}

std::vector<vec3> recording::mag_vectors() const {
  std::vector<vec3> out;
  out.reserve(samples.size());
  for (const recorded_sample& s : samples) out.push_back(s.mag_vector());
  return out;
}

}  // namespace magfx::ref
