// Eq. 4 deviation model, its least-squares fit, and declination.
#include "magfx/ref/deviation.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "magfx/ref/attitude.hpp"
#include "magfx/ref/heading.hpp"

namespace magfx::ref {

namespace {
Eigen::Matrix<double, 1, 5> regressors(double compass_deg) {
  const double k = deg2rad(compass_deg);
  Eigen::Matrix<double, 1, 5> row;
  row << 1.0, std::sin(k), std::cos(k), std::sin(2.0 * k), std::cos(2.0 * k);
  return row;
}
}  // namespace

double DeviationModel::delta(double ck) const {
  const Eigen::Matrix<double, 5, 1> c(A, B, C, D, E);
  return regressors(ck) * c;
}

double DeviationModel::apply(double ck) const {
  return wrap_deg(ck + delta(ck));
}

DeviationFit fit_deviation(std::span<const SwingPoint> swing) {
  const auto n = static_cast<Eigen::Index>(swing.size());
  if (n < 5) {
    std::ostringstream os;
    os << "fit_deviation: " << n << " swing points; eq. 4 has 5 coefficients and needs at least 5";
    throw std::invalid_argument(os.str());
  }
  Eigen::MatrixXd h(n, 5);
  Eigen::VectorXd w(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const SwingPoint& p = swing[static_cast<std::size_t>(i)];
    if (!std::isfinite(p.compass_deg) || !std::isfinite(p.magnetic_deg)) {
      std::ostringstream os;
      os << "fit_deviation: swing point " << i << " (" << p.compass_deg << ", " << p.magnetic_deg
         << ") is not finite";
      throw std::invalid_argument(os.str());
    }
    h.row(i) = regressors(p.compass_deg);
    w[i] = wrap_deg_signed(p.magnetic_deg - p.compass_deg);
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(h);
  const auto& sv = svd.singularValues();
  DeviationFit fit;
  fit.condition = sv[4] > 0.0 ? sv[0] / sv[4] : INFINITY;
  if (!(fit.condition <= 1e6)) {
    std::ostringstream os;
    os << "fit_deviation: the swing headings do not determine A..E (condition number "
       << fit.condition << "); use at least 5 distinct headings spread around the circle";
    throw std::invalid_argument(os.str());
  }
  const Eigen::VectorXd x = h.colPivHouseholderQr().solve(w);
  fit.model = {x[0], x[1], x[2], x[3], x[4]};
  double ss = 0.0, worst = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const SwingPoint& p = swing[static_cast<std::size_t>(i)];
    const double r = wrap_deg_signed(p.magnetic_deg - fit.model.apply(p.compass_deg));
    ss += r * r;
    worst = std::max(worst, std::abs(r));
  }
  fit.rms_residual_deg = std::sqrt(ss / static_cast<double>(n));
  if (worst > 90.0) {
    std::ostringstream os;
    os << "fit_deviation: a residual of " << worst
       << " degrees remains: the swing pairs are not compass/magnetic headings of the same sample";
    throw std::invalid_argument(os.str());
  }
  return fit;
}

double true_heading_deg(double magnetic_deg, double declination_deg) {
  return wrap_deg(magnetic_deg + declination_deg);
}

}  // namespace magfx::ref
