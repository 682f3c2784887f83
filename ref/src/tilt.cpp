// Eq. 5 tilt compensation, term by term as printed (later fixed-point stages mirror these terms).
#include "magfx/ref/tilt.hpp"

#include <cmath>

namespace magfx::ref {

vec3 tilt_compensate(const vec3& m1, const attitude_angles& a) {
  const double cr = std::cos(a.pitch), sr = std::sin(a.pitch);
  const double cg = std::cos(a.roll), sg = std::sin(a.roll);
  return {m1.x() * cr + m1.z() * sr, m1.x() * sg * sr + m1.y() * cg - m1.z() * sg * cr,
          -m1.x() * cg * sr + m1.y() * sg + m1.z() * cg * cr};
}

}  // namespace magfx::ref
