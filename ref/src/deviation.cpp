// Eq. 4 deviation model, its least-squares fit with standard errors and the residual-deviation
// table, the refusal of swings that cannot determine it, and declination.
#include "magfx/ref/deviation.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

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

double deviation_model::delta(double ck) const {
  const Eigen::Matrix<double, 5, 1> c(A, B, C, D, E);
  return regressors(ck) * c;
}

double deviation_model::apply(double ck) const {
  return wrap_deg(ck + delta(ck));
}

namespace {
[[noreturn]] void refuse(const std::string& why) {
  throw std::invalid_argument("fit_deviation: " + why);
}

void check_finite(std::span<const swing_point> swing) {
  for (std::size_t i = 0; i < swing.size(); ++i) {
    const swing_point& p = swing[i];
    if (!std::isfinite(p.compass_deg) || !std::isfinite(p.magnetic_deg)) {
      std::ostringstream os;
      os << "swing point " << i << " (" << p.compass_deg << ", " << p.magnetic_deg
         << ") is not finite";
      refuse(os.str());
    }
  }
}

// The known headings sorted on [0, 360), and the gaps between neighbours around the circle.
struct HeadingGaps {
  std::vector<double> sorted, gap_after;
};

HeadingGaps heading_gaps(std::span<const swing_point> swing) {
  HeadingGaps g;
  for (const swing_point& p : swing) g.sorted.push_back(wrap_deg(p.magnetic_deg));
  std::sort(g.sorted.begin(), g.sorted.end());
  for (std::size_t i = 0; i < g.sorted.size(); ++i)
    g.gap_after.push_back(i + 1 < g.sorted.size() ? g.sorted[i + 1] - g.sorted[i]
                                                  : g.sorted.front() + 360.0 - g.sorted[i]);
  return g;
}

// Five coefficients need five distinct headings (a degree-2 trigonometric polynomial has at most
// four zeros, so five distinct headings make H of full rank), spread beyond a half-circle.
void check_heading_coverage(std::span<const swing_point> swing) {
  const HeadingGaps g = heading_gaps(swing);
  std::vector<double> distinct;
  for (std::size_t i = 0; i < g.sorted.size(); ++i)
    if (g.gap_after[i] > kDistinctHeadingDeg) distinct.push_back(g.sorted[i]);
  if (distinct.size() < 5) {
    std::ostringstream os;
    os << "the swing has " << distinct.size() << " distinct known heading(s) (";
    for (std::size_t i = 0; i < distinct.size(); ++i) os << (i ? ", " : "") << distinct[i];
    os << " degrees); eq. 4 needs at least 5 distinct headings to determine A..E";
    refuse(os.str());
  }
  const auto widest = std::max_element(g.gap_after.begin(), g.gap_after.end());
  if (*widest >= 180.0) {
    const auto after = static_cast<std::size_t>(widest - g.gap_after.begin());
    const double first = g.sorted[(after + 1) % g.sorted.size()], last = g.sorted[after];
    std::ostringstream os;
    os << "the known headings lie within a half-circle (" << first << " to " << last
       << " degrees clockwise, leaving a gap of " << *widest
       << " degrees); eq. 4 needs headings all round the circle";
    refuse(os.str());
  }
}

double condition_number(const Eigen::MatrixXd& h) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(h);
  const auto& sv = svd.singularValues();
  const double condition = sv[4] > 0.0 ? sv[0] / sv[4] : INFINITY;
  if (!(condition <= 1e6)) {
    std::ostringstream os;
    os << "the swing headings do not determine A..E (condition number " << condition
       << "); use at least 5 distinct headings spread around the circle";
    refuse(os.str());
  }
  return condition;
}

// Standard errors of A..E and the residual-deviation table, from s^2 (H^T H)^-1.
void add_uncertainty(deviation_fit& fit, const Eigen::MatrixXd& h, double residual_ss) {
  const Eigen::Matrix<double, 5, 5> hth = h.transpose() * h;
  const Eigen::Matrix<double, 5, 5> cov =
      hth.ldlt().solve(Eigen::Matrix<double, 5, 5>::Identity()) *
      (fit.degrees_of_freedom > 0 ? residual_ss / fit.degrees_of_freedom
                                  : deviation_standard_errors::kUnknown);
  fit.standard_error = {std::sqrt(cov(0, 0)), std::sqrt(cov(1, 1)), std::sqrt(cov(2, 2)),
                        std::sqrt(cov(3, 3)), std::sqrt(cov(4, 4))};
  for (std::size_t k = 0; k < kSwingHeadingsDeg.size(); ++k) {
    const Eigen::Matrix<double, 1, 5> row = regressors(kSwingHeadingsDeg[k]);
    fit.table[k] = {kSwingHeadingsDeg[k], fit.model.delta(kSwingHeadingsDeg[k]),
                    std::sqrt((row * cov * row.transpose()).value())};
  }
}
}  // namespace

deviation_fit fit_deviation(std::span<const swing_point> swing) {
  const auto n = static_cast<Eigen::Index>(swing.size());
  if (n < 5) {
    std::ostringstream os;
    os << n << " swing points; eq. 4 has 5 coefficients and needs at least 5";
    refuse(os.str());
  }
  check_finite(swing);
  check_heading_coverage(swing);
  Eigen::MatrixXd h(n, 5);
  Eigen::VectorXd w(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const swing_point& p = swing[static_cast<std::size_t>(i)];
    h.row(i) = regressors(p.compass_deg);
    w[i] = wrap_deg_signed(p.magnetic_deg - p.compass_deg);
  }
  deviation_fit fit;
  fit.condition = condition_number(h);
  const Eigen::VectorXd x = h.colPivHouseholderQr().solve(w);
  fit.model = {x[0], x[1], x[2], x[3], x[4]};
  double ss = 0.0, worst = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const swing_point& p = swing[static_cast<std::size_t>(i)];
    const double r = wrap_deg_signed(p.magnetic_deg - fit.model.apply(p.compass_deg));
    ss += r * r;
    worst = std::max(worst, std::abs(r));
  }
  fit.rms_residual_deg = std::sqrt(ss / static_cast<double>(n));
  if (worst > 90.0) {
    std::ostringstream os;
    os << "a residual of " << worst
       << " degrees remains: the swing pairs are not compass/magnetic headings of the same sample";
    refuse(os.str());
  }
  fit.degrees_of_freedom = static_cast<int>(n) - 5;
  add_uncertainty(fit, h, ss);
  return fit;
}

double true_heading_deg(double magnetic_deg, double declination_deg) {
  return wrap_deg(magnetic_deg + declination_deg);
}

}  // namespace magfx::ref
