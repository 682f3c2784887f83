// Names of the fit refusal reasons.
#include "magfx/ref/fit_error.hpp"

namespace magfx::ref {

std::string_view to_string(fit_refusal r) {
  switch (r) {
    case fit_refusal::too_few_samples:
      return "too few samples";
    case fit_refusal::not_finite:
      return "non-finite sample";
    case fit_refusal::poor_coverage:
      return "poor coverage";
    case fit_refusal::not_an_ellipsoid:
      return "quadric is not an ellipsoid";
    case fit_refusal::not_positive_definite:
      return "matrix is not positive definite";
    case fit_refusal::implausible_radius:
      return "implausible radius";
    case fit_refusal::no_convergence:
      return "no convergence";
  }
  return "unknown refusal";
}

}  // namespace magfx::ref
