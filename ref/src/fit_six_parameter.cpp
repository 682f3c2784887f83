// The paper's eq. 10-19, solved on centred and scaled data by column-pivoting QR.
#include "magfx/ref/fit_six_parameter.hpp"

#include <Eigen/Dense>
#include <cmath>

#include "fit_detail.hpp"

namespace magfx::ref {

namespace {
// Eq. 10-19 on (already centred and scaled) u: X by least squares, and its condition number.
Eigen::Matrix<double, 6, 1> solve_in_frame(const std::vector<vec3>& u, double& condition_number) {
  const Eigen::Index n = static_cast<Eigen::Index>(u.size());
  Eigen::MatrixXd h(n, 6);
  Eigen::VectorXd w(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const vec3& p = u[static_cast<std::size_t>(i)];
    h.row(i) << p.x(), p.y(), p.z(), -p.y() * p.y(), -p.z() * p.z(), 1.0;  // eq. 10
    w(i) = p.x() * p.x();
  }
  const Eigen::VectorXd x = h.colPivHouseholderQr().solve(w);  // eq. 12, without (H^T H)^-1
  const Eigen::VectorXd sv = h.jacobiSvd().singularValues();
  condition_number = sv(5) > 0 ? sv(0) / sv(5) : INFINITY;
  return x;
}
}  // namespace

namespace detail {
six_parameter_solution six_parameter_from_x(const Eigen::Matrix<double, 6, 1>& x,
                                            double condition_number, const Frame& frame) {
  six_parameter_solution s;
  s.condition_number = condition_number;
  for (int k = 0; k < 6; ++k) s.X[k] = x(k);
  const double x4 = x(3), x5 = x(4);
  if (!(x4 > 0) || !(x5 > 0))
    throw fit_error(fit_refusal::not_an_ellipsoid,
                    fmt("six-parameter fit: X4 = %.3g, X5 = %.3g must be positive", x4, x5));
  s.offset = vec3(x(0) / 2, x(1) / (2 * x4), x(2) / (2 * x5));  // eq. 13-15
  const double a = x(5) + s.offset.x() * s.offset.x() + x4 * s.offset.y() * s.offset.y() +
                   x5 * s.offset.z() * s.offset.z();  // eq. 16
  s.abc = vec3(a, a / x4, a / x5);                    // eq. 17
  if (!(a > 0))
    throw fit_error(fit_refusal::not_an_ellipsoid,
                    fmt("six-parameter fit: A = %.3g must be positive", a));
  s.scale = s.abc.cwiseSqrt();  // eq. 18-19
  // Back to raw units: OS = c + s * o_u, SC = s * SC_u, and X of eq. 10 from them.
  s.offset = frame.centre + frame.scale * s.offset;
  s.scale *= frame.scale;
  s.abc = s.scale.cwiseProduct(s.scale);
  const double r4 = s.abc.x() / s.abc.y(), r5 = s.abc.x() / s.abc.z();
  const vec3& o = s.offset;
  s.X[0] = 2 * o.x();
  s.X[1] = 2 * r4 * o.y();
  s.X[2] = 2 * r5 * o.z();
  s.X[3] = r4;
  s.X[4] = r5;
  s.X[5] = s.abc.x() - o.x() * o.x() - r4 * o.y() * o.y() - r5 * o.z() * o.z();
  return s;
}

sensor_calibration six_parameter_calibration(const six_parameter_solution& s) {
  sensor_calibration c;
  c.offset = s.offset;
  c.field_radius = std::cbrt(s.scale.prod());
  c.matrix = (c.field_radius * s.scale.cwiseInverse()).asDiagonal();
  return c;
}
}  // namespace detail

six_parameter_solution solve_six_parameter(const std::vector<vec3>& raw) {
  detail::Frame f;  // centre and scale, without the checks of fit()
  f.centre.setZero();
  for (const vec3& m : raw) f.centre += m;
  f.centre /= static_cast<double>(raw.size());
  double ss = 0;
  for (const vec3& m : raw) ss += (m - f.centre).squaredNorm();
  f.scale = std::sqrt(ss / static_cast<double>(raw.size()));
  if (!(f.scale > 0)) throw fit_error(fit_refusal::poor_coverage, "all samples are equal");
  double condition_number = 0;
  const Eigen::Matrix<double, 6, 1> x = solve_in_frame(detail::to_unit(raw, f), condition_number);
  return detail::six_parameter_from_x(x, condition_number, f);
}

fit_result fit_six_parameter(const std::vector<vec3>& raw, const fit_options& options) {
  const detail::Frame frame = detail::check_and_frame(raw, fit_method::six_parameter, options);
  const six_parameter_solution s = solve_six_parameter(raw);
  const sensor_calibration c = detail::six_parameter_calibration(s);
  return detail::finish(raw, fit_method::six_parameter, c, s.condition_number, frame, options);
}

}  // namespace magfx::ref
