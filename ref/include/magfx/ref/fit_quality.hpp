// Quality figures of a calibration: residual spread, NXP fit error, sphere coverage.
#pragma once

#include <cstddef>
#include <vector>

#include "magfx/ref/calibration.hpp"

namespace magfx::ref {

/// Quality figures reported by every fit.
struct fit_quality {
  /// 100 * std / mean of |M1| over the samples (population std, two-pass).
  double residual_spread_pct = 0;
  /// NXP AN4246 style: 100 * sqrt(sum_i (|M1_i|^2 - B^2)^2 / n) / (2 B^2), B = field_radius.
  double fit_error_pct = 0;
  /// Fraction in [0, 1] of the coverage_cells equal-area cells of the unit sphere that hold at
  /// least one calibrated direction M1 / |M1| (see coverage_cell).
  double coverage = 0;
  /// 2-norm condition number of the centred, scaled system the fit solved (see each fit).
  double condition_number = 0;
  std::size_t samples = 0;  ///< Number of samples used.
};

/// Coverage partition: 12 longitude sectors of 30 degrees times 6 bands of equal height in z
/// (equal height gives equal area, Archimedes), 72 cells of equal area in all.
inline constexpr int coverage_sectors = 12;
inline constexpr int coverage_bands = 6;
inline constexpr int coverage_cells = coverage_sectors * coverage_bands;

/// Cell index in [0, coverage_cells) of a unit direction d: band * coverage_sectors + sector.
int coverage_cell(const vec3& d);

/// Fraction of cells holding at least one calibrated direction calibration.apply(raw_i).
double sphere_coverage(const std::vector<vec3>& raw, const sensor_calibration& calibration);

/// Residual spread, fit error, coverage and sample count of `calibration` on `raw`;
/// condition_number is left 0 for the fit to fill in.
fit_quality measure_quality(const std::vector<vec3>& raw, const sensor_calibration& calibration);

}  // namespace magfx::ref
