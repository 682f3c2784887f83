// fit(): calibrate raw magnetometer samples by a chosen method, with the refusal checks.
#pragma once

#include <cstddef>
#include <optional>
#include <string_view>
#include <vector>

#include "magfx/ref/calibration.hpp"
#include "magfx/ref/fit_error.hpp"
#include "magfx/ref/fit_quality.hpp"

namespace magfx::ref {

/// The calibration fits.
enum class fit_method {
  six_parameter,  ///< The paper's axis-aligned eq. 10-19 (no soft iron, no misalignment).
  ellipsoid,      ///< Algebraic 10-element ellipsoid with a symmetric soft-iron matrix.
  ellipsoid_lm,   ///< The ellipsoid refined by Levenberg-Marquardt on |MR (M - o)| - R.
};

/// "six", "ellipsoid", "ellipsoid-lm".
std::string_view to_string(fit_method method);
/// Inverse of to_string; nullopt for any other name.
std::optional<fit_method> parse_fit_method(std::string_view name);

/// Fewest samples each method accepts: 12 for six_parameter (6 unknowns, twice over), 18 for
/// the full fits (9 unknowns, twice over); fewer is fit_refusal::too_few_samples.
std::size_t min_samples(fit_method method);

/// Thresholds of the refusal checks (all documented where they are applied, in fit()).
struct fit_options {
  /// Fit even if the coverage check fails (every other check still applies).
  bool allow_poor_coverage = false;
  /// Coverage check, before any fit: the ratio smallest / largest eigenvalue of the covariance
  /// of the raw samples. A full sphere gives about 1 (less by the squared axis ratio of the
  /// ellipsoid), a flat spin about (noise / field)^2. Below 0.05 (thinnest direction under 22 %
  /// of the standard deviation of the widest) is refused as poor coverage.
  double min_spread_ratio = 0.05;
  /// Largest / smallest eigenvalue of the fitted matrix (ellipsoid axis ratio) above this is an
  /// implausible radius: no magnetometer or soft iron distorts one axis 3 times another.
  double max_axis_ratio = 3.0;
  /// field_radius / RMS distance of the samples from their mean must lie in this range
  /// (about 1 for a full sphere, 1.15 for a hemisphere; larger means an extrapolated fit).
  double min_radius_ratio = 0.5;
  double max_radius_ratio = 4.0;
  /// Levenberg-Marquardt stopping rule (see refine_geometric).
  int lm_max_iterations = 100;
  double lm_relative_tolerance = 1e-12;
};

/// A calibration and how it was obtained.
struct fit_result {
  fit_method method = fit_method::ellipsoid;
  sensor_calibration calibration;
  fit_quality quality;
  calibration_decomposition decomposition;  ///< Of calibration (misalignment = identity).
  int iterations = 0;                       ///< LM iterations (ellipsoid_lm), else 0.
  bool converged = true;                    ///< LM met its stopping rule (always true if returned).
};

/// Fits `raw` by `method` and checks the result. Throws fit_error with the reason for: a NaN or
/// Inf (sample number named), fewer than min_samples(method) samples, poor coverage (unless
/// options.allow_poor_coverage), a quadric that is not an ellipsoid, a matrix that is not
/// positive definite, an implausible radius or axis ratio, no convergence.
fit_result fit(const std::vector<vec3>& raw, fit_method method, const fit_options& options = {});

}  // namespace magfx::ref
