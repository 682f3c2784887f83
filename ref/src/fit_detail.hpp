// Private helpers shared by the fits: the checks, the centred/scaled frame, the common finish.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "magfx/ref/fit.hpp"
#include "magfx/ref/fit_six_parameter.hpp"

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

/// One row of fit_ellipsoid's design matrix D: [x^2, y^2, z^2, 2xy, 2xz, 2yz, x, y, z, 1] of u.
inline Eigen::Matrix<double, 10, 1> quadric_row(const vec3& u) {
  const double x = u.x(), y = u.y(), z = u.z();
  Eigen::Matrix<double, 10, 1> d;
  d << x * x, y * y, z * z, 2 * x * y, 2 * x * z, 2 * y * z, x, y, z, 1.0;
  return d;
}

/// The input checks of fit() (finite, count, coverage) and the frame of the samples.
Frame check_and_frame(const std::vector<vec3>& raw, fit_method method, const fit_options& options);

/// The same checks but the finite one, and the frame, from the samples' count, mean and
/// (population) covariance: what check_and_frame computes, and what a fit_stream accumulates.
Frame frame_of_moments(std::size_t count, const vec3& mean, const mat3& covariance,
                       fit_method method, const fit_options& options);

/// Throws the not_finite refusal of the sample with 0-based `index`.
[[noreturn]] void refuse_not_finite(std::size_t index);

/// The quadric coefficients v of fit_ellipsoid (columns x^2, y^2, z^2, 2xy, 2xz, 2yz, x, y, z, 1
/// in `frame`) as a calibration, or the not_an_ellipsoid / not_positive_definite refusal.
sensor_calibration ellipsoid_from_quadric(Eigen::Matrix<double, 10, 1> v, const Frame& frame);

/// Eq. 13-19 from X of eq. 10 solved on samples in `frame` (scale the RMS distance), mapped back
/// to raw units; throws not_an_ellipsoid if X4, X5 or A is not positive.
six_parameter_solution six_parameter_from_x(const Eigen::Matrix<double, 6, 1>& x,
                                            double condition_number, const Frame& frame);

/// fit_six_parameter's calibration of a solution: offset, matrix R diag(1/SC), det(matrix) = 1.
sensor_calibration six_parameter_calibration(const six_parameter_solution& s);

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
