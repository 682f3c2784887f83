// heading_pipeline::run_batch: the bit-exact pipeline over many samples, in blocks whose CORDIC
// stages run their micro-rotations in branchless int32/int64 lanes (GCC vector types, on the
// instruction set of active_simd_path(), simd_path.hpp): the
// heading atan2 always, the sin/cos units when they are not memoised (sincos_table.hpp). Every
// other step is the scalar stage function itself, so run_batch(in)[k] == run(in[k]) field for
// field, telemetry included (included by heading_pipeline.hpp; not for direct use).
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

/// The micro-rotations of unit u on registers x, y, z [0..count) in place (after pre_rotate,
/// before finish), in lanes of path P: int32 lanes for a chunk whose x registers are <= 2^28
/// (then |x|, |y| < 2.33 * 2^28 throughout, as cordic_atan2::batch_uses_int32 argues) when the
/// accumulator has <= 30 bits, else int64 (validate() bounds every register by 2^62). A short
/// last chunk runs its tail lanes on zeros.
template <simd_path P>
inline void atan2_iterate_lanes(const cordic_atan2& u, std::int64_t* x, std::int64_t* y,
                                std::int64_t* z, std::size_t count) noexcept {
  const int n = u.config().iterations;
  const auto tab = u.angle_table();
  std::int32_t t32[48] = {};
  std::int64_t t64[48] = {};
  const bool acc32 = u.config().accumulator_bits() <= 30;
  for (int i = 0; i < n; ++i) {
    t64[i] = tab[static_cast<std::size_t>(i)];
    if (acc32) t32[i] = static_cast<std::int32_t>(t64[i]);
  }
  const auto chunk = [&]<class T>(const T* table, std::size_t base, std::size_t m) {
    constexpr auto lanes = static_cast<std::size_t>(cordic_lanes<P, T>);
    T bx[lanes] = {}, by[lanes] = {}, bz[lanes] = {};
    for (std::size_t k = 0; k < m; ++k) {
      bx[k] = static_cast<T>(x[base + k]);
      by[k] = static_cast<T>(y[base + k]);
      bz[k] = static_cast<T>(z[base + k]);
    }
    cordic_iterate_lanes<true, P>(bx, by, bz, table, n);
    for (std::size_t k = 0; k < m; ++k) {
      x[base + k] = bx[k];
      y[base + k] = by[k];
      z[base + k] = bz[k];
    }
  };
  constexpr auto wide = static_cast<std::size_t>(cordic_lanes<P, std::int32_t>);
  constexpr auto narrow = static_cast<std::size_t>(cordic_lanes<P, std::int64_t>);
  for (std::size_t base = 0; base < count; base += wide) {
    const std::size_t m = std::min(wide, count - base);
    std::int64_t xmax = 0;  // x >= 0 here; a plain loop, which GCC vectorises
    for (std::size_t k = 0; k < m; ++k) xmax = std::max(xmax, x[base + k]);
    if (acc32 && xmax <= (std::int64_t{1} << 28)) {
      chunk(t32, base, m);
      continue;
    }
    for (std::size_t j = 0; j < m; j += narrow) chunk(t64, base + j, std::min(narrow, m - j));
  }
}

/// (c[k], s[k]) = (cos, sin) of a[k] for k < a.size(): table lookups in one tight loop (their
/// cache misses overlap), or the unit's lanes when there is no table.
inline void sincos_block(const cordic_rotate& u, const sincos_table* t,
                         std::span<const std::uint64_t> a, std::span<std::int64_t> c,
                         std::span<std::int64_t> s) {
  if (t == nullptr) return u.sincos_batch(a, c, s);
  for (std::size_t k = 0; k < a.size(); ++k) {
    const cordic_vec2 v = (*t)(a[k]);
    c[k] = v.x;
    s[k] = v.y;
  }
}

/// (cos, sin) of two angles of every sample of a block, angle1(st) and angle2(st).
struct block_sincos {
  std::array<std::int64_t, pipeline_batch_block> c1, s1, c2, s2;

  template <class Angle1, class Angle2>
  block_sincos(const cordic_rotate& u, const sincos_table* t, const pipeline_stages* st,
               std::size_t n, Angle1 angle1, Angle2 angle2) {
    std::array<std::uint64_t, pipeline_batch_block> a1, a2;
    for (std::size_t k = 0; k < n; ++k) {
      a1[k] = angle1(st[k]);
      a2[k] = angle2(st[k]);
    }
    const auto upto = [n](auto& a) { return std::span(a.data(), n); };
    sincos_block(u, t, upto(a1), upto(c1), upto(s1));
    sincos_block(u, t, upto(a2), upto(c2), upto(s2));
  }
};

/// Lowest and highest value of the given fields over samples in[0..n).
template <class Fields>
inline std::array<std::int64_t, 2> block_range(const pipeline_input* in, std::size_t n,
                                               Fields fields) {
  std::int64_t lo = 0, hi = 0;
  for (std::size_t k = 0; k < n; ++k)
    fields(in[k], [&](std::int64_t v) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    });
  return {lo, hi};
}

/// True if [lo, hi] lies inside the signed `bits`-bit range.
inline bool fits_signed(const std::array<std::int64_t, 2>& range, int bits) noexcept {
  const std::int64_t lim = std::int64_t{1} << (bits - 1);
  return range[0] >= -lim && range[1] < lim;
}

}  // namespace detail

inline void heading_pipeline::check_block(const pipeline_input* in, std::size_t n) const {
  // Input ranges once per block (a min/max pass); on a failure, check_input in sample order
  // throws run()'s error for the first offending sample.
  const pipeline_spec& s = spec_;
  const auto mag = detail::block_range(in, n, [&](const pipeline_input& x, auto&& see) {
    for (int sn = 0; sn < s.sensors; ++sn)
      for (const std::int64_t v : x.mag[static_cast<std::size_t>(sn)]) see(v);
  });
  bool ok = detail::fits_signed(mag, s.mag_bits);
  if (s.attitude == attitude_source::angles) {
    std::uint64_t amax = 0;
    for (std::size_t k = 0; k < n; ++k) amax = std::max({amax, in[k].pitch, in[k].roll});
    ok = ok && amax < (std::uint64_t{1} << s.attitude_bits);
  } else {
    const auto accel = detail::block_range(in, n, [](const pipeline_input& x, auto&& see) {
      for (const std::int64_t v : x.accel) see(v);
    });
    ok = ok && detail::fits_signed(accel, s.accel_bits);
  }
  if (!ok)
    for (std::size_t k = 0; k < n; ++k) check_input(in[k]);
}

inline void heading_pipeline::tilt_block(pipeline_stages* out, std::size_t n) const {
  if (spec_.tilt == tilt_form::cordic_rotation) {
    for (std::size_t k = 0; k < n; ++k) tilt(out[k]);
    return;
  }
  const detail::block_sincos trig(
      *tilt_sincos_, tilt_table_.get(), out, n, [](const pipeline_stages& st) { return st.pitch; },
      [](const pipeline_stages& st) { return st.roll; });
  for (std::size_t k = 0; k < n; ++k) {
    pipeline_stages& st = out[k];
    st.cos_pitch = trig.c1[k];
    st.sin_pitch = trig.s1[k];
    st.cos_roll = trig.c2[k];
    st.sin_roll = trig.s2[k];
    tilt_products(st);
    tilt_level(st);
  }
}

inline void heading_pipeline::heading_block(pipeline_stages* out, std::size_t n) const {
  constexpr std::size_t B = detail::pipeline_batch_block;
  // pre_rotate and finish scalar, the micro-rotations in lanes: finish() gives the magnitude
  // that status bit 4 compares, which the angle-only cordic_atan2::batch() does not.
  std::array<cordic_atan2_state, B> hs;
  std::array<std::int64_t, B> x, y, z;
  for (std::size_t k = 0; k < n; ++k) {
    hs[k] = heading_atan2_.pre_rotate(out[k].level_y, out[k].level_x);
    x[k] = hs[k].x;
    y[k] = hs[k].y;
    z[k] = hs[k].z;
  }
  with_simd_path([&]<simd_path P>() {
    detail::atan2_iterate_lanes<P>(heading_atan2_, x.data(), y.data(), z.data(), n);
  });
  for (std::size_t k = 0; k < n; ++k) {
    hs[k].x = x[k];
    hs[k].y = y[k];
    hs[k].z = z[k];
    heading_result(out[k], heading_atan2_.finish(hs[k]));
  }
}

inline void heading_pipeline::correct_block(pipeline_stages* out, std::size_t n) const {
  if (!spec_.deviation) {
    for (std::size_t k = 0; k < n; ++k) correct(out[k]);
    return;
  }
  const int w = spec_.heading_bits;
  const detail::block_sincos trig(
      *deviation_sincos_, deviation_table_.get(), out, n,
      [](const pipeline_stages& st) { return st.magnetic_heading; },
      [w](const pipeline_stages& st) {
        return wrap_angle(static_cast<std::int64_t>(st.magnetic_heading << 1), w);
      });
  for (std::size_t k = 0; k < n; ++k)
    correct_sum(out[k], cordic_vec2{trig.c1[k], trig.s1[k]}, cordic_vec2{trig.c2[k], trig.s2[k]});
}

inline void heading_pipeline::run_block(const pipeline_input* in, pipeline_stages* out,
                                        std::size_t n) const {
  check_block(in, n);
  for (std::size_t k = 0; k < n; ++k) {
    pipeline_stages& st = out[k];
    clear(st);
    centre(in[k], st);
    calibrate(st);
    attitude(in[k], st);
  }
  tilt_block(out, n);
  heading_block(out, n);
  correct_block(out, n);
}

}  // namespace magfx::fixed
