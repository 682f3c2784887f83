// Full ellipsoid fit: 10-element algebraic quadric (NXP AN4246 eigen approach), symmetric MR.
#pragma once

#include <vector>

#include "magfx/ref/fit.hpp"

namespace magfx::ref {

/// fit() for fit_method::ellipsoid.
///
/// On centred, scaled samples u (fit()'s frame), minimises |D v| with |v| = 1, D's rows
/// [x^2, y^2, z^2, 2xy, 2xz, 2yz, x, y, z, 1]: v is the right singular vector of the smallest
/// singular value (Householder QR of D, then Jacobi SVD of the 10x10 factor; D^T D is never
/// formed). The quadric u^T Q u + b^T u + d = 0 is an ellipsoid iff Q is definite and
/// k = o^T Q o - d > 0 with centre o = -Q^-1 b / 2; then |W (u - o)| = 1 with W = sqrt(Q / k),
/// the symmetric square root, so MR is symmetric (the rotation ambiguity, see
/// calibration_decomposition). condition_number = sigma_1 / sigma_9 of D: how well the null vector
/// is separated from the rest.
fit_result fit_ellipsoid(const std::vector<vec3>& raw, const fit_options& options = {});

}  // namespace magfx::ref
