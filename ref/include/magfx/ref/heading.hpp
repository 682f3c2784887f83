// Heading from the tilt-compensated field, eq. 6 (quadrant-correct atan2), and angle wrapping.
//
//   double psi = heading_deg(tilt_compensate(m1, attitude));   // [0, 360), clockwise from north
//
// Convention (docs/conventions.md): psi = atan2(-My2, Mx2); a level vehicle heading psi reads
// M2 = (H cos psi, -H sin psi, V), so east (psi = 90) has My2 = -H.
#pragma once

#include "magfx/ref/types.hpp"

namespace magfx::ref {

/// Wrap degrees into [0, 360) (never returns 360 or -0). NaN stays NaN.
double wrap_deg(double deg);

/// Wrap degrees into [-180, 180): the signed difference of two headings is wrap_deg_signed(a - b).
double wrap_deg_signed(double deg);

/// Eq. 6: heading in degrees, [0, 360), from the tilt-compensated field M2 (only x and y are used).
/// With no horizontal component (Mx2 = My2 = 0) the heading is undefined; this returns 0.
double heading_deg(const vec3& level_field);

}  // namespace magfx::ref
