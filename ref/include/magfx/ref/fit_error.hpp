// fit_error: why a calibration fit refused its data instead of returning numbers.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace magfx::ref {

/// The check that refused the data.
enum class fit_refusal {
  too_few_samples,        ///< Fewer samples than min_samples(method).
  not_finite,             ///< A sample holds NaN or Inf (its number is named).
  poor_coverage,          ///< Samples (nearly) in a plane: a flat spin; see fit_options.
  not_an_ellipsoid,       ///< The fitted quadric is a hyperboloid, cylinder or empty.
  not_positive_definite,  ///< The calibration matrix is not symmetric positive definite.
  implausible_radius,     ///< Field radius or axis ratio outside fit_options' bounds.
  no_convergence,         ///< Levenberg-Marquardt did not meet its stopping rule.
};

/// Short name of a refusal ("poor coverage", ...).
std::string_view to_string(fit_refusal r);

/// Thrown by the fits; what() reads "<reason>: <details>".
class fit_error : public std::runtime_error {
 public:
  fit_error(fit_refusal reason, const std::string& details)
      : std::runtime_error(std::string(to_string(reason)) + ": " + details), reason_(reason) {}
  /// Which check refused the data.
  fit_refusal reason() const noexcept { return reason_; }

 private:
  fit_refusal reason_;
};

}  // namespace magfx::ref
