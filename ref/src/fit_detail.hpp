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
  Vec3 centre = Vec3::Zero();
  double scale = 1;
  Vec3 to_unit(const Vec3& m) const { return (m - centre) / scale; }
};

/// The input checks of fit() (finite, count, coverage) and the frame of the samples.
Frame check_and_frame(const std::vector<Vec3>& raw, FitMethod method, const FitOptions& options);

/// Every sample in the frame.
std::vector<Vec3> to_unit(const std::vector<Vec3>& raw, const Frame& frame);

/// Calibration (det(matrix) = 1, raw units) from a unit-sphere map |w (u - o)| = 1 in the frame.
/// Throws FitError(not_positive_definite) if det(w) <= 0.
Calibration from_unit_frame(const Vec3& o, const Mat3& w, const Frame& frame);

/// Throws FitError(not_positive_definite) naming `what` unless m is finite and positive definite.
void require_positive_definite(const Mat3& m, const char* what);

/// The output checks (positive definite, axis ratio, radius ratio), quality and decomposition.
FitResult finish(const std::vector<Vec3>& raw, FitMethod method, const Calibration& calibration,
                 double condition_number, const Frame& frame, const FitOptions& options);

}  // namespace magfx::ref::detail
