// fit() over samples that arrive one at a time, in memory that does not grow with their number
// (magfx calibrate reads its recording this way).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "magfx/ref/fit.hpp"

namespace magfx::ref {

/// Accumulates samples for fit(). Up to `reservoir_capacity` samples it keeps them all, and fit()
/// is exactly ref::fit() on them. Beyond that it keeps:
///  - the count, mean and covariance of all samples (Welford): the frame and the input checks;
///  - the 10x10 moment matrix D^T D of fit_ellipsoid's design rows over all samples, in a
///    provisional frame (the first reservoir_capacity samples) mapped exactly to the final one at
///    the end: the algebraic ellipsoid (smallest eigenvector of D^T D instead of the SVD of D) and
///    the six-parameter fit (its normal equations are a part of the same matrix) use all samples;
///  - a uniform reservoir of reservoir_capacity samples (Vitter's algorithm R, splitmix64 from
///    `seed`, so the same input gives the same result): the Levenberg-Marquardt refinement of
///    ellipsoid_lm and the quality figures (residual spread, fit error, coverage) use it.
/// quality.samples is always the number of samples added.
class fit_stream {
 public:
  static constexpr std::size_t default_reservoir_capacity = 65536;
  static constexpr std::uint64_t default_seed = 0x6d61676678ULL;  // "magfx"

  explicit fit_stream(std::size_t reservoir_capacity = default_reservoir_capacity,
                      std::uint64_t seed = default_seed);

  /// One more sample (a NaN or Inf is refused by fit(), naming its 1-based number).
  void add(const vec3& m);
  [[nodiscard]] std::size_t count() const noexcept { return count_; }
  /// True while every sample added is still held (fit() is then the batch fit).
  [[nodiscard]] bool holds_all() const noexcept { return count_ <= capacity_; }

  /// fit(samples, method, options) for the samples added (see the class comment).
  [[nodiscard]] fit_result fit(fit_method method, const fit_options& options = {}) const;

 private:
  void start_moments();

  std::size_t capacity_;
  std::uint64_t rng_;
  std::size_t count_ = 0;
  std::size_t first_not_finite_ = 0;  // 1-based; 0: none
  std::vector<vec3> reservoir_;
  vec3 mean_ = vec3::Zero();
  mat3 m2_ = mat3::Zero();  // sum of (m - mean)(m - mean)^T (Welford)
  vec3 centre0_ = vec3::Zero();
  double scale0_ = 1;  // the provisional frame of the moments
  Eigen::Matrix<double, 10, 10> moments_ = Eigen::Matrix<double, 10, 10>::Zero();
};

}  // namespace magfx::ref
