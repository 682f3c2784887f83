// Calibration files (JSON, Boost.JSON).
//
// {"method": "ellipsoid-lm", "offset": [x, y, z], "matrix": [[..],[..],[..]] (row major),
//  "field_radius": R, "residual_spread_pct": .., "fit_error_pct": .., "coverage": ..,
//  "condition_number": .., "samples": N, "iterations": n}
// offset and field_radius in raw sensor units; apply as M1 = matrix * (raw - offset).
#pragma once

#include <string>

#include "magfx/ref/calibration.hpp"
#include "magfx/ref/fit.hpp"

namespace magfx::ref {

/// The largest condition number of a calibration matrix read (a fit's is near 1).
inline constexpr double max_calibration_condition = 1e6;
/// Singular values of a calibration matrix read must be within 1/this .. this (det(MR) = 1).
inline constexpr double max_calibration_gain = 1e6;

std::string calibration_to_json(const fit_result& result);  // pretty-printed, ends in a newline
void write_calibration_json(const fit_result& result, const std::string& path);

// Parses and validates: JSON syntax (no duplicate keys, ref::parse_json), keys
// method/offset/matrix/field_radius present and no unknown key, method known, offset 3 numbers,
// matrix 3 rows of 3 numbers, all finite, field_radius > 0; the matrix of full rank, condition
// number at most max_calibration_condition and singular values within 1/max_calibration_gain ..
// max_calibration_gain. Throws std::runtime_error "<name>: key 'matrix': <problem>". Quality keys
// are optional on reading.
sensor_calibration parse_calibration_json(const std::string& text, const std::string& name);
sensor_calibration read_calibration_json(const std::string& path);

}  // namespace magfx::ref
