// Private helpers shared by the fits: the checks, the centred/scaled frame, the common finish.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "magfx/ref/fit.hpp"

namespace magfx::ref::detail {

/// printf-style formatting for refusal messages.
template <class... Args>
std::string fmt(const char* format, Args... args) {
  char buf[320];
  std::snprintf(buf, sizeof buf, format, args...);
  return buf;
}

/// The fits' working frame u = (m - centre) / scale: centre the mean of the samples, scale the
/// RMS distance from it, so u is O(1) whatever the sensor's units.
struct Frame {
  vec3 centre = vec3::Zero();
  double scale = 1;
  vec3 to_unit(const vec3& m) const { return (m - centre) / scale; }
};

/// The input checks of fit() (finite, count, coverage) and the frame of the samples.
Frame check_and_frame(const std::vector<vec3>& raw, fit_method method, const fit_options& options);

/// Every sample in the frame.
std::vector<vec3> to_unit(const std::vector<vec3>& raw, const Frame& frame);

/// Calibration (det(matrix) = 1, raw units) from a unit-sphere map |w (u - o)| = 1 in the
/// frame. Throws fit_error(not_positive_definite) if det(w) <= 0.
sensor_calibration from_unit_frame(const vec3& o, const mat3& w, const Frame& frame);

/// Throws fit_error(not_positive_definite) naming `what` unless m is finite and positive definite.
void require_positive_definite(const mat3& m, const char* what);

/// The output checks (positive definite, axis ratio, radius ratio), quality and decomposition.
fit_result finish(const std::vector<vec3>& raw, fit_method method,
                  const sensor_calibration& calibration, double condition_number,
                  const Frame& frame, const fit_options& options);

}  // namespace magfx::ref::detail
