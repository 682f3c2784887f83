// Attitude of the vehicle: pitch and roll (radians) in the project's Z-X-Y convention,
// rotation matrices, conversion from aerospace Z-Y-X angles, and pitch/roll from an accelerometer
// vector.
//
//   attitude_angles a = attitude_from_accel(vec3(0.0, 0.5, -0.8));  // specific force, any unit
//   mat3 r = body_to_level(a, heading_rad);                   // R = Rz(psi) Rx(roll) Ry(pitch)
//
// Conventions (docs/conventions.md): body axes x forward, y right, z down; pitch positive nose up
// (about body y), roll positive right wing down (about body x); the body-to-local-level rotation is
// R = Rz(psi) Rx(gamma) Ry(rho), as the paper's eq. 5 is written. Roll is in [-90, 90] degrees,
// pitch in (-180, 180]; at roll = +-90 degrees pitch and heading are not separable (gimbal lock).
#pragma once

#include "magfx/ref/types.hpp"

namespace magfx::ref {

/// Pitch (rho) and roll (gamma) in radians, Z-X-Y convention (see file comment).
struct attitude_angles {
  double pitch = 0.0;  ///< rho, positive nose up
  double roll = 0.0;   ///< gamma, positive right wing down
};

/// Full orientation: magnetic heading psi (radians, clockwise from north seen from above) and tilt.
struct body_pose {
  double heading = 0.0;  ///< psi, radians
  attitude_angles attitude;
};

/// Right-handed elementary rotations (docs/conventions.md).
mat3 rot_x(double angle);
mat3 rot_y(double angle);
mat3 rot_z(double angle);

/// Rx(roll) Ry(pitch): the tilt part of the body-to-level rotation; eq. 5 is M2 = tilt_rotation *
/// M1.
mat3 tilt_rotation(const attitude_angles& attitude);

/// R = Rz(heading) Rx(roll) Ry(pitch): body axes to the local level frame (x north, y east, z
/// down).
mat3 body_to_level(const body_pose& pose);

/// Inverse of body_to_level for a proper rotation: heading in (-pi, pi], roll in [-pi/2, pi/2],
/// pitch in (-pi, pi]. Throws std::invalid_argument if `r` is not a rotation (|R^T R - I| > 1e-9).
body_pose pose_from_rotation(const mat3& r);

/// Aerospace Z-Y-X rotation Rz(yaw) Ry(pitch) Rx(roll) (what most AHRS units report), radians.
mat3 rotation_zyx(double yaw, double pitch, double roll);

/// The same physical orientation as aerospace Z-Y-X (yaw, pitch, roll), in this project's Z-X-Y
/// convention. The two agree when either tilt angle is zero.
body_pose pose_from_zyx(double yaw, double pitch, double roll);

/// Tilt only: aerospace Z-Y-X (pitch, roll) to this convention. The tilt does not depend on yaw.
attitude_angles attitude_from_zyx(double pitch, double roll);

/// Unit gravity direction in body axes: (-sin rho cos gamma, sin gamma, cos rho cos gamma).
vec3 gravity_body(const attitude_angles& attitude);

/// What an ideal accelerometer reads at rest (specific force, -g * gravity_body), in units of g.
vec3 accel_at_rest(const attitude_angles& attitude, double g = 1.0);

/// Pitch and roll from an accelerometer's specific force f (any unit; vehicle unaccelerated):
/// with g_b = -f/|f|, roll = atan2(g_by, hypot(g_bx, g_bz)), pitch = atan2(-g_bx, g_bz).
/// Throws std::invalid_argument for a zero, NaN or infinite vector.
attitude_angles attitude_from_accel(const vec3& specific_force);

/// Degrees to radians and back.
constexpr double deg2rad(double deg) {
  return deg * 0.017453292519943295769;
}
constexpr double rad2deg(double rad) {
  return rad * 57.295779513082320877;
}

}  // namespace magfx::ref
