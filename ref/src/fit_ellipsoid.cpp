// 10-element algebraic ellipsoid fit (NXP AN4246 eigen approach) on centred and scaled data.
#include "magfx/ref/fit_ellipsoid.hpp"

#include <Eigen/Dense>
#include <cmath>

#include "fit_detail.hpp"

namespace magfx::ref {

namespace detail {
sensor_calibration ellipsoid_from_quadric(Eigen::Matrix<double, 10, 1> v, const Frame& frame) {
  mat3 q;
  q << v(0), v(3), v(4), v(3), v(1), v(5), v(4), v(5), v(2);
  vec3 b(v(6), v(7), v(8));
  double k0 = v(9);
  vec3 l = Eigen::SelfAdjointEigenSolver<mat3>(q, Eigen::EigenvaluesOnly).eigenvalues();
  if (l(2) < 0) {  // the fit's sign is arbitrary: make the quadratic part positive
    q = -q;
    b = -b;
    k0 = -k0;
    l = vec3(-l(2), -l(1), -l(0));
  }
  if (!(l(0) > 1e-9 * l(2)))
    throw fit_error(fit_refusal::not_an_ellipsoid,
                    fmt("quadric eigenvalues %.3g, %.3g, %.3g are not all of one sign "
                        "(a hyperboloid or cylinder, not an ellipsoid)",
                        l(0), l(1), l(2)));
  const vec3 o = -0.5 * q.ldlt().solve(b);
  const double k = o.dot(q * o) - k0;
  if (!(k > 0))
    throw fit_error(fit_refusal::not_an_ellipsoid,
                    fmt("quadric is imaginary (o^T Q o - d = %.3g)", k));
  const mat3 w = symmetric_sqrt(q / k);
  return from_unit_frame(o, w, frame);
}
}  // namespace detail

fit_result fit_ellipsoid(const std::vector<vec3>& raw, const fit_options& options) {
  const detail::Frame frame = detail::check_and_frame(raw, fit_method::ellipsoid, options);
  const std::vector<vec3> u = detail::to_unit(raw, frame);
  const Eigen::Index n = static_cast<Eigen::Index>(u.size());
  Eigen::Matrix<double, Eigen::Dynamic, 10> d(n, 10);
  for (Eigen::Index i = 0; i < n; ++i)
    d.row(i) = detail::quadric_row(u[static_cast<std::size_t>(i)]).transpose();
  // Tall-thin SVD: Householder QR first (Eigen's preconditioner), then a 10x10 Jacobi SVD.
  Eigen::JacobiSVD<Eigen::MatrixXd, Eigen::HouseholderQRPreconditioner> svd(d, Eigen::ComputeFullV);
  const auto& sv = svd.singularValues();  // descending
  const double condition_number = sv(8) > 0 ? sv(0) / sv(8) : INFINITY;
  const sensor_calibration c = detail::ellipsoid_from_quadric(svd.matrixV().col(9), frame);
  return detail::finish(raw, fit_method::ellipsoid, c, condition_number, frame, options);
}

}  // namespace magfx::ref
