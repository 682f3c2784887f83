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
/// fit_error(no_convergence) if that does not happen in lm_max_iterations accepted steps.
/// condition_number is that of the final Jacobian.
fit_result refine_geometric(const std::vector<vec3>& raw, const sensor_calibration& start,
                            const fit_options& options = {});

/// fit() for fit_method::ellipsoid_lm: fit_ellipsoid, then refine_geometric.
fit_result fit_ellipsoid_lm(const std::vector<vec3>& raw, const fit_options& options = {});

}  // namespace magfx::ref
