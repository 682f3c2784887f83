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

/// requantize for an accumulator of type Acc: an int64 one takes the 64-bit form directly (the
/// pipeline's plan checked its shift once), an i128 one the general requantize.
template <class Acc>
[[gnu::always_inline]] constexpr std::int64_t requantize_acc(Acc v, int raw_frac, const qformat& to,
                                                             overflow_site* site,
                                                             bool* clipped) noexcept {
  if constexpr (is_int64_accumulator<Acc>)
    return requantize_int64(v, raw_frac - to.frac, to, site, clipped);
  else
    return requantize(v, raw_frac, to, site, clipped);
}

/// True if a signed `bits`-bit input word sits at its minimum or maximum.
constexpr bool at_rail(std::int64_t v, int bits) noexcept {
  const std::int64_t lim = std::int64_t{1} << (bits - 1);
  return v == -lim || v == lim - 1;
}

/// f.template operator()<Acc>() with Acc = std::int64_t if `int64`, else i128: one test that
/// turns the plan's choice into the accumulator type of a whole stage.
template <class F>
[[gnu::always_inline]] inline void with_accumulator(bool int64, F&& f) {
  if (int64)
    f.template operator()<std::int64_t>();
  else
    f.template operator()<i128>();
}

}  // namespace detail

inline heading_pipeline::heading_pipeline(const pipeline_spec& spec,
                                          const pipeline_constants& constants,
                                          const pipeline_options& options)
    : spec_(spec), elab_(spec), k_(constants), heading_atan2_(elab_.heading_atan2) {
  check_constants();
  build_cordic_units(options);
}

inline void heading_pipeline::check_constants() const {
  const pipeline_spec& s = spec_;
  for (int n = 0; n < s.sensors; ++n) {
    const auto& sc = k_.sensor[static_cast<std::size_t>(n)];
    const std::string p = "sensor[" + std::to_string(n) + "].";
    for (std::size_t i = 0; i < 3; ++i)
      detail::check_constant(p + "offset[" + std::to_string(i) + "]", sc.offset[i], s.offset);
    for (std::size_t i = 0; i < 9; ++i)
      detail::check_constant(p + "matrix[" + std::to_string(i) + "]", sc.matrix[i], s.matrix);
  }
  if (!s.deviation) return;
  for (std::size_t i = 0; i < 5; ++i)
    detail::check_constant(std::string("deviation.") + "ABCDE"[i], k_.deviation[i],
                           s.deviation_coef);
  detail::check_constant("declination", k_.declination, s.deviation_coef);
}

inline void heading_pipeline::build_cordic_units(const pipeline_options& options) {
  const elaborated_spec& e = elab_;
  if (e.deviation_sincos) deviation_sincos_.emplace(*e.deviation_sincos);
  if (e.attitude_pitch) pitch_atan2_.emplace(*e.attitude_pitch);
  if (e.attitude_roll) roll_atan2_.emplace(*e.attitude_roll);
  tilt_sincos_.emplace(e.tilt_sincos);
  if (e.tilt_pitch_rotate) pitch_rotate_.emplace(*e.tilt_pitch_rotate);
  if (e.tilt_roll_rotate) roll_rotate_.emplace(*e.tilt_roll_rotate);
  if (options.memoise_sincos) {
    if (spec_.tilt == tilt_form::eq5_sincos && sincos_table::fits(e.tilt_sincos))
      tilt_table_ = sincos_table::shared(*tilt_sincos_);
    if (deviation_sincos_ && sincos_table::fits(*e.deviation_sincos))
      deviation_table_ = sincos_table::shared(*deviation_sincos_);
  }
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
  bool rail = false;
  for (int n = 0; n < spec_.sensors; ++n) {
    const auto s = static_cast<std::size_t>(n);
    for (std::size_t i = 0; i < 3; ++i) {
      st.centred[s][i] =
          in.mag[s][i] * (std::int64_t{1} << spec_.offset.frac) - k_.sensor[s].offset[i];
      rail = rail || detail::at_rail(in.mag[s][i], spec_.mag_bits);
    }
  }
  if (spec_.attitude == attitude_source::accelerometer)
    for (const std::int64_t a : in.accel) rail = rail || detail::at_rail(a, spec_.accel_bits);
  st.status |= status_if(rail, status_bit::input_at_rail);
}

inline void heading_pipeline::calibrate(pipeline_stages& st) const noexcept {
  detail::with_accumulator(elab_.plan.calibrate, [&]<class Acc> { calibrate_in<Acc>(st); });
}

template <class Acc>
inline void heading_pipeline::calibrate_in(pipeline_stages& st) const noexcept {
  // c_j = rq(sum over sensors and axes of MR_ji d_i), the products in sensor-major order (the
  // order matters to a narrow accumulator).
  const auto sensors = static_cast<std::size_t>(spec_.sensors);
  const mac_config& mac = elab_.calibration_mac;
  const int acc_frac = mac.acc_frac();
  bool clipped = false;  // any product, accumulator or output fit of the stage (status bit 0)
  for (std::size_t j = 0; j < 3; ++j) {
    Acc acc = 0;
    for (std::size_t sn = 0; sn < sensors; ++sn) {
      const auto& m = k_.sensor[sn].matrix;
      for (std::size_t i = 0; i < 3; ++i)
        acc = mac_accumulate<Acc>(
            acc, mac_product<Acc>(m[3 * j + i], st.centred[sn][i], mac, &clipped), mac, &clipped);
    }
    st.calibrated[j] = detail::requantize_acc(acc, acc_frac, mac.out, sites_.calibrated, &clipped);
  }
  st.status |= status_if(clipped, status_bit::calibrated_clipped);
}

inline void heading_pipeline::attitude(const pipeline_input& in, pipeline_stages& st) const {
  if (spec_.attitude == attitude_source::angles) {
    st.pitch = in.pitch;
    st.roll = in.roll;
    return;
  }
  // Gravity g = -a (docs/conventions.md): pitch = atan2(-g_x, g_z), roll = atan2(g_y, |(g_x,
  // g_z)|).
  attitude_pitch_result(st, (*pitch_atan2_)(in.accel[0], -in.accel[2]));
  st.roll = (*roll_atan2_)(-in.accel[1], st.attitude_magnitude).angle;
}

inline void heading_pipeline::attitude_pitch_result(pipeline_stages& st,
                                                    const cordic_atan2_result& r) const noexcept {
  st.pitch = r.angle;
  st.attitude_magnitude = r.magnitude;
  const status_thresholds& t = elab_.status;
  st.status |= status_if(r.magnitude < t.accel_lo || r.magnitude > t.accel_hi,
                         status_bit::acceleration_out_of_window);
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
  st.rotated_x = r1.x;
  st.rotated_z = r1.y;
  st.rolled_y = r2.x;
  bool clipped = false;
  st.level_x = requantize(static_cast<i128>(r1.x), cf, spec_.level, sites_.level, &clipped);
  st.level_y = requantize(static_cast<i128>(r2.x), cf, spec_.level, sites_.level, &clipped);
  st.status |= status_if(clipped, status_bit::level_clipped);
}

inline void heading_pipeline::tilt_products(pipeline_stages& st) const noexcept {
  detail::with_accumulator(elab_.plan.tilt, [&]<class Acc> { tilt_products_in<Acc>(st); });
}

template <class Acc>
inline void heading_pipeline::tilt_products_in(pipeline_stages& st) const noexcept {
  const int tf2 = 2 * spec_.trig.frac;
  bool clipped = false;
  st.sin_roll_sin_pitch = detail::requantize_acc(Acc{st.sin_roll} * st.sin_pitch, tf2,
                                                 spec_.trig_product, sites_.trig_product, &clipped);
  st.sin_roll_cos_pitch = detail::requantize_acc(Acc{st.sin_roll} * st.cos_pitch, tf2,
                                                 spec_.trig_product, sites_.trig_product, &clipped);
  st.status |= status_if(clipped, status_bit::trig_clipped);
}

inline void heading_pipeline::tilt_level(pipeline_stages& st) const noexcept {
  detail::with_accumulator(elab_.plan.tilt, [&]<class Acc> { tilt_level_in<Acc>(st); });
}

template <class Acc>
inline void heading_pipeline::tilt_level_in(pipeline_stages& st) const noexcept {
  const auto& c = st.calibrated;
  const int cf = spec_.calibrated.frac, tf = spec_.trig.frac, pf = spec_.trig_product.frac;
  // Mx2 = Mx1 cos(pitch) + Mz1 sin(pitch), exact, one rounding.
  bool clipped = false;
  const Acc mx2 = Acc{c[0]} * st.cos_pitch + Acc{c[2]} * st.sin_pitch;
  st.level_x = detail::requantize_acc(mx2, cf + tf, spec_.level, sites_.level, &clipped);
  // My2 = Mx1 sin(roll)sin(pitch) + My1 cos(roll) - Mz1 sin(roll)cos(pitch), terms aligned exactly.
  const int f = std::max(tf, pf);
  const Acc my2 = (Acc{c[0]} * st.sin_roll_sin_pitch - Acc{c[2]} * st.sin_roll_cos_pitch) *
                      (Acc{1} << (f - pf)) +
                  Acc{c[1]} * st.cos_roll * (Acc{1} << (f - tf));
  st.level_y = detail::requantize_acc(my2, cf + f, spec_.level, sites_.level, &clipped);
  st.status |= status_if(clipped, status_bit::level_clipped);
}

inline void heading_pipeline::heading(pipeline_stages& st) const {
  // Heading clockwise from north: psi = atan2(-My2, Mx2) = -atan2(My2, Mx2) mod one turn.
  heading_result(st, heading_atan2_(st.level_y, st.level_x));
}

inline void heading_pipeline::heading_result(pipeline_stages& st,
                                             const cordic_atan2_result& r) const noexcept {
  st.magnetic_heading = negate_angle(r.angle, spec_.heading_bits);
  st.status |= status_if(r.magnitude < elab_.status.min_horizontal_magnitude,
                         status_bit::weak_horizontal_field);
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
  detail::with_accumulator(elab_.plan.correct, [&]<class Acc> { correct_sum_in<Acc>(st, t1, t2); });
}

template <class Acc>
inline void heading_pipeline::correct_sum_in(pipeline_stages& st, const cordic_vec2& t1,
                                             const cordic_vec2& t2) const noexcept {
  st.cos_heading = t1.x;
  st.sin_heading = t1.y;
  st.cos_2heading = t2.x;
  st.sin_2heading = t2.y;
  const auto& d = k_.deviation;
  const int tf = spec_.deviation_trig.frac;
  const Acc sum = Acc{d[0] + k_.declination} * (Acc{1} << tf) + Acc{d[1]} * t1.y +
                  Acc{d[2]} * t1.x + Acc{d[3]} * t2.y + Acc{d[4]} * t2.x;
  st.correction = static_cast<std::int64_t>(
      shift_right(sum, spec_.deviation_coef.frac + tf, spec_.deviation_rounding));
  st.heading = wrap_angle(static_cast<std::int64_t>(st.magnetic_heading) + st.correction,
                          spec_.heading_bits);
}

}  // namespace magfx::fixed
