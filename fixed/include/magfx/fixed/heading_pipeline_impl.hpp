// Definitions of heading_pipeline (included by heading_pipeline.hpp; not for direct use).
#pragma once

#include <algorithm>

#include "magfx/fixed/heading_pipeline.hpp"

namespace magfx::fixed {

namespace detail {

/// Throws unless v fits `bits` signed bits; the field's name (field_name()) is only built then.
template <class FieldName>
inline void check_signed(FieldName field_name, std::int64_t v, int bits) {
  const std::int64_t lim = std::int64_t{1} << (bits - 1);
  if (v < -lim || v >= lim)
    throw std::out_of_range(field_name() + " = " + std::to_string(v) + " is outside signed " +
                            std::to_string(bits) + "-bit range");
}

inline void check_constant(const std::string& field, std::int64_t raw, const qformat& f) {
  if (!f.contains(raw))
    throw spec_error("constants: " + field + " = " + std::to_string(raw) + " (raw) is outside " +
                     f.name() + " (" + std::to_string(f.width) + " bits)");
}

inline cordic_rotate_config rotate_config(const cordic_spec& c, int vector_bits, int angle_bits,
                                          rounding r) {
  cordic_rotate_config cfg;
  cfg.vector_bits = vector_bits;
  cfg.angle_bits = angle_bits;
  cfg.iterations = c.iterations;
  cfg.xy_guard_bits = c.guard_bits;
  cfg.angle_guard_bits = c.angle_guard_bits;
  cfg.final_rounding = r;
  return cfg;
}

inline cordic_atan2_config atan2_config(const cordic_spec& c, int input_bits, int angle_bits,
                                        rounding r, bool compensate_gain) {
  cordic_atan2_config cfg;
  cfg.input_bits = input_bits;
  cfg.angle_bits = angle_bits;
  cfg.iterations = c.iterations;
  cfg.xy_guard_bits = c.guard_bits;
  cfg.angle_guard_bits = c.angle_guard_bits;
  cfg.final_rounding = r;
  cfg.compensate_gain = compensate_gain;
  return cfg;
}

inline const pipeline_spec& validated(const pipeline_spec& s) {
  s.validate();
  return s;
}

/// requantize(raw, raw_frac, to, site) with shift = raw_frac - to.frac in [0, 63): the same
/// rounding, telemetry observation and fit, in 64-bit arithmetic.
[[gnu::always_inline]] constexpr std::int64_t rq64(std::int64_t raw, int shift, const qformat& to,
                                                   overflow_site* site) noexcept {
  const std::int64_t v = shift > 0 ? shift_right(raw, shift, to.round) : raw;
  if (site != nullptr) site->observe(v, to.width, to.is_signed, to.ovf);
  return fit_to_width64(v, to.width, to.is_signed, to.ovf);
}

/// True if a shift of a requantisation may take the 64-bit path.
constexpr bool shift64(int shift) noexcept {
  return shift >= 0 && shift < 63;
}

}  // namespace detail

inline heading_pipeline::heading_pipeline(const pipeline_spec& spec,
                                          const pipeline_constants& constants,
                                          const pipeline_options& options)
    : spec_(detail::validated(spec)),
      k_(constants),
      heading_atan2_(detail::atan2_config(spec.heading_cordic, spec.level.width, spec.heading_bits,
                                          spec.heading_rounding, false)) {
  const pipeline_spec& s = spec_;
  // The centred field is exact: one bit more than the wider of the shifted reading and the offset.
  centred_fmt_ = {std::max(s.mag_bits + s.offset.frac, s.offset.width) + 1, s.offset.frac, true,
                  rounding::trunc_to_neg_inf, overflow::wrap};
  mac_ = {s.matrix, centred_fmt_, s.calibrated, s.matrix_accumulation};
  if (s.sensors == 2) ++mac_.a.frac;  // averaging two sensors: coefficients weigh one half each
  if (const std::string e = mac_.validate(3 * s.sensors); !e.empty())
    throw spec_error("matrix: " + e);

  for (int n = 0; n < s.sensors; ++n) {
    const auto& sc = k_.sensor[static_cast<std::size_t>(n)];
    const std::string p = "sensor[" + std::to_string(n) + "].";
    for (std::size_t i = 0; i < 3; ++i)
      detail::check_constant(p + "offset[" + std::to_string(i) + "]", sc.offset[i], s.offset);
    for (std::size_t i = 0; i < 9; ++i)
      detail::check_constant(p + "matrix[" + std::to_string(i) + "]", sc.matrix[i], s.matrix);
  }
  if (s.deviation) {
    for (std::size_t i = 0; i < 5; ++i)
      detail::check_constant(std::string("deviation.") + "ABCDE"[i], k_.deviation[i],
                             s.deviation_coef);
    detail::check_constant("declination", k_.declination, s.deviation_coef);
    deviation_sincos_.emplace(detail::rotate_config(s.deviation_cordic, s.deviation_trig.width,
                                                    s.heading_bits, s.deviation_trig.round));
  }
  if (s.attitude == attitude_source::accelerometer) {
    // pitch = atan2(a_x, -a_z): -a_z needs one more bit; roll = atan2(-a_y, r) with
    // r = |(a_x, -a_z)| < 2^(accel_bits + 1/2), so two more bits.
    pitch_atan2_.emplace(detail::atan2_config(s.attitude_cordic, s.accel_bits + 1, s.attitude_bits,
                                              s.attitude_rounding, true));
    roll_atan2_.emplace(detail::atan2_config(s.attitude_cordic, s.accel_bits + 2, s.attitude_bits,
                                             s.attitude_rounding, false));
  }
  tilt_sincos_.emplace(
      detail::rotate_config(s.tilt_cordic, s.trig.width, s.attitude_bits, s.trig.round));
  if (s.tilt == tilt_form::cordic_rotation) {
    pitch_rotate_.emplace(
        detail::rotate_config(s.tilt_cordic, s.calibrated.width, s.attitude_bits, s.level.round));
    roll_rotate_.emplace(detail::rotate_config(s.tilt_cordic, s.calibrated.width + 1,
                                               s.attitude_bits, s.level.round));
  }
  if (options.memoise_sincos) {
    if (s.tilt == tilt_form::eq5_sincos && sincos_table::fits(tilt_sincos_->config()))
      tilt_table_ = sincos_table::shared(*tilt_sincos_);
    if (deviation_sincos_ && sincos_table::fits(deviation_sincos_->config()))
      deviation_table_ = sincos_table::shared(*deviation_sincos_);
  }

  // int64 plan. Matrix: the exact accumulator width bounds every sum. Tilt: |c| < 2^(cw-1),
  // |trig| < 2^(tw-1), |product| < 2^(pw-1), so each aligned sum stays below 2^62. Deviation:
  // |sum| < 5 2^(coef.width + dtrig.width - 2).
  using detail::shift64;
  plan_.cal_shift = mac_.acc_frac() - s.calibrated.frac;
  plan_.calibrate = !mac_.acc.round_products && mac_.acc.acc_width == 0 &&
                    mac_.full_acc_width(3 * s.sensors) <= 63 && shift64(plan_.cal_shift);
  const int tf = s.trig.frac, pf = s.trig_product.frac, cf = s.calibrated.frac;
  const int f = std::max(tf, pf);
  const int cw = s.calibrated.width, tw = s.trig.width, pw = s.trig_product.width;
  plan_.prod_shift = 2 * tf - pf;
  plan_.x_shift = cf + tf - s.level.frac;
  plan_.y_shift = cf + f - s.level.frac;
  plan_.align_product = std::int64_t{1} << (f - pf);
  plan_.align_trig = std::int64_t{1} << (f - tf);
  plan_.tilt = 2 * tw <= 63 && cw + tw <= 63 && cw + std::max(pw + f - pf, tw + f - tf) <= 63 &&
               shift64(plan_.prod_shift) && shift64(plan_.x_shift) && shift64(plan_.y_shift);
  plan_.dev_shift = s.deviation_coef.frac + s.deviation_trig.frac;
  plan_.correct =
      s.deviation_coef.width + s.deviation_trig.width + 1 <= 63 && shift64(plan_.dev_shift);
}

inline void heading_pipeline::attach_telemetry(overflow_telemetry* t) {
  if (t == nullptr) {
    sites_ = {};
    return;
  }
  sites_.calibrated = &t->site("calibrated");
  sites_.trig_product = &t->site("tilt.trig_product");
  sites_.level = &t->site("level");
}

inline void heading_pipeline::check_input(const pipeline_input& in) const {
  for (int n = 0; n < spec_.sensors; ++n)
    for (std::size_t i = 0; i < 3; ++i)
      detail::check_signed(
          [&] { return "mag[" + std::to_string(n) + "][" + std::to_string(i) + "]"; },
          in.mag[static_cast<std::size_t>(n)][i], spec_.mag_bits);
  if (spec_.attitude == attitude_source::angles) {
    const std::uint64_t lim = std::uint64_t{1} << spec_.attitude_bits;
    if (in.pitch >= lim || in.roll >= lim)
      throw std::out_of_range((in.pitch >= lim ? "pitch = " + std::to_string(in.pitch)
                                               : "roll = " + std::to_string(in.roll)) +
                              " is not an unsigned " + std::to_string(spec_.attitude_bits) +
                              "-bit binary angle");
  } else {
    for (std::size_t i = 0; i < 3; ++i)
      detail::check_signed([&] { return "accel[" + std::to_string(i) + "]"; }, in.accel[i],
                           spec_.accel_bits);
  }
}

inline void heading_pipeline::centre(const pipeline_input& in, pipeline_stages& st) const noexcept {
  for (int n = 0; n < spec_.sensors; ++n) {
    const auto s = static_cast<std::size_t>(n);
    for (std::size_t i = 0; i < 3; ++i)
      st.centred[s][i] =
          in.mag[s][i] * (std::int64_t{1} << spec_.offset.frac) - k_.sensor[s].offset[i];
  }
}

inline void heading_pipeline::calibrate(pipeline_stages& st) const noexcept {
  const auto& m0 = k_.sensor[0].matrix;
  if (plan_.calibrate) {
    for (std::size_t j = 0; j < 3; ++j) {
      std::int64_t acc = 0;
      for (std::size_t sn = 0; sn < static_cast<std::size_t>(spec_.sensors); ++sn) {
        const auto& m = k_.sensor[sn].matrix;
        for (std::size_t i = 0; i < 3; ++i) acc += m[3 * j + i] * st.centred[sn][i];
      }
      st.calibrated[j] = detail::rq64(acc, plan_.cal_shift, spec_.calibrated, sites_.calibrated);
    }
    return;
  }
  if (spec_.sensors == 1) {
    for (std::size_t j = 0; j < 3; ++j)
      st.calibrated[j] =
          dot(m0.data() + 3 * j, 1, st.centred[0].data(), 1, 3, mac_, sites_.calibrated);
    return;
  }
  const auto& m1 = k_.sensor[1].matrix;
  for (std::size_t j = 0; j < 3; ++j) {
    const std::array<std::int64_t, 6> a{m0[3 * j], m0[3 * j + 1], m0[3 * j + 2],
                                        m1[3 * j], m1[3 * j + 1], m1[3 * j + 2]};
    const std::array<std::int64_t, 6> b{st.centred[0][0], st.centred[0][1], st.centred[0][2],
                                        st.centred[1][0], st.centred[1][1], st.centred[1][2]};
    st.calibrated[j] = dot(a.data(), 1, b.data(), 1, 6, mac_, sites_.calibrated);
  }
}

inline void heading_pipeline::attitude(const pipeline_input& in, pipeline_stages& st) const {
  if (spec_.attitude == attitude_source::angles) {
    st.pitch = in.pitch;
    st.roll = in.roll;
    return;
  }
  // Gravity g = -a (docs/conventions.md): pitch = atan2(-g_x, g_z), roll = atan2(g_y, |(g_x,
  // g_z)|).
  const cordic_atan2_result p = (*pitch_atan2_)(in.accel[0], -in.accel[2]);
  st.pitch = p.angle;
  st.roll = (*roll_atan2_)(-in.accel[1], p.magnitude).angle;
}

inline void heading_pipeline::tilt(pipeline_stages& st) const {
  const auto& c = st.calibrated;
  if (spec_.tilt == tilt_form::cordic_rotation) {
    // (Mx2, z') = R(-pitch) (x, z); (My2, Mz2) = R(roll) (y, z'): eq. 5 as two rotations.
    const cordic_vec2 r1 =
        pitch_rotate_->rotate(c[0], c[2], negate_angle(st.pitch, spec_.attitude_bits));
    const cordic_vec2 r2 = roll_rotate_->rotate(c[1], r1.y, st.roll);
    tilt_level_rotated(st, r1, r2);
    return;
  }
  const cordic_vec2 p = tilt_trig(st.pitch);
  const cordic_vec2 r = tilt_trig(st.roll);
  st.cos_pitch = p.x;
  st.sin_pitch = p.y;
  st.cos_roll = r.x;
  st.sin_roll = r.y;
  tilt_products(st);
  tilt_level(st);
}

inline void heading_pipeline::tilt_level_rotated(pipeline_stages& st, const cordic_vec2& r1,
                                                 const cordic_vec2& r2) const noexcept {
  const int cf = spec_.calibrated.frac;
  st.rotated_z = r1.y;
  st.level_x = requantize(static_cast<i128>(r1.x), cf, spec_.level, sites_.level);
  st.level_y = requantize(static_cast<i128>(r2.x), cf, spec_.level, sites_.level);
}

inline void heading_pipeline::tilt_products(pipeline_stages& st) const noexcept {
  if (plan_.tilt) {
    st.sin_roll_sin_pitch = detail::rq64(st.sin_roll * st.sin_pitch, plan_.prod_shift,
                                         spec_.trig_product, sites_.trig_product);
    st.sin_roll_cos_pitch = detail::rq64(st.sin_roll * st.cos_pitch, plan_.prod_shift,
                                         spec_.trig_product, sites_.trig_product);
    return;
  }
  const int tf = spec_.trig.frac;
  st.sin_roll_sin_pitch = requantize(static_cast<i128>(st.sin_roll) * st.sin_pitch, 2 * tf,
                                     spec_.trig_product, sites_.trig_product);
  st.sin_roll_cos_pitch = requantize(static_cast<i128>(st.sin_roll) * st.cos_pitch, 2 * tf,
                                     spec_.trig_product, sites_.trig_product);
}

inline void heading_pipeline::tilt_level(pipeline_stages& st) const noexcept {
  const auto& c = st.calibrated;
  if (plan_.tilt) {  // the same exact sums in int64
    st.level_x = detail::rq64(c[0] * st.cos_pitch + c[2] * st.sin_pitch, plan_.x_shift, spec_.level,
                              sites_.level);
    const std::int64_t my2 =
        (c[0] * st.sin_roll_sin_pitch - c[2] * st.sin_roll_cos_pitch) * plan_.align_product +
        c[1] * st.cos_roll * plan_.align_trig;
    st.level_y = detail::rq64(my2, plan_.y_shift, spec_.level, sites_.level);
    return;
  }
  const int cf = spec_.calibrated.frac;
  const cordic_vec2 p{st.cos_pitch, st.sin_pitch}, r{st.cos_roll, st.sin_roll};
  const int tf = spec_.trig.frac, pf = spec_.trig_product.frac;
  // Mx2 = Mx1 cos(pitch) + Mz1 sin(pitch), exact, one rounding.
  const i128 mx2 = static_cast<i128>(c[0]) * p.x + static_cast<i128>(c[2]) * p.y;
  st.level_x = requantize(mx2, cf + tf, spec_.level, sites_.level);
  // My2 = Mx1 sin(roll)sin(pitch) + My1 cos(roll) - Mz1 sin(roll)cos(pitch), terms aligned exactly.
  const int f = std::max(tf, pf);
  const i128 my2 = (static_cast<i128>(c[0]) * st.sin_roll_sin_pitch -
                    static_cast<i128>(c[2]) * st.sin_roll_cos_pitch) *
                       (i128{1} << (f - pf)) +
                   static_cast<i128>(c[1]) * r.x * (i128{1} << (f - tf));
  st.level_y = requantize(my2, cf + f, spec_.level, sites_.level);
}

inline void heading_pipeline::heading(pipeline_stages& st) const {
  // Heading clockwise from north: psi = atan2(-My2, Mx2) = -atan2(My2, Mx2) mod one turn.
  const std::uint64_t a = heading_atan2_(st.level_y, st.level_x).angle;
  st.magnetic_heading = negate_angle(a, spec_.heading_bits);
}

inline void heading_pipeline::correct(pipeline_stages& st) const noexcept {
  const int w = spec_.heading_bits;
  if (!spec_.deviation) {
    st.correction = 0;
    st.heading = st.magnetic_heading;
    return;
  }
  // Delta = A + B sin CK + C cos CK + D sin 2CK + E cos 2CK (eq. 4) plus declination, exact in
  // coef.frac + trig.frac fraction bits, rounded once to whole heading LSBs.
  const cordic_vec2 t1 = deviation_trig(st.magnetic_heading);
  const cordic_vec2 t2 =
      deviation_trig(wrap_angle(static_cast<std::int64_t>(st.magnetic_heading << 1), w));
  correct_sum(st, t1, t2);
}

inline void heading_pipeline::correct_sum(pipeline_stages& st, const cordic_vec2& t1,
                                          const cordic_vec2& t2) const noexcept {
  const int w = spec_.heading_bits;
  const auto& d = k_.deviation;
  const int tf = spec_.deviation_trig.frac;
  if (plan_.correct) {  // shift_right's 64-bit and 128-bit forms agree for shifts below 63
    const std::int64_t sum = (d[0] + k_.declination) * (std::int64_t{1} << tf) + d[1] * t1.y +
                             d[2] * t1.x + d[3] * t2.y + d[4] * t2.x;
    st.correction = shift_right(sum, plan_.dev_shift, spec_.deviation_rounding);
    st.heading = wrap_angle(static_cast<std::int64_t>(st.magnetic_heading) + st.correction, w);
    return;
  }
  const i128 sum = static_cast<i128>(d[0] + k_.declination) * (i128{1} << tf) +
                   static_cast<i128>(d[1]) * t1.y + static_cast<i128>(d[2]) * t1.x +
                   static_cast<i128>(d[3]) * t2.y + static_cast<i128>(d[4]) * t2.x;
  st.correction = static_cast<std::int64_t>(
      shift_right(sum, spec_.deviation_coef.frac + tf, spec_.deviation_rounding));
  st.heading = wrap_angle(static_cast<std::int64_t>(st.magnetic_heading) + st.correction, w);
}

}  // namespace magfx::fixed
