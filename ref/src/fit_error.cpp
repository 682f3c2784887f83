// Names of the fit refusal reasons.
#include "magfx/ref/fit_error.hpp"

namespace magfx::ref {

std::string_view to_string(FitRefusal r) {
  switch (r) {
    case FitRefusal::too_few_samples:
      return "too few samples";
    case FitRefusal::not_finite:
      return "non-finite sample";
    case FitRefusal::poor_coverage:
      return "poor coverage";
    case FitRefusal::not_an_ellipsoid:
      return "quadric is not an ellipsoid";
    case FitRefusal::not_positive_definite:
      return "matrix is not positive definite";
    case FitRefusal::implausible_radius:
      return "implausible radius";
    case FitRefusal::no_convergence:
      return "no convergence";
  }
  return "unknown refusal";
}

}  // namespace magfx::ref
