// The elaborated spec: every unit configuration and internal width that follows from a
// pipeline_spec, derived once. fixed::heading_pipeline, both rtl-models, the HDL generator, the
// error budget, the spec search and the vector blocks read these fields instead of re-deriving
// them, so the models agree by construction. docs/pipeline.md ("Derived widths") gives each
// field as a formula; tests/fixed/unit_elaborated_spec.cpp checks the two against each other.
//
//   magfx::fixed::elaborated_spec e(spec);   // validates the spec
//   int w = e.centred.width;                  // max(mag_bits + offset.frac, offset.width) + 1
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "magfx/fixed/cordic_atan2.hpp"
#include "magfx/fixed/cordic_rotate.hpp"
#include "magfx/fixed/matrix.hpp"
#include "magfx/fixed/pipeline_spec.hpp"
#include "magfx/fixed/qformat.hpp"

namespace magfx::fixed {

/// Accumulator of each multiply-accumulate stage: true selects std::int64_t (every exact
/// intermediate of that stage fits 63 bits for every input and each requantisation shift lies in
/// [0, 63)), false i128. Never changes a bit, only the speed of the software model.
struct int64_plan {
  bool calibrate = false;  ///< the calibration matrix x centred field
  bool tilt = false;       ///< eq5_sincos trig products and level sums
  bool correct = false;    ///< the deviation sum
  friend bool operator==(const int64_plan&, const int64_plan&) = default;
};

/// Every derived configuration and width of one spec. Units the spec does not use are empty.
struct elaborated_spec {
  /// Validates `s` (spec_error naming the field) and derives every field below.
  explicit elaborated_spec(const pipeline_spec& s);

  /// Centred field d = mag 2^offset.frac - offset, exact: one bit more than the wider operand.
  qformat centred;
  /// Calibration matrix x centred field -> calibrated (dual: coefficients weigh one half, so
  /// their frac is one more, and the dot product has 6 terms).
  mac_config calibration_mac;
  /// Terms of each calibration dot product: 3 per sensor (a latency input of both rtl-models).
  int calibration_terms = 3;

  /// Accelerometer source only: pitch = atan2(a_x, -a_z), whose -a_z needs one more bit.
  std::optional<cordic_atan2_config> attitude_pitch;
  /// roll = atan2(-a_y, r), r = |(a_x, -a_z)| < 2^(accel_bits + 1/2): two more bits.
  std::optional<cordic_atan2_config> attitude_roll;
  /// Width of the accelerometer magnitude r: the pitch unit's magnitude_bits (accel_bits + 2).
  int attitude_magnitude_bits = 0;

  /// Tilt sin/cos of pitch and roll: Q2.(trig.width-2), rounded to the trig format (always built).
  cordic_rotate_config tilt_sincos;
  /// cordic_rotation only: R(-pitch)(Mx1, Mz1), inputs calibrated.width bits, rounded as level.
  std::optional<cordic_rotate_config> tilt_pitch_rotate;
  /// cordic_rotation only: R(roll)(My1, z'), z' being the pitch rotation's (B+1)-bit output.
  std::optional<cordic_rotate_config> tilt_roll_rotate;
  /// Width of the pitch rotation's outputs (x' and rotated_z): calibrated.width + 1 (defined for
  /// every spec; used by cordic_rotation). The Verilog rounds them into the unit's result_bits()
  /// (calibrated.width + 2) and passes z' on at this width.
  int pitch_rotated_bits = 0;
  /// Width of the roll rotation's outputs: calibrated.width + 2 (the serial rtl-model's result
  /// registers take it for every spec); its result_bits() register is calibrated.width + 3.
  int roll_rotated_bits = 0;
  /// eq5_sincos: the exact aligned sum of My2 (and Mx2) before its rounding to level.
  int tilt_sum_bits = 0;
  /// eq5_sincos, the sums as the generated Verilog holds them (both architectures): Mx2 = c_x
  /// cos p + c_z sin p, two products of calibrated.width + trig.width bits, one bit more.
  int level_x_sum_bits = 0;
  /// My2 = (c_x srsp - c_z srcp) 2^(f - trig_product.frac) + c_y cos r 2^(f - trig.frac), f =
  /// max(trig.frac, trig_product.frac): one bit above the wider of its two aligned parts.
  int level_y_sum_bits = 0;

  /// Heading atan2(My2, Mx2): inputs level.width bits, no gain compensation (the magnitude is
  /// unused).
  cordic_atan2_config heading_atan2;

  /// Deviation only: sin/cos of CK and 2 CK, Q2.(deviation.trig.width-2), rounded to that format.
  std::optional<cordic_rotate_config> deviation_sincos;
  /// The exact deviation sum (A + declination) 2^tf + B sin + C cos + D sin2 + E cos2.
  int deviation_sum_bits = 0;
  /// A + declination: the sum of two deviation.coef words, one bit more.
  int deviation_offset_sum_bits = 0;
  /// The sum's first term (A + declination) 2^tf: deviation_offset_sum_bits aligned to tf.
  int deviation_constant_bits = 0;
  /// The correction round(sum / 2^(coef.frac + tf)) as a value: |corr| <= 3 2^(coef.width -
  /// coef.frac) (the rtl-models' register).
  int correction_bits = 0;
  /// The golden vectors' correction column: correction_bits + 1 (2 without deviation).
  int vector_correction_bits = 0;
  /// The generated Verilog's correction port: correction_bits + 3 (2 without deviation, the
  /// constant 0), which is the sum width less the rounding shift, plus one. The three correction
  /// widths come from the one value rule above and hold the same value; they differ only by the
  /// margin each consumer has always used (making them equal changes the Verilog port and the
  /// golden sets' column width).
  int hdl_correction_bits = 0;

  /// The raw thresholds of status bits 4 and 5 (status_word.hpp), from spec.status.
  status_thresholds status;

  int64_plan plan;

  // The width rules that callers need before (or without) validating a spec, e.g. a cost model
  // over candidate specs; the constructor derives the fields above from the same functions.
  /// max(mag_bits + offset.frac, offset.width) + 1.
  [[nodiscard]] static int centred_width(const pipeline_spec& s) noexcept {
    return std::max(s.mag_bits + s.offset.frac, s.offset.width) + 1;
  }
  /// Status bit 4's raw threshold for a horizontal field of `counts`: the heading CORDIC's x
  /// ends as K_n |(Mx2, My2)| (no gain compensation), so the threshold in its units is K_n
  /// counts in level LSBs, K_n = 2^30 / inverse_gain (the hardware's constant), rounded up.
  [[nodiscard]] static std::int64_t horizontal_threshold(const pipeline_spec& s, double counts) {
    const double k_scaled = std::ldexp(counts, s.level.frac + inverse_gain_bits) /
                            static_cast<double>(inverse_gain(s.heading_cordic.iterations));
    // Above 2^62 no magnitude reaches it (the registers have <= 62 bits): the bit is always set.
    return static_cast<std::int64_t>(std::ceil(std::min(k_scaled, 0x1p62)));
  }
  /// calibrated.width + 1: the pitch rotation's outputs, the roll rotation's inputs.
  [[nodiscard]] static int pitch_rotated_width(const pipeline_spec& s) noexcept {
    return cordic_rotate_config::rotated_bits(s.calibrated.width);
  }
  /// The pitch atan2's input width: -a_z of the most negative a_z needs one bit more than the
  /// accelerometer's `accel_bits`.
  [[nodiscard]] static int attitude_pitch_input_width(int accel_bits) noexcept {
    return accel_bits + 1;
  }

 private:
  void derive_calibration(const pipeline_spec& s);
  void derive_cordic_units(const pipeline_spec& s);
  void derive_sum_widths(const pipeline_spec& s);
  void choose_accumulators(const pipeline_spec& s) noexcept;
  void derive_status(const pipeline_spec& s);
};

namespace detail {

/// A CORDIC unit's config from the spec's sizing, the stage's angle width and output rounding.
template <class Config>
inline Config cordic_config(const cordic_spec& c, int angle_bits, rounding r) {
  Config cfg;
  cfg.angle_bits = angle_bits;
  cfg.iterations = c.iterations;
  cfg.xy_guard_bits = c.guard_bits;
  cfg.angle_guard_bits = c.angle_guard_bits;
  cfg.final_rounding = r;
  return cfg;
}

/// cfg.validate(), its refusal as a spec_error naming the spec's key ("heading.cordic.guard_bits")
/// rather than only the unit's config field.
template <class Config>
inline void validate_unit(const Config& cfg, const char* unit) {
  try {
    cfg.validate();
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    const char* key = what.find(": xy_guard_bits =") != std::string::npos      ? ".guard_bits"
                      : what.find(": angle_guard_bits =") != std::string::npos ? ".angle_guard_bits"
                      : what.find(": iterations =") != std::string::npos       ? ".iterations"
                                                                               : "";
    throw spec_error(std::string(unit) + key + ": " + what);
  }
}

inline cordic_rotate_config rotate_config(const char* unit, const cordic_spec& c, int vector_bits,
                                          int angle_bits, rounding r) {
  auto cfg = cordic_config<cordic_rotate_config>(c, angle_bits, r);
  cfg.vector_bits = vector_bits;
  validate_unit(cfg, unit);
  return cfg;
}

inline cordic_atan2_config atan2_config(const char* unit, const cordic_spec& c, int input_bits,
                                        int angle_bits, rounding r, bool compensate_gain) {
  auto cfg = cordic_config<cordic_atan2_config>(c, angle_bits, r);
  cfg.input_bits = input_bits;
  cfg.compensate_gain = compensate_gain;
  validate_unit(cfg, unit);
  return cfg;
}

}  // namespace detail

inline elaborated_spec::elaborated_spec(const pipeline_spec& s) {
  s.validate();
  // The heading unit first, then the matrix, then the other units: the order in which their
  // errors have always been reported.
  heading_atan2 = detail::atan2_config("heading.cordic", s.heading_cordic, s.level.width,
                                       s.heading_bits, s.heading_rounding, false);
  derive_calibration(s);
  derive_cordic_units(s);
  derive_sum_widths(s);
  choose_accumulators(s);
  derive_status(s);
}

inline void elaborated_spec::derive_calibration(const pipeline_spec& s) {
  centred = {centred_width(s), s.offset.frac, true, rounding::trunc_to_neg_inf, overflow::wrap};
  calibration_mac = {s.matrix, centred, s.calibrated, s.matrix_accumulation};
  if (s.sensors == 2) ++calibration_mac.a.frac;  // averaging two sensors: each weighs one half
  calibration_terms = 3 * s.sensors;
  if (const std::string e = calibration_mac.validate(calibration_terms); !e.empty())
    throw spec_error("matrix: " + e);
}

inline void elaborated_spec::derive_cordic_units(const pipeline_spec& s) {
  if (s.deviation)
    deviation_sincos =
        detail::rotate_config("deviation.cordic", s.deviation_cordic, s.deviation_trig.width,
                              s.heading_bits, s.deviation_trig.round);
  if (s.attitude == attitude_source::accelerometer) {
    attitude_pitch = detail::atan2_config("attitude.cordic", s.attitude_cordic,
                                          attitude_pitch_input_width(s.accel_bits), s.attitude_bits,
                                          s.attitude_rounding, true);
    attitude_magnitude_bits = attitude_pitch->magnitude_bits();
    attitude_roll =
        detail::atan2_config("attitude.cordic", s.attitude_cordic, attitude_magnitude_bits,
                             s.attitude_bits, s.attitude_rounding, false);
  }
  tilt_sincos = detail::rotate_config("tilt.cordic", s.tilt_cordic, s.trig.width, s.attitude_bits,
                                      s.trig.round);
  // A rotation's output is one bit wider than its input (|R v| <= sqrt2 |v|), so the roll
  // rotation, fed with the pitch rotation's z', takes and gives one bit more again.
  pitch_rotated_bits = pitch_rotated_width(s);
  roll_rotated_bits = cordic_rotate_config::rotated_bits(pitch_rotated_bits);
  if (s.tilt == tilt_form::cordic_rotation) {
    tilt_pitch_rotate = detail::rotate_config("tilt.cordic", s.tilt_cordic, s.calibrated.width,
                                              s.attitude_bits, s.level.round);
    tilt_roll_rotate = detail::rotate_config("tilt.cordic", s.tilt_cordic, pitch_rotated_bits,
                                             s.attitude_bits, s.level.round);
  }
}

inline void elaborated_spec::derive_sum_widths(const pipeline_spec& s) {
  // |Mx1 sin sin| + |My1 cos| + |Mz1 sin cos| < 3 2^(cw + f - 2) with the terms aligned to
  // f = max(trig.frac, trig_product.frac): two bits above the widest product.
  tilt_sum_bits = s.calibrated.width + std::max(s.trig.width, s.trig_product.width) + 2;
  const int cw = s.calibrated.width, tw = s.trig.width, pw = s.trig_product.width;
  const int tf = s.trig.frac, pf = s.trig_product.frac, f = std::max(tf, pf);
  level_x_sum_bits = cw + tw + 1;
  level_y_sum_bits = std::max(cw + pw + 1 + (f - pf), cw + tw + (f - tf)) + 1;
  // |A + declination| 2^tf < 2^(kw + tw - 2) and four products <= 2^(kw + tw - 3) each (|trig|
  // <= 1): the sum fits kw + tw + 1 bits; the registers keep two more.
  const int kw = s.deviation_coef.width, kf = s.deviation_coef.frac;
  deviation_sum_bits = kw + s.deviation_trig.width + 3;
  deviation_offset_sum_bits = kw + 1;
  deviation_constant_bits = deviation_offset_sum_bits + s.deviation_trig.frac;
  correction_bits = kw - kf + 3;
  // deviation.trig is Q2.(width-2) (validated), so the port's sum width less the rounding
  // shift, plus one, is kw + tw + 3 - (kf + tw - 2) + 1 = correction_bits + 3.
  vector_correction_bits = s.deviation ? correction_bits + 1 : 2;
  hdl_correction_bits = s.deviation ? correction_bits + 3 : 2;
}

inline void elaborated_spec::choose_accumulators(const pipeline_spec& s) noexcept {
  // Matrix: the exact accumulator width bounds every sum. Tilt: |c| < 2^(cw-1), |trig| <
  // 2^(tw-1), |product| < 2^(pw-1), so each aligned sum stays below 2^62. Deviation: |sum| <
  // 5 2^(coef.width + dtrig.width - 2).
  using detail::int64_shift;
  const mac_config& m = calibration_mac;
  plan.calibrate =
      m.exact_in_int64(calibration_terms) && int64_shift(m.acc_frac() - s.calibrated.frac);
  const int tf = s.trig.frac, pf = s.trig_product.frac, cf = s.calibrated.frac;
  const int f = std::max(tf, pf);
  const int cw = s.calibrated.width, tw = s.trig.width, pw = s.trig_product.width;
  plan.tilt = 2 * tw <= 63 && cw + tw <= 63 && cw + std::max(pw + f - pf, tw + f - tf) <= 63 &&
              int64_shift(2 * tf - pf) && int64_shift(cf + tf - s.level.frac) &&
              int64_shift(cf + f - s.level.frac);
  plan.correct = s.deviation_coef.width + s.deviation_trig.width + 1 <= 63 &&
                 int64_shift(s.deviation_coef.frac + s.deviation_trig.frac);
}

inline void elaborated_spec::derive_status(const pipeline_spec& s) {
  // Rounded up: a magnitude at or above it has H >= min_horizontal before the CORDIC's own error
  // (docs/error-budget.md accounts for that).
  status.min_horizontal_magnitude = horizontal_threshold(s, s.status.min_horizontal);
  const int g = s.accel_bits - 2;  // 1 g in counts: 2^(accelerometer_bits - 2)
  status.accel_lo = static_cast<std::int64_t>(std::ceil(std::ldexp(s.status.accel_window_lo, g)));
  status.accel_hi = static_cast<std::int64_t>(std::floor(std::ldexp(s.status.accel_window_hi, g)));
}

}  // namespace magfx::fixed
