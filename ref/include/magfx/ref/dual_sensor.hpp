// Dual-sensor combination (the paper's two identical sensors): the vehicle's own disturbance acts
// on them with equal magnitude and opposite sign, so the mean of the two calibrated body-axis
// fields cancels it and their half-difference estimates it.
//
//   dual_sensor dual{rot_z(pi)};                      // sensor 2 mounted turned 180 deg about z
//   vec3 m1 = dual.combine(cal1.apply(raw1), cal2.apply(raw2));
//
// Limitation: a disturbance of the same sign on both sensors (e.g. a field source midway between
// them) passes through the mean unchanged; only the antisymmetric part cancels.
#pragma once

#include "magfx/ref/types.hpp"

namespace magfx::ref {

/// Two calibrated sensors; sensor 1's calibrated field is in body axes, sensor 2's in its own
/// axes, related to body axes by the known mounting rotation.
struct dual_sensor {
  mat3 mount2 = mat3::Identity();  ///< proper rotation: sensor-2 axes -> body axes
  /// (m1 + mount2 * m2) / 2: the body-axis field with the antisymmetric disturbance cancelled.
  vec3 combine(const vec3& m1_body, const vec3& m2_sensor) const;
  /// (m1 - mount2 * m2) / 2: the disturbance as seen by sensor 1, in body axes.
  vec3 disturbance(const vec3& m1_body, const vec3& m2_sensor) const;
};

}  // namespace magfx::ref
