// Attitude conversions: rotation matrices, Z-Y-X to Z-X-Y, pitch/roll from gravity.
#include "magfx/ref/attitude.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace magfx::ref {

mat3 rot_x(double a) {
  const double c = std::cos(a), s = std::sin(a);
  mat3 r;
  r << 1, 0, 0, 0, c, -s, 0, s, c;
  return r;
}

mat3 rot_y(double a) {
  const double c = std::cos(a), s = std::sin(a);
  mat3 r;
  r << c, 0, s, 0, 1, 0, -s, 0, c;
  return r;
}

mat3 rot_z(double a) {
  const double c = std::cos(a), s = std::sin(a);
  mat3 r;
  r << c, -s, 0, s, c, 0, 0, 0, 1;
  return r;
}

mat3 tilt_rotation(const attitude_angles& a) {
  return rot_x(a.roll) * rot_y(a.pitch);
}

mat3 body_to_level(const body_pose& p) {
  return rot_z(p.heading) * tilt_rotation(p.attitude);
}

body_pose pose_from_rotation(const mat3& r) {
  const double err = (r.transpose() * r - mat3::Identity()).norm();
  if (!(err <= 1e-9) || !(r.determinant() > 0.0)) {
    std::ostringstream os;
    os << "pose_from_rotation: not a proper rotation (|R^T R - I| = " << err
       << ", det = " << r.determinant() << ")";
    throw std::invalid_argument(os.str());
  }
  // R = Rz Rx Ry has third row (-cos g sin p, sin g, cos g cos p) and
  // R(0,1) = -sin psi cos g, R(1,1) = cos psi cos g.
  body_pose p;
  p.attitude.roll = std::asin(std::clamp(r(2, 1), -1.0, 1.0));
  p.attitude.pitch = std::atan2(-r(2, 0), r(2, 2));
  p.heading = std::atan2(-r(0, 1), r(1, 1));
  return p;
}

mat3 rotation_zyx(double yaw, double pitch, double roll) {
  return rot_z(yaw) * rot_y(pitch) * rot_x(roll);
}

body_pose pose_from_zyx(double yaw, double pitch, double roll) {
  return pose_from_rotation(rotation_zyx(yaw, pitch, roll));
}

attitude_angles attitude_from_zyx(double pitch, double roll) {
  return pose_from_zyx(0.0, pitch, roll).attitude;
}

vec3 gravity_body(const attitude_angles& a) {
  const double cg = std::cos(a.roll);
  return {-std::sin(a.pitch) * cg, std::sin(a.roll), std::cos(a.pitch) * cg};
}

vec3 accel_at_rest(const attitude_angles& a, double g) {
  return -g * gravity_body(a);
}

attitude_angles attitude_from_accel(const vec3& f) {
  const double n = f.norm();
  if (!std::isfinite(n) || !(n > 0.0)) {
    std::ostringstream os;
    os << "attitude_from_accel: accelerometer vector (" << f.x() << ", " << f.y() << ", " << f.z()
       << ") is zero or not finite";
    throw std::invalid_argument(os.str());
  }
  const vec3 g = -f / n;
  // + 0.0: a level reading gives -0 components in g; report +0 angles.
  return {std::atan2(-g.x(), g.z()) + 0.0, std::atan2(g.y(), std::hypot(g.x(), g.z())) + 0.0};
}

}  // namespace magfx::ref
