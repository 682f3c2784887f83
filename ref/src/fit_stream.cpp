// fit() over a stream of samples: moments of all samples and a bounded reservoir (fit_stream.hpp).
#include "magfx/ref/fit_stream.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <stdexcept>

#include "fit_detail.hpp"
#include "magfx/ref/fit_geometric.hpp"
#include "magfx/ref/splitmix64.hpp"

namespace magfx::ref {

namespace {
using quadric_moments = Eigen::Matrix<double, 10, 10>;

// The linear map T with quadric_row(a u0 + b) = T quadric_row(u0) for every u0, so that the
// moments of the rows in one frame give those in another: D^T D = T (D0^T D0) T^T.
quadric_moments change_of_frame(double a, const vec3& b) {
  quadric_moments t = quadric_moments::Zero();
  // Quadratic columns 0..5 are f u_i u_j with f = 1 (i = j) or 2, and (i, j) in this order.
  constexpr int pair[6][2] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {0, 2}, {1, 2}};
  for (int k = 0; k < 6; ++k) {
    const int i = pair[k][0], j = pair[k][1];
    const double f = i == j ? 1 : 2;
    // f (a u0_i + b_i)(a u0_j + b_j) = a^2 f u0_i u0_j + f a b_j u0_i + f a b_i u0_j + f b_i b_j
    t(k, k) = a * a;
    t(k, 6 + i) += f * a * b(j);
    t(k, 6 + j) += f * a * b(i);
    t(k, 9) = f * b(i) * b(j);
  }
  for (int i = 0; i < 3; ++i) {
    t(6 + i, 6 + i) = a;
    t(6 + i, 9) = b(i);
  }
  t(9, 9) = 1;
  return t;
}
}  // namespace

fit_stream::fit_stream(std::size_t reservoir_capacity, std::uint64_t seed)
    : capacity_(reservoir_capacity), rng_(seed) {
  if (capacity_ < 1)
    throw std::invalid_argument("fit_stream: the reservoir needs room for a sample");
  reservoir_.reserve(capacity_);
}

void fit_stream::start_moments() {
  // The provisional frame: mean and RMS distance of the samples held (the first capacity_).
  centre0_.setZero();
  for (const vec3& m : reservoir_) centre0_ += m;
  centre0_ /= static_cast<double>(reservoir_.size());
  double ss = 0;
  for (const vec3& m : reservoir_) ss += (m - centre0_).squaredNorm();
  scale0_ = std::sqrt(ss / static_cast<double>(reservoir_.size()));
  if (!(scale0_ > 0) || !std::isfinite(scale0_)) scale0_ = 1;  // any frame will do: still exact
  for (const vec3& m : reservoir_) {
    const auto d = detail::quadric_row((m - centre0_) / scale0_);
    moments_.noalias() += d * d.transpose();
  }
}

void fit_stream::add(const vec3& m) {
  ++count_;
  if (!m.allFinite()) {
    if (first_not_finite_ == 0) first_not_finite_ = count_;
    return;
  }
  const vec3 delta = m - mean_;
  mean_ += delta / static_cast<double>(count_);
  m2_.noalias() += delta * (m - mean_).transpose();
  if (count_ <= capacity_) {
    reservoir_.push_back(m);
    return;
  }
  if (count_ == capacity_ + 1) start_moments();
  const auto d = detail::quadric_row((m - centre0_) / scale0_);
  moments_.noalias() += d * d.transpose();
  // Algorithm R: the count_-th sample replaces a random one with probability capacity_ / count_.
  rng_ = splitmix64(rng_);
  const std::uint64_t slot = rng_ % count_;  // modulo bias below count_ / 2^64: negligible
  if (slot < capacity_) reservoir_[slot] = m;
}

fit_result fit_stream::fit(fit_method method, const fit_options& options) const {
  if (first_not_finite_ != 0) detail::refuse_not_finite(first_not_finite_ - 1);
  if (holds_all()) return ref::fit(reservoir_, method, options);

  const mat3 covariance = (0.5 * (m2_ + m2_.transpose())) / static_cast<double>(count_);
  const detail::Frame frame = detail::frame_of_moments(count_, mean_, covariance, method, options);
  // u = (m - centre) / scale = a u0 + b with u0 = (m - centre0) / scale0.
  const quadric_moments t =
      change_of_frame(scale0_ / frame.scale, (centre0_ - frame.centre) / frame.scale);
  const quadric_moments s = t * moments_ * t.transpose();

  sensor_calibration calibration;
  double condition_number = 0;
  if (method == fit_method::six_parameter) {
    // Eq. 10 as normal equations: columns x, y, z, -y^2, -z^2, 1 and the target x^2 are the
    // quadric columns 6, 7, 8, 1, 2, 9 and 0 (two with a sign).
    constexpr int column[7] = {6, 7, 8, 1, 2, 9, 0};
    constexpr double sign[7] = {1, 1, 1, -1, -1, 1, 1};
    Eigen::Matrix<double, 7, 7> g;
    for (int i = 0; i < 7; ++i)
      for (int j = 0; j < 7; ++j) g(i, j) = sign[i] * sign[j] * s(column[i], column[j]);
    const Eigen::Matrix<double, 6, 6> hth = g.topLeftCorner<6, 6>();
    const Eigen::Matrix<double, 6, 1> x = hth.ldlt().solve(g.topRightCorner<6, 1>());
    const auto ev =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>>(hth, Eigen::EigenvaluesOnly)
            .eigenvalues();  // ascending: the squared singular values of H
    condition_number = ev(0) > 0 ? std::sqrt(ev(5) / ev(0)) : INFINITY;
    calibration =
        detail::six_parameter_calibration(detail::six_parameter_from_x(x, condition_number, frame));
  } else {
    const Eigen::SelfAdjointEigenSolver<quadric_moments> eigen(s);
    const auto& ev = eigen.eigenvalues();  // ascending: the squared singular values of D
    condition_number = ev(1) > 0 ? std::sqrt(ev(9) / ev(1)) : INFINITY;
    calibration = detail::ellipsoid_from_quadric(eigen.eigenvectors().col(0), frame);
  }
  fit_result result;
  if (method == fit_method::ellipsoid_lm) {
    // The refinement on the reservoir; its checks (count, coverage) repeat on the reservoir.
    result = refine_geometric(reservoir_, calibration, options);
  } else {
    result = detail::finish(reservoir_, method, calibration, condition_number, frame, options);
  }
  result.quality.samples = count_;
  return result;
}

}  // namespace magfx::ref
