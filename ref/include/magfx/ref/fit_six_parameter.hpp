// The paper's axis-aligned 6-parameter least-squares calibration, eq. 10-19.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "magfx/ref/fit.hpp"

namespace magfx::ref {

/// Solution of eq. 10-19, in raw units.
struct six_parameter_solution {
  /// X of eq. 10, x^2 = [x, y, z, -y^2, -z^2, 1] X, raw units; X1..X6 are X[0]..X[5].
  Eigen::Matrix<double, 6, 1> X = Eigen::Matrix<double, 6, 1>::Zero();
  vec3 offset = vec3::Zero();  ///< (x0, y0, z0) = (X1/2, X2/(2 X4), X3/(2 X5)), eq. 13-15.
  vec3 abc = vec3::Ones();    ///< (A, B, C), A = X6 + x0^2 + X4 y0^2 + X5 z0^2, B = A/X4, C = A/X5.
  vec3 scale = vec3::Ones();  ///< (SCx, SCy, SCz) = sqrt(A, B, C), eq. 18-19.
  double condition_number = 0;  ///< sigma_max / sigma_min of the centred, scaled 6-column H.
};

/// Eq. 10-19 exactly as written, on all samples at once (no checks; see fit_six_parameter).
///
/// Solved on centred and scaled data u = (m - c) / s (c the mean, s the RMS distance from it):
/// the substitution maps the model x^2 = H X onto itself and multiplies every residual by s^2,
/// so the least-squares minimiser is exactly the paper's X (mapped back to raw units), but found
/// by column-pivoting Householder QR instead of (H^T H)^-1 on raw counts.
/// Throws fit_error(not_an_ellipsoid) if X4, X5 or A is not positive (no real SC).
six_parameter_solution solve_six_parameter(const std::vector<vec3>& raw);

/// fit() for fit_method::six_parameter: the checks of fit(), then offset (x0, y0, z0),
/// matrix = R diag(1/SC), field_radius R = (SCx SCy SCz)^(1/3) (so det(matrix) = 1).
fit_result fit_six_parameter(const std::vector<vec3>& raw, const fit_options& options = {});

}  // namespace magfx::ref
