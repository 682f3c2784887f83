// The fit dispatcher and the checks and frame shared by every fit.
#include "magfx/ref/fit.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <string>

#include "fit_detail.hpp"
#include "magfx/ref/fit_ellipsoid.hpp"
#include "magfx/ref/fit_geometric.hpp"
#include "magfx/ref/fit_six_parameter.hpp"

namespace magfx::ref {

std::string_view to_string(fit_method method) {
  switch (method) {
    case fit_method::six_parameter:
      return "six";
    case fit_method::ellipsoid:
      return "ellipsoid";
    case fit_method::ellipsoid_lm:
      return "ellipsoid-lm";
  }
  return "?";
}

std::optional<fit_method> parse_fit_method(std::string_view name) {
  for (fit_method m : {fit_method::six_parameter, fit_method::ellipsoid, fit_method::ellipsoid_lm})
    if (name == to_string(m)) return m;
  return std::nullopt;
}

std::size_t min_samples(fit_method method) {
  return method == fit_method::six_parameter ? 12 : 18;
}

fit_result fit(const std::vector<vec3>& raw, fit_method method, const fit_options& options) {
  switch (method) {
    case fit_method::six_parameter:
      return fit_six_parameter(raw, options);
    case fit_method::ellipsoid:
      return fit_ellipsoid(raw, options);
    case fit_method::ellipsoid_lm:
      return fit_ellipsoid_lm(raw, options);
  }
  throw std::invalid_argument("fit: unknown method");
}

namespace detail {

void refuse_not_finite(std::size_t index) {
  throw fit_error(fit_refusal::not_finite,
                  "sample " + std::to_string(index + 1) + " is NaN or Inf");
}

Frame check_and_frame(const std::vector<vec3>& raw, fit_method method, const fit_options& options) {
  for (std::size_t i = 0; i < raw.size(); ++i)
    if (!raw[i].allFinite()) refuse_not_finite(i);
  vec3 centre = vec3::Zero();
  for (const vec3& m : raw) centre += m;
  centre /= static_cast<double>(raw.size());
  mat3 cov = mat3::Zero();
  for (const vec3& m : raw) cov += (m - centre) * (m - centre).transpose();
  cov /= static_cast<double>(raw.size());
  return frame_of_moments(raw.size(), centre, cov, method, options);
}

Frame frame_of_moments(std::size_t count, const vec3& mean, const mat3& covariance,
                       fit_method method, const fit_options& options) {
  if (count < min_samples(method))
    throw fit_error(fit_refusal::too_few_samples,
                    std::to_string(count) + " samples; the " + std::string(to_string(method)) +
                        " fit needs at least " + std::to_string(min_samples(method)));
  Frame f;
  f.centre = mean;
  f.scale = std::sqrt(covariance.trace());
  if (!(f.scale > 0))
    throw fit_error(fit_refusal::poor_coverage, "all samples are equal: the sensor did not move");
  const vec3 lambda =
      Eigen::SelfAdjointEigenSolver<mat3>(covariance, Eigen::EigenvaluesOnly).eigenvalues();
  const double ratio = lambda(0) / lambda(2);
  if (!options.allow_poor_coverage && !(ratio >= options.min_spread_ratio))
    throw fit_error(fit_refusal::poor_coverage,
                    fmt("samples lie nearly in a plane (smallest/largest covariance eigenvalue "
                        "%.3g < %.3g): rotate the sensor through all orientations, not only flat",
                        ratio, options.min_spread_ratio));
  return f;
}

std::vector<vec3> to_unit(const std::vector<vec3>& raw, const Frame& frame) {
  std::vector<vec3> u;
  u.reserve(raw.size());
  for (const vec3& m : raw) u.push_back(frame.to_unit(m));
  return u;
}

sensor_calibration from_unit_frame(const vec3& o, const mat3& w, const Frame& frame) {
  sensor_calibration c;
  c.offset = frame.centre + frame.scale * o;
  const mat3 w_raw = 0.5 * (w + w.transpose()) / frame.scale;  // |w_raw (m - offset)| = 1
  const double det = w_raw.determinant();
  if (!(det > 0) || !std::isfinite(det))
    throw fit_error(fit_refusal::not_positive_definite,
                    fmt("calibration matrix has determinant %.3g", det));
  c.field_radius = std::cbrt(1.0 / det);
  c.matrix = c.field_radius * w_raw;
  return c;
}

void require_positive_definite(const mat3& m, const char* what) {
  if (!m.allFinite())
    throw fit_error(fit_refusal::not_positive_definite, std::string(what) + " is not finite");
  const vec3 l = Eigen::SelfAdjointEigenSolver<mat3>(m, Eigen::EigenvaluesOnly).eigenvalues();
  if (!(l(0) > 0))
    throw fit_error(fit_refusal::not_positive_definite,
                    std::string(what) + fmt(" has eigenvalues %.3g, %.3g, %.3g", l(0), l(1), l(2)));
}

fit_result finish(const std::vector<vec3>& raw, fit_method method,
                  const sensor_calibration& calibration, double condition_number,
                  const Frame& frame, const fit_options& options) {
  if (!calibration.offset.allFinite())
    throw fit_error(fit_refusal::not_an_ellipsoid, "offset is not finite");
  require_positive_definite(calibration.matrix, "calibration matrix");
  const vec3 l =
      Eigen::SelfAdjointEigenSolver<mat3>(calibration.matrix, Eigen::EigenvaluesOnly).eigenvalues();
  const double axis_ratio = l(2) / l(0);  // semi-axes are R / eigenvalue
  if (!(axis_ratio <= options.max_axis_ratio))
    throw fit_error(fit_refusal::implausible_radius, fmt("ellipsoid axis ratio %.3g exceeds %.3g",
                                                         axis_ratio, options.max_axis_ratio));
  const double ratio = calibration.field_radius / frame.scale;
  if (!std::isfinite(ratio) || ratio < options.min_radius_ratio || ratio > options.max_radius_ratio)
    throw fit_error(
        fit_refusal::implausible_radius,
        fmt("field radius %.6g is %.3g times the samples' RMS distance from their mean "
            "(accepted %.3g to %.3g)",
            calibration.field_radius, ratio, options.min_radius_ratio, options.max_radius_ratio));
  fit_result r;
  r.method = method;
  r.calibration = calibration;
  r.quality = measure_quality(raw, calibration);
  r.quality.condition_number = condition_number;
  r.decomposition = decompose(calibration);
  return r;
}

}  // namespace detail
}  // namespace magfx::ref
