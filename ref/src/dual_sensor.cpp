// Dual-sensor mean and half-difference.
#include "magfx/ref/dual_sensor.hpp"

namespace magfx::ref {

vec3 dual_sensor::combine(const vec3& m1, const vec3& m2) const {
  return 0.5 * (m1 + mount2 * m2);
}

vec3 dual_sensor::disturbance(const vec3& m1, const vec3& m2) const {
  return 0.5 * (m1 - mount2 * m2);
}

}  // namespace magfx::ref
