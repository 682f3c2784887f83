// Dual-sensor mean and half-difference.
#include "magfx/ref/dual_sensor.hpp"

namespace magfx::ref {

Vec3 DualSensor::combine(const Vec3& m1, const Vec3& m2) const {
  return 0.5 * (m1 + mount2 * m2);
}

Vec3 DualSensor::disturbance(const Vec3& m1, const Vec3& m2) const {
  return 0.5 * (m1 - mount2 * m2);
}

}  // namespace magfx::ref
