// The calibration model of eq. 7 (M1 = MR (M - MR0)) and its decomposition.
#pragma once

#include "magfx/ref/types.hpp"

namespace magfx::ref {

/// Eq. 7 of the paper: M1 = MR (M - MR0).
///
/// Normalisation (docs/conventions.md): `offset` (MR0, hard iron) is in raw units; `matrix` (MR)
/// maps a centred reading onto a sphere of radius `field_radius`, also in raw units. The fits
/// fix the remaining freedom by det(MR) = 1, so MR is close to the identity and field_radius is
/// the geometric mean of the ellipsoid's semi-axes. The paper's unit-sphere form is
/// MR / field_radius.
struct sensor_calibration {
  vec3 offset = vec3::Zero();      ///< MR0: hard-iron offset, raw units.
  mat3 matrix = mat3::Identity();  ///< MR: maps centred readings onto the sphere, det = 1.
  double field_radius = 1.0;       ///< Radius of that sphere, raw units.

  /// Calibrated reading M1 = MR (raw - MR0), raw units.
  vec3 apply(const vec3& raw) const { return matrix * (raw - offset); }
  /// Calibrated reading on the unit sphere: MR (raw - MR0) / field_radius.
  vec3 apply_unit(const vec3& raw) const { return apply(raw) / field_radius; }
};

/// MR written as the product of eq. 7, MR = rotation * symmetric, symmetric = diag(scale) *
/// soft_iron.
///
/// What is identifiable: a sphere fit sees only MR^T MR (a rotation Q of the calibrated frame
/// leaves every |MR (M - MR0)| unchanged), so `rotation` (the misalignment Mm, the rotation factor
/// of the polar decomposition MR = Q P) cannot be measured from magnetometer data alone; every
/// fit in magfx returns the symmetric solution, for which it is the identity, equal to the truth
/// up to that rotation. The symmetric positive definite factor P is identifiable; it is split as
/// P = diag(P_11, P_22, P_33) * S, with `scale` the diagonal (the paper's diag(1/SC) up to the
/// det normalisation) and `soft_iron` S = diag(scale)^-1 P, which has a unit diagonal and carries
/// the cross-axis (soft-iron) coupling.
struct calibration_decomposition {
  mat3 rotation = mat3::Identity();   ///< Q: proper rotation (det +1), the misalignment.
  mat3 symmetric = mat3::Identity();  ///< P = Q^T MR: symmetric positive definite.
  vec3 scale = vec3::Ones();          ///< Diagonal of P.
  mat3 soft_iron = mat3::Identity();  ///< diag(scale)^-1 P: unit diagonal.
  vec3 semi_axes = vec3::Ones();  ///< Ellipsoid semi-axes R / sigma_i, largest first (raw units).
};

/// Polar decomposition of calibration.matrix (via SVD) split as described above.
/// Throws std::invalid_argument if the matrix is not finite, singular or a reflection.
calibration_decomposition decompose(const sensor_calibration& calibration);

/// Symmetric positive definite square root of a symmetric positive definite matrix.
/// Throws std::invalid_argument if `m` is not symmetric positive definite.
mat3 symmetric_sqrt(const mat3& m);

}  // namespace magfx::ref
