// Residual compass deviation, the paper's eq. 4 with its typo fixed (E cos 2MK), its least-squares
// fit from a swing, and declination.
//
//   std::vector<swing_point> swing = {{ck0, 0.0}, {ck45, 45.0}, ...};   // compass vs known heading
//   deviation_fit f = fit_deviation(swing);
//   double mk = f.model.apply(ck);                  // magnetic heading, [0, 360)
//   double sd_b = f.standard_error.B;               // degrees; f.table: Delta at 0, 45, .., 315
//   double th = true_heading_deg(mk, 3.5);          // + declination (east positive)
//
// As docs/conventions.md fixes it, Delta is a function of the calibrated compass heading CK:
//   MK = CK + Delta(CK),  Delta = A + B sin CK + C cos CK + D sin 2CK + E cos 2CK  (degrees).
#pragma once

#include <array>
#include <limits>
#include <span>

namespace magfx::ref {

/// Eq. 4 coefficients in degrees: A constant, B/C semicircular, D/E quadrantal.
struct deviation_model {
  double A = 0.0, B = 0.0, C = 0.0, D = 0.0, E = 0.0;
  /// Delta(CK) in degrees.
  double delta(double compass_deg) const;
  /// MK = wrap(CK + Delta(CK)), in [0, 360).
  double apply(double compass_deg) const;
};

/// One swing observation: the compass reading and the known magnetic heading, degrees.
struct swing_point {
  double compass_deg;
  double magnetic_deg;
};

/// Standard errors of the fitted A..E in degrees: sqrt of the diagonal of s^2 (H^T H)^-1, with
/// s^2 the residual variance on n - 5 degrees of freedom. NaN when n = 5 (nothing to estimate
/// s from).
struct deviation_standard_errors {
  static constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();
  double A = kUnknown, B = kUnknown, C = kUnknown, D = kUnknown, E = kUnknown;
};

/// One entry of the paper's residual-deviation table: the fitted Delta at a compass heading.
struct residual_deviation {
  double compass_deg;
  double delta_deg;
  double standard_error_deg;  ///< of delta_deg, from the coefficients' covariance (NaN as above)
};

/// The paper's swing and table headings: 0, 45, ..., 315 degrees.
inline constexpr std::array<double, 8> kSwingHeadingsDeg = {0, 45, 90, 135, 180, 225, 270, 315};

/// Known headings at most this far apart (degrees, around the circle) count as one heading.
inline constexpr double kDistinctHeadingDeg = 1.0;

/// A fitted model and its quality.
struct deviation_fit {
  deviation_model model;
  double rms_residual_deg = 0.0;  ///< RMS of (MK - model.apply(CK)) wrapped to [-180, 180)
  double condition = 0.0;         ///< 2-norm condition number of the design matrix
  int degrees_of_freedom = 0;     ///< swing points - 5
  deviation_standard_errors standard_error;
  std::array<residual_deviation, 8> table{};  ///< Delta at kSwingHeadingsDeg
};

/// Least squares (Householder QR with column pivoting) of wrap_signed(MK - CK) on
/// [1, sin CK, cos CK, sin 2CK, cos 2CK]. Throws std::invalid_argument with the reason for fewer
/// than 5 points, NaN/Inf, fewer than 5 distinct known headings (kDistinctHeadingDeg apart),
/// known headings all within a half-circle (any closed 180-degree arc: the fit would extrapolate
/// over the other half), an ill-conditioned heading set (condition > 1e6), and for a |Delta|
/// residual over 90 degrees (a swing whose pairs do not belong together).
deviation_fit fit_deviation(std::span<const swing_point> swing);

/// True heading = wrap(MK + declination), declination east positive, degrees.
double true_heading_deg(double magnetic_deg, double declination_deg);

}  // namespace magfx::ref
