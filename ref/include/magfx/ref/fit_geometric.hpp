// Geometric refinement (Levenberg-Marquardt on |MR (M - o)| - R) of an ellipsoid calibration.
#pragma once

#include <vector>

#include "magfx/ref/fit.hpp"

namespace magfx::ref {

/// Minimises sum_i (|W (u_i - o)| - 1)^2 over the offset o and the symmetric W (9 parameters),
/// u_i the centred, scaled samples, starting from the symmetric polar factor of `start`.
///
/// Each step solves [J; sqrt(lambda) diag(|J_k|)] d = [-r; 0] by Householder QR (no normal
/// equations). lambda starts at 1e-3, is divided by 10 after an accepted step (floor 1e-12) and
/// multiplied by 10 after a rejected one. Stopping rule: an accepted step lowering the cost by at
/// most lm_relative_tolerance * cost, or with |d| <= lm_relative_tolerance * (1 + |p|), or no step
/// lowering the cost for lambda up to 1e16 (a minimum to working precision). Throws
/// FitError(no_convergence) if that does not happen in lm_max_iterations accepted steps.
/// condition_number is that of the final Jacobian.
FitResult refine_geometric(const std::vector<Vec3>& raw, const Calibration& start,
                           const FitOptions& options = {});

/// fit() for FitMethod::ellipsoid_lm: fit_ellipsoid, then refine_geometric.
FitResult fit_ellipsoid_lm(const std::vector<Vec3>& raw, const FitOptions& options = {});

}  // namespace magfx::ref
