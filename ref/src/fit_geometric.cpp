// Levenberg-Marquardt refinement on r_i = |W (u_i - o)| - 1 (see fit_geometric.hpp).
#include "magfx/ref/fit_geometric.hpp"

#include <Eigen/Dense>
#include <cmath>

#include "fit_detail.hpp"
#include "magfx/ref/fit_ellipsoid.hpp"

namespace magfx::ref {

namespace {
using Params = Eigen::Matrix<double, 9, 1>;  // o0 o1 o2 w00 w11 w22 w01 w02 w12

mat3 w_of(const Params& p) {
  mat3 w;
  w << p(3), p(6), p(7), p(6), p(4), p(8), p(7), p(8), p(5);
  return w;
}

double cost(const std::vector<vec3>& u, const Params& p) {
  const mat3 w = w_of(p);
  const vec3 o = p.head<3>();
  double c = 0;
  for (const vec3& x : u) {
    const double r = (w * (x - o)).norm() - 1.0;
    c += r * r;
  }
  return c;
}

void residuals(const std::vector<vec3>& u, const Params& p, Eigen::VectorXd& r,
               Eigen::Matrix<double, Eigen::Dynamic, 9>& j) {
  const mat3 w = w_of(p);
  const vec3 o = p.head<3>();
  for (std::size_t i = 0; i < u.size(); ++i) {
    const Eigen::Index row = static_cast<Eigen::Index>(i);
    const vec3 v = u[i] - o;
    const vec3 e = w * v;
    const double n = e.norm();
    r(row) = n - 1.0;
    const vec3 g = e / n;                          // d|e|/de
    j.block<1, 3>(row, 0) = -(w * g).transpose();  // W symmetric: d|e|/do = -W^T g
    j(row, 3) = g(0) * v(0);
    j(row, 4) = g(1) * v(1);
    j(row, 5) = g(2) * v(2);
    j(row, 6) = g(0) * v(1) + g(1) * v(0);
    j(row, 7) = g(0) * v(2) + g(2) * v(0);
    j(row, 8) = g(1) * v(2) + g(2) * v(1);
  }
}
}  // namespace

fit_result refine_geometric(const std::vector<vec3>& raw, const sensor_calibration& start,
                            const fit_options& options) {
  const detail::Frame frame = detail::check_and_frame(raw, fit_method::ellipsoid_lm, options);
  const std::vector<vec3> u = detail::to_unit(raw, frame);
  // Start: |S (m - offset)| = R with S the symmetric polar factor (a rotation does not change |.|).
  const mat3 w0 = decompose(start).symmetric / start.field_radius * frame.scale;
  Params p;
  p.head<3>() = frame.to_unit(start.offset);
  p.tail<6>() << w0(0, 0), w0(1, 1), w0(2, 2), w0(0, 1), w0(0, 2), w0(1, 2);

  const Eigen::Index n = static_cast<Eigen::Index>(u.size());
  Eigen::VectorXd r(n);
  Eigen::Matrix<double, Eigen::Dynamic, 9> j(n, 9);
  Eigen::MatrixXd a(n + 9, 9);
  Eigen::VectorXd rhs(n + 9);
  double lambda = 1e-3;
  double c = cost(u, p);
  bool converged = false;
  int it = 0;
  double condition_number = 0;
  for (; it < options.lm_max_iterations && !converged; ++it) {
    residuals(u, p, r, j);
    const Params col_norm = j.colwise().norm().transpose();
    bool accepted = false;
    while (!accepted) {
      a.topRows(n) = j;
      a.bottomRows(9) = (std::sqrt(lambda) * col_norm).asDiagonal();
      rhs.head(n) = -r;
      rhs.tail(9).setZero();
      const Params step = a.householderQr().solve(rhs);
      const Params trial = p + step;
      const double c_trial = cost(u, trial);
      if (c_trial < c) {
        accepted = true;
        const double gain = c - c_trial;
        p = trial;
        lambda = std::max(lambda / 10, 1e-12);
        converged = gain <= options.lm_relative_tolerance * c ||
                    step.norm() <= options.lm_relative_tolerance * (1 + p.norm()) ||
                    c_trial < 1e-30;
        c = c_trial;
      } else {
        lambda *= 10;
        if (lambda > 1e16) {
          // No step lowers the cost: p is a minimum to working precision.
          converged = true;
          break;
        }
      }
    }
  }
  if (!converged)
    throw fit_error(
        fit_refusal::no_convergence,
        detail::fmt("Levenberg-Marquardt did not converge in %d iterations (cost %.3g)", it, c));
  residuals(u, p, r, j);
  const Eigen::VectorXd sv = j.jacobiSvd().singularValues();
  condition_number = sv(8) > 0 ? sv(0) / sv(8) : INFINITY;
  const mat3 w = w_of(p);
  detail::require_positive_definite(w, "refined calibration matrix");
  const sensor_calibration cal = detail::from_unit_frame(p.head<3>(), w, frame);
  fit_result result =
      detail::finish(raw, fit_method::ellipsoid_lm, cal, condition_number, frame, options);
  result.iterations = it;
  result.converged = converged;
  return result;
}

fit_result fit_ellipsoid_lm(const std::vector<vec3>& raw, const fit_options& options) {
  const fit_result start = fit_ellipsoid(raw, options);
  return refine_geometric(raw, start.calibration, options);
}

}  // namespace magfx::ref
