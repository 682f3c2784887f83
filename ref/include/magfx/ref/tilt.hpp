// Tilt compensation, the paper's eq. 5: rotate the calibrated body-axis field into the local level
// frame with pitch and roll, M2 = Rx(roll) Ry(pitch) M1.
//
//   vec3 m2 = tilt_compensate(cal.apply(raw), attitude_from_accel(accel));
//   double psi = heading_deg(m2);
#pragma once

#include "magfx/ref/attitude.hpp"
#include "magfx/ref/types.hpp"

namespace magfx::ref {

/// Eq. 5 written out as the paper prints it (rho = pitch, gamma = roll):
///   Mx2 =  Mx1 cos(rho) + Mz1 sin(rho)
///   My2 =  Mx1 sin(gamma) sin(rho) + My1 cos(gamma) - Mz1 sin(gamma) cos(rho)
///   Mz2 = -Mx1 cos(gamma) sin(rho) + My1 sin(gamma) + Mz1 cos(gamma) cos(rho)
/// Equal to tilt_rotation(attitude) * m1 to rounding.
vec3 tilt_compensate(const vec3& m1, const attitude_angles& attitude);

}  // namespace magfx::ref
