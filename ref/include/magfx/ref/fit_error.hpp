// FitError: why a calibration fit refused its data instead of returning numbers.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace magfx::ref {

/// The check that refused the data.
enum class FitRefusal {
  too_few_samples,        ///< Fewer samples than min_samples(method).
  not_finite,             ///< A sample holds NaN or Inf (its number is named).
  poor_coverage,          ///< Samples (nearly) in a plane: a flat spin; see FitOptions.
  not_an_ellipsoid,       ///< The fitted quadric is a hyperboloid, cylinder or empty.
  not_positive_definite,  ///< The calibration matrix is not symmetric positive definite.
  implausible_radius,     ///< Field radius or axis ratio outside FitOptions' bounds.
  no_convergence,         ///< Levenberg-Marquardt did not meet its stopping rule.
};

/// Short name of a refusal ("poor coverage", ...).
std::string_view to_string(FitRefusal r);

/// Thrown by the fits; what() reads "<reason>: <details>".
class FitError : public std::runtime_error {
 public:
  FitError(FitRefusal reason, const std::string& details)
      : std::runtime_error(std::string(to_string(reason)) + ": " + details), reason_(reason) {}
  /// Which check refused the data.
  FitRefusal reason() const noexcept { return reason_; }

 private:
  FitRefusal reason_;
};

}  // namespace magfx::ref
