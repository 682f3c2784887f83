// The analytic error budget of a pipeline spec: a worst-case bound per stage on the heading error
// as a function of the horizontal field magnitude H and the field magnitude |M|
// (docs/error-budget.md derives every term).
//
//   budget_conditions c = conditions_for(spec, envelope);   // or fill by hand: H_min, |M|max, ...
//   error_budget b = analyse(spec, c);                       // b.datapath.heading_lsb: the bound
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "magfx/fixed/cordic_rotate.hpp"
#include "magfx/fixed/elaborated_spec.hpp"
#include "magfx/fixed/pipeline_spec.hpp"
#include "magfx/ref/deviation.hpp"

namespace magfx::analysis {

/// What the bound assumes about the inputs (the envelope the cross-check samples).
struct budget_conditions {
  double h_min_counts = 300.0 * 0.2588190451;  ///< weakest horizontal field (counts): 300 cos 75
  double max_field_counts = 30000.0;           ///< largest |M1| (counts)
  double max_inclination_deg = 75.0;           ///< |M1| <= H / cos(this)
  double matrix_norm = 1.1;          ///< bound on ||MR||_2 (maps a centred-reading error onto M1)
  double matrix_inv_norm = 1.1;      ///< bound on ||MR^-1||_2 (|M - MR0| <= this |M1|)
  ref::deviation_model deviation{};  ///< coefficient magnitudes drive the deviation terms (degrees)
  double declination_deg = 0.0;
  double noise_counts = 0.0;  ///< magnetometer noise sd per axis, counts (end to end)
  double noise_sigmas = 6.0;  ///< noise is bounded at this many sd of its 3-D norm
  /// Accelerometer attitude: |a| >= this many g (1 g = 2^(accel_bits - 2) counts), and
  /// |roll| <= max_roll_deg, so the pitch CORDIC sees |(a_x, a_z)| >= |a| cos(max roll).
  double min_accel_g = 1.0;
  double max_roll_deg = 60.0;
};

/// One term of the budget, in the unit of its stage.
struct budget_term {
  std::string stage;  ///< calibrated, level, magnetic, heading
  std::string scope;  ///< datapath, coefficients (implementation), sensor (end to end)
  std::string name;   ///< what it is
  double value = 0;   ///< its contribution (counts for field stages, output LSB for angles)
  std::string unit;   ///< "counts" or "LSB"
};

/// Bounds of the stage outputs: field errors as vector norms in counts, angles in output LSB.
struct stage_bounds {
  double calibrated_counts = 0;  ///< |M1 error| (3-D)
  double level_counts = 0;       ///< |(Mx2, My2) error|, at the largest field
  double magnetic_lsb = 0;       ///< CK at H_min
  double heading_lsb = 0;        ///< final heading at H_min
};

/// The whole budget of a spec under given conditions.
struct error_budget {
  budget_conditions conditions;
  std::vector<budget_term> terms;  ///< every term, datapath then coefficient then sensor terms
  stage_bounds datapath;           ///< fixed vs reference on the same inputs and coefficients
  stage_bounds implementation;     ///< + coefficient quantisation (reference with exact constants)
  stage_bounds end_to_end;         ///< + input quantisation and noise (fixed vs truth)
  double lsb_deg = 0;              ///< one output LSB in degrees
  /// The weakest horizontal field (counts) a sample whose status bit 4 is clear can have, per
  /// comparison: where the angle stages are evaluated (budget_model::weakest_clear_h).
  double clear_h_datapath = 0, clear_h_implementation = 0, clear_h_end_to_end = 0;
};

/// Which comparison a bound is for.
enum class budget_scope { datapath, implementation, end_to_end };

/// The accelerometer attitude units' bounds (docs/error-budget.md, "Attitude from the
/// accelerometer") over the budget's conditions: |a| >= min_accel_g, |roll| <= max_roll_deg.
struct attitude_cordic_bounds {
  double pitch_rad = 0;         ///< pitch unit: |pitch - atan2(a_x, -a_z)|
  double magnitude_counts = 0;  ///< its magnitude r: |r - |(a_x, a_z)||, counts
  double roll_rad = 0;  ///< |roll - atan2(-a_y, |(a_x, a_z)|)|: the roll unit's own and r's error
};

/// The bound as a function of (H, |M|) for one spec; constructed once (it builds the CORDIC units
/// whose own bounds it uses), then cheap to evaluate per sample. Thread-safe (const).
class budget_model {
 public:
  /// Throws fixed::spec_error for an invalid or dual-sensor spec.
  budget_model(const fixed::pipeline_spec& spec, const budget_conditions& c);
  /// Stage bounds at horizontal field h and magnitude m (counts); terms appended to `out`.
  [[nodiscard]] stage_bounds at(double h, double m, budget_scope scope,
                                std::vector<budget_term>* out = nullptr) const;
  [[nodiscard]] const fixed::pipeline_spec& spec() const noexcept { return s_; }
  /// The weakest reference (datapath, implementation) or true (end to end) horizontal field of a
  /// sample whose status bit 4 is clear: the heading CORDIC's magnitude >= the spec's threshold
  /// bounds |(level_x, level_y)| from below (less the CORDIC's magnitude error), and the level
  /// error of the scope at |M| = m (noise included end to end) bounds the reference from it.
  [[nodiscard]] double weakest_clear_h(double m, budget_scope scope) const;
  /// The accelerometer attitude units' bounds (all 0 for angle inputs).
  [[nodiscard]] const attitude_cordic_bounds& attitude_bounds() const noexcept { return attitude_; }

 private:
  // The stages of at(), in pipeline order: each takes the previous stage's bound.
  double calibrated_bound(double m, budget_scope scope, std::vector<budget_term>* out) const;
  double level_bound(double cal, double m, budget_scope scope, std::vector<budget_term>* out) const;
  double magnetic_bound(double h, double lev, std::vector<budget_term>* out) const;
  double heading_bound(double ck, budget_scope scope, std::vector<budget_term>* out) const;
  // Bounds of the accelerometer attitude units.
  [[nodiscard]] attitude_cordic_bounds attitude_cordic_error(const fixed::elaborated_spec& e) const;

  fixed::pipeline_spec s_;
  budget_conditions c_;
  double lsb_rad_ = 0, lsb_per_deg_ = 0;
  double tilt_trig_err_ = 0, dev_trig_err_ = 0;  // sin/cos component bounds, fractions of 1
  std::optional<fixed::cordic_rotate> pitch_rot_, roll_rot_;  // cordic_rotation tilt form
  attitude_cordic_bounds attitude_;
  double attitude_cordic_rad_ = 0;  // accelerometer attitude: pitch + roll CORDIC error bound
};

/// Exact worst sin/cos component error (fraction of 1) of the CORDIC sin/cos unit `c` over
/// every angle of c.angle_bits, by enumeration (2 threads, cached per configuration).
double sincos_max_error(const fixed::cordic_rotate_config& c);

/// Attitude widths up to this use the enumerated tilt sin/cos error (tighter than the unit's
/// analytic bound, and still a worst case); wider ones use cordic_rotate::error_bound_lsb.
inline constexpr int max_enumerated_angle_bits = 24;

/// The budget at the envelope's worst case: field stages at |M| = max_field_counts, angle stages
/// at H = h_min_counts with |M| = min(H / cos(max_inclination), max_field_counts).
error_budget analyse(const fixed::pipeline_spec& spec, const budget_conditions& c);

/// The budget as a plain-text table beside nothing (see cross_check_table for the measured side).
std::string budget_text(const error_budget& b);

}  // namespace magfx::analysis
