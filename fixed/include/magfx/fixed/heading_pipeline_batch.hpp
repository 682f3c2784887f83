// heading_pipeline::run_batch: the bit-exact pipeline over many samples, in blocks whose CORDIC
// stages (tilt sin/cos, heading atan2, deviation sin/cos) run their micro-rotations in
// branchless int32/int64 lanes that GCC auto-vectorises. Every other step is the scalar stage
// function itself, so run_batch(in)[k] == run(in[k]) field for field (included by
// heading_pipeline.hpp; not for direct use).
//
//   std::vector<magfx::fixed::pipeline_stages> out(inputs.size());
//   pipeline.run_batch(inputs, out);   // out[k] == pipeline.run(inputs[k])
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <stdexcept>
#include <string>

#include "magfx/fixed/heading_pipeline.hpp"

namespace magfx::fixed {

namespace detail {

/// Samples per block of run_batch: the block's stage arrays stay in L1.
inline constexpr std::size_t pipeline_batch_block = 64;

/// cordic_atan2::iterate(s, i) for i = 0..n-1 on 16 lanes of T; `table` holds the angle table
/// as T. Exact while every register fits T (the caller checks). GCC vector types, as
/// cordic_rotate's lanes.
template <class T>
inline void atan2_iterate_lanes(T* bx, T* by, T* bz, const T* table, int n) noexcept {
  using V [[gnu::vector_size(16 * sizeof(T))]] = T;
  V x, y, z;
  std::memcpy(&x, bx, sizeof x);
  std::memcpy(&y, by, sizeof y);
  std::memcpy(&z, bz, sizeof z);
  for (int i = 0; i < n; ++i) {
    const T t = table[i];
    const V m = y >> static_cast<int>(sizeof(T) * 8 - 1);  // 0 when y >= 0, -1 when y < 0
    const V xs = x >> i, ys = y >> i;
    x += (ys ^ m) - m;
    y -= (xs ^ m) - m;
    z += (t ^ m) - m;
  }
  std::memcpy(bx, &x, sizeof x);
  std::memcpy(by, &y, sizeof y);
  std::memcpy(bz, &z, sizeof z);
}

/// fit_to_width(v, f.width, f.is_signed, f.ovf) for a 64-bit v, in 64-bit arithmetic (the same
/// limits and modes; widths 1..63 hold every limit in int64).
constexpr std::int64_t fit64(std::int64_t v, const qformat& f) noexcept {
  const int w = std::clamp(f.width, 1, 63);
  const std::int64_t lo = f.is_signed ? -(std::int64_t{1} << (w - 1)) : 0;
  const std::int64_t hi = f.is_signed ? (std::int64_t{1} << (w - 1)) - 1
                                      : static_cast<std::int64_t>((std::uint64_t{1} << w) - 1U);
  switch (f.ovf) {
    case overflow::wrap: {
      const std::uint64_t u = static_cast<std::uint64_t>(v) & ((std::uint64_t{1} << w) - 1U);
      if (!f.is_signed) return static_cast<std::int64_t>(u);
      const std::uint64_t sign = std::uint64_t{1} << (w - 1);
      return static_cast<std::int64_t>(u ^ sign) - static_cast<std::int64_t>(sign);
    }
    case overflow::saturate: break;
    case overflow::saturate_to_zero: return (v < lo || v > hi) ? 0 : v;
    case overflow::saturate_symmetric:
      if (f.is_signed) return v > hi ? hi : (v < -hi ? -hi : v);
      break;
  }
  return v < lo ? lo : (v > hi ? hi : v);
}

/// requantize(raw, raw_frac, to) with shift = raw_frac - to.frac in [0, 63) and no telemetry:
/// the scalar function's own 64-bit path (shift_right on int64, then the fit), inlined.
constexpr std::int64_t rq64(std::int64_t raw, int shift, const qformat& to) noexcept {
  return fit64(shift > 0 ? shift_right(raw, shift, to.round) : raw, to);
}

/// True if a shift of a requantisation may take the 64-bit path.
constexpr bool shift64(int shift) noexcept { return shift >= 0 && shift < 63; }

/// The micro-rotations of unit u on states st[0..count) in place (pre_rotate before, finish
/// after, both scalar). Lanes of 16: int32 when the block's x registers are <= 2^28 (then
/// |x|, |y| < 2.33 * 2^28 throughout, as cordic_atan2::batch_uses_int32 argues) and the
/// accumulator has <= 30 bits, else int64 (validate() bounds every register by 2^62).
inline void atan2_iterate_states(const cordic_atan2& u, cordic_atan2_state* st,
                                 std::size_t count) noexcept {
  constexpr std::size_t lanes = 16;
  const int n = u.config().iterations;
  const auto tab = u.angle_table();
  std::int32_t t32[48] = {};
  std::int64_t t64[48] = {};
  const bool acc32 = u.config().accumulator_bits() <= 30;
  for (int i = 0; i < n; ++i) {
    t64[i] = tab[static_cast<std::size_t>(i)];
    if (acc32) t32[i] = static_cast<std::int32_t>(t64[i]);
  }
  for (std::size_t base = 0; base < count; base += lanes) {
    const std::size_t m = std::min(lanes, count - base);
    cordic_atan2_state* s = st + base;
    std::int64_t xmax = 0;
    for (std::size_t k = 0; k < m; ++k) xmax = std::max(xmax, s[k].x);  // x >= 0 after pre_rotate
    if (acc32 && xmax <= (std::int64_t{1} << 28)) {
      std::int32_t bx[lanes] = {}, by[lanes] = {}, bz[lanes] = {};  // tail lanes run on zeros
      for (std::size_t k = 0; k < m; ++k) {
        bx[k] = static_cast<std::int32_t>(s[k].x);
        by[k] = static_cast<std::int32_t>(s[k].y);
        bz[k] = static_cast<std::int32_t>(s[k].z);
      }
      atan2_iterate_lanes(bx, by, bz, t32, n);
      for (std::size_t k = 0; k < m; ++k) {
        s[k].x = bx[k];
        s[k].y = by[k];
        s[k].z = bz[k];
      }
    } else {
      std::int64_t bx[lanes] = {}, by[lanes] = {}, bz[lanes] = {};
      for (std::size_t k = 0; k < m; ++k) {
        bx[k] = s[k].x;
        by[k] = s[k].y;
        bz[k] = s[k].z;
      }
      atan2_iterate_lanes(bx, by, bz, t64, n);
      for (std::size_t k = 0; k < m; ++k) {
        s[k].x = bx[k];
        s[k].y = by[k];
        s[k].z = bz[k];
      }
    }
  }
}

}  // namespace detail

inline void heading_pipeline::run_block(const pipeline_input* in, pipeline_stages* out,
                                        std::size_t n) const {
  constexpr std::size_t B = detail::pipeline_batch_block;
  const pipeline_spec& s = spec_;
  // Input ranges once per block (a min/max pass); on a failure, check_input in sample order
  // throws run()'s error for the first offending sample.
  {
    std::int64_t lo = 0, hi = 0;
    std::uint64_t amax = 0;
    for (std::size_t k = 0; k < n; ++k) {
      for (int sn = 0; sn < s.sensors; ++sn)
        for (const std::int64_t v : in[k].mag[static_cast<std::size_t>(sn)]) {
          lo = std::min(lo, v);
          hi = std::max(hi, v);
        }
      if (s.attitude == attitude_source::angles) amax = std::max({amax, in[k].pitch, in[k].roll});
    }
    bool bad = lo < -(std::int64_t{1} << (s.mag_bits - 1)) || hi >= (std::int64_t{1} << (s.mag_bits - 1));
    if (s.attitude == attitude_source::angles) {
      bad = bad || amax >= (std::uint64_t{1} << s.attitude_bits);
    } else {
      std::int64_t alo = 0, ahi = 0;
      for (std::size_t k = 0; k < n; ++k)
        for (const std::int64_t v : in[k].accel) {
          alo = std::min(alo, v);
          ahi = std::max(ahi, v);
        }
      bad = bad || alo < -(std::int64_t{1} << (s.accel_bits - 1)) ||
            ahi >= (std::int64_t{1} << (s.accel_bits - 1));
    }
    if (bad)
      for (std::size_t k = 0; k < n; ++k) check_input(in[k]);
  }
  // 64-bit forms of the multiply-accumulate stages where every exact intermediate fits 63 bits
  // (widths from the spec, so the bound holds for every input) and no telemetry is attached;
  // otherwise the scalar stage functions (which record into the telemetry sites).
  const bool no_telemetry = sites_.calibrated == nullptr && sites_.trig_product == nullptr &&
                            sites_.level == nullptr;
  const int cal_shift = mac_.acc_frac() - s.calibrated.frac;
  const bool cal64 = no_telemetry && !mac_.acc.round_products && mac_.acc.acc_width == 0 &&
                     mac_.full_acc_width(3 * s.sensors) <= 63 && detail::shift64(cal_shift);
  for (std::size_t k = 0; k < n; ++k) {
    pipeline_stages& st = out[k];
    st = pipeline_stages{};
    centre(in[k], st);
    if (cal64) {
      for (std::size_t j = 0; j < 3; ++j) {
        std::int64_t acc = 0;
        for (int sn = 0; sn < s.sensors; ++sn) {
          const auto su = static_cast<std::size_t>(sn);
          const auto& m = k_.sensor[su].matrix;
          for (std::size_t i = 0; i < 3; ++i) acc += m[3 * j + i] * st.centred[su][i];
        }
        st.calibrated[j] = detail::rq64(acc, cal_shift, s.calibrated);
      }
    } else {
      calibrate(st);
    }
    attitude(in[k], st);
  }
  std::array<std::uint64_t, B> a1, a2;
  std::array<std::int64_t, B> c1, s1, c2, s2;
  const auto span_u = [n](std::array<std::uint64_t, B>& a) { return std::span(a.data(), n); };
  const auto span_i = [n](std::array<std::int64_t, B>& a) { return std::span(a.data(), n); };
  if (s.tilt == tilt_form::cordic_rotation) {
    for (std::size_t k = 0; k < n; ++k) tilt(out[k]);
  } else {
    for (std::size_t k = 0; k < n; ++k) {
      a1[k] = out[k].pitch;
      a2[k] = out[k].roll;
    }
    tilt_sincos_->sincos_batch(span_u(a1), span_i(c1), span_i(s1));
    tilt_sincos_->sincos_batch(span_u(a2), span_i(c2), span_i(s2));
    for (std::size_t k = 0; k < n; ++k) {
      pipeline_stages& st = out[k];
      st.cos_pitch = c1[k];
      st.sin_pitch = s1[k];
      st.cos_roll = c2[k];
      st.sin_roll = s2[k];
    }
    const int tf = s.trig.frac, pf = s.trig_product.frac, cf = s.calibrated.frac;
    const int f = std::max(tf, pf);
    const int cw = s.calibrated.width, tw = s.trig.width, pw = s.trig_product.width;
    const int prod_shift = 2 * tf - pf, x_shift = cf + tf - s.level.frac, y_shift = cf + f - s.level.frac;
    const bool tilt64 = no_telemetry && 2 * tw <= 63 && cw + tw <= 63 &&
                        cw + std::max(pw + f - pf, tw + f - tf) <= 63 &&
                        detail::shift64(prod_shift) && detail::shift64(x_shift) &&
                        detail::shift64(y_shift);
    if (tilt64) {
      // tilt_products and tilt_level: the same exact sums, in int64 (bounds above).
      const std::int64_t ap = std::int64_t{1} << (f - pf), at = std::int64_t{1} << (f - tf);
      for (std::size_t k = 0; k < n; ++k) {
        pipeline_stages& st = out[k];
        const auto& c = st.calibrated;
        st.sin_roll_sin_pitch = detail::rq64(st.sin_roll * st.sin_pitch, prod_shift, s.trig_product);
        st.sin_roll_cos_pitch = detail::rq64(st.sin_roll * st.cos_pitch, prod_shift, s.trig_product);
        st.level_x = detail::rq64(c[0] * st.cos_pitch + c[2] * st.sin_pitch, x_shift, s.level);
        const std::int64_t my2 = (c[0] * st.sin_roll_sin_pitch - c[2] * st.sin_roll_cos_pitch) * ap +
                                 c[1] * st.cos_roll * at;
        st.level_y = detail::rq64(my2, y_shift, s.level);
      }
    } else {
      for (std::size_t k = 0; k < n; ++k) {
        tilt_products(out[k]);
        tilt_level(out[k]);
      }
    }
  }
  // heading(): pre_rotate and finish scalar, the micro-rotations in lanes.
  std::array<cordic_atan2_state, B> hs;
  for (std::size_t k = 0; k < n; ++k) hs[k] = heading_atan2_.pre_rotate(out[k].level_y, out[k].level_x);
  detail::atan2_iterate_states(heading_atan2_, hs.data(), n);
  const int w = s.heading_bits;
  for (std::size_t k = 0; k < n; ++k)
    out[k].magnetic_heading = negate_angle(heading_atan2_.finish(hs[k]).angle, w);
  if (!s.deviation) {
    for (std::size_t k = 0; k < n; ++k) correct(out[k]);
    return;
  }
  for (std::size_t k = 0; k < n; ++k) {
    a1[k] = out[k].magnetic_heading;
    a2[k] = wrap_angle(static_cast<std::int64_t>(out[k].magnetic_heading << 1), w);
  }
  deviation_sincos_->sincos_batch(span_u(a1), span_i(c1), span_i(s1));
  deviation_sincos_->sincos_batch(span_u(a2), span_i(c2), span_i(s2));
  const int dtf = s.deviation_trig.frac, dshift = s.deviation_coef.frac + dtf;
  if (s.deviation_coef.width + s.deviation_trig.width + 1 <= 63 && detail::shift64(dshift)) {
    // correct_sum in int64: |sum| < 5 2^(coef.width + dtrig.width - 2), and shift_right's 64-bit
    // and 128-bit forms agree for shifts below 63.
    const auto& d = k_.deviation;
    const std::int64_t a0 = (d[0] + k_.declination) * (std::int64_t{1} << dtf);
    for (std::size_t k = 0; k < n; ++k) {
      pipeline_stages& st = out[k];
      const std::int64_t sum = a0 + d[1] * s1[k] + d[2] * c1[k] + d[3] * s2[k] + d[4] * c2[k];
      st.correction = shift_right(sum, dshift, s.deviation_rounding);
      st.heading = wrap_angle(static_cast<std::int64_t>(st.magnetic_heading) + st.correction, w);
    }
    return;
  }
  for (std::size_t k = 0; k < n; ++k)
    correct_sum(out[k], cordic_vec2{c1[k], s1[k]}, cordic_vec2{c2[k], s2[k]});
}

inline void heading_pipeline::run_batch(std::span<const pipeline_input> in,
                                        std::span<pipeline_stages> out) const {
  if (in.size() != out.size())
    throw std::invalid_argument("heading_pipeline::run_batch: " + std::to_string(in.size()) +
                                " inputs but " + std::to_string(out.size()) + " outputs");
  constexpr std::size_t B = detail::pipeline_batch_block;
  for (std::size_t base = 0; base < in.size(); base += B)
    run_block(in.data() + base, out.data() + base, std::min(B, in.size() - base));
}

inline void heading_pipeline::run_batch(std::span<const pipeline_input> in,
                                        std::span<std::uint64_t> heading) const {
  if (in.size() != heading.size())
    throw std::invalid_argument("heading_pipeline::run_batch: " + std::to_string(in.size()) +
                                " inputs but " + std::to_string(heading.size()) + " headings");
  constexpr std::size_t B = detail::pipeline_batch_block;
  std::array<pipeline_stages, B> st;
  for (std::size_t base = 0; base < in.size(); base += B) {
    const std::size_t n = std::min(B, in.size() - base);
    run_block(in.data() + base, st.data(), n);
    for (std::size_t k = 0; k < n; ++k) heading[base + k] = st[k].heading;
  }
}

}  // namespace magfx::fixed
