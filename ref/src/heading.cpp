// Eq. 6 heading and angle wrapping.
#include "magfx/ref/heading.hpp"

#include <cmath>

#include "magfx/ref/attitude.hpp"

namespace magfx::ref {

double wrap_deg(double deg) {
  double r = std::fmod(deg, 360.0);
  if (r < 0.0) r += 360.0;
  if (r >= 360.0) r = 0.0;  // -tiny + 360 rounds to 360
  return r + 0.0;           // -0 -> +0
}

double wrap_deg_signed(double deg) {
  double r = wrap_deg(deg + 180.0) - 180.0;
  return r + 0.0;
}

double heading_deg(const vec3& m2) {
  if (m2.x() == 0.0 && m2.y() == 0.0) return 0.0;
  return wrap_deg(rad2deg(std::atan2(-m2.y(), m2.x())));
}

}  // namespace magfx::ref
