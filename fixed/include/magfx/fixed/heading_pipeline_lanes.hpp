// run_batch's lanes path: a block of samples as structure of arrays, every multiply-accumulate
// stage of run() (centre, calibrate, the eq5 tilt products and level sums, the heading atan2's
// octant fold and finish, the deviation sum) on whole int64 vectors of the active SIMD path
// (int64_lanes.hpp), the status bits as lane masks, and the pipeline_stages written once per
// sample at the end. Taken when every operand of a product fits int32 and the spec's int64 plan
// covers every stage (lanes_path_fits); other specs, and telemetry, take the scalar stages. Either
// way run_batch(in)[k] == run(in[k]) on every field (included by heading_pipeline.hpp; not for
// direct use).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "magfx/fixed/heading_pipeline.hpp"
#include "magfx/fixed/int64_lanes.hpp"

namespace magfx::fixed {

namespace detail {

/// True if the lanes path computes spec s: eq5_sincos, every stage on the int64 plan, and every
/// product's operands (matrix and centred field, calibrated field and trig values, trig products,
/// deviation coefficients and trig) within 32 signed bits, as int64_lanes::mul32 needs.
inline bool lanes_path_fits(const pipeline_spec& s, const elaborated_spec& e) noexcept {
  const auto i32 = [](int bits) { return bits <= 32; };
  const bool deviation_fits = !s.deviation || (e.plan.correct && i32(s.deviation_coef.width) &&
                                               i32(e.deviation_sincos->vector_bits));
  return s.tilt == tilt_form::eq5_sincos && e.plan.calibrate && e.plan.tilt && deviation_fits &&
         i32(s.matrix.width) && i32(e.centred.width) && i32(e.calibration_mac.out.width) &&
         i32(e.tilt_sincos.vector_bits) && i32(s.trig_product.width);
}

/// One block of the lanes path: a column of pipeline_batch_block lanes per field of
/// pipeline_stages, and the heading CORDIC's registers. Columns a spec leaves unused stay 0.
struct alignas(64) lanes_block {
  static constexpr std::size_t size = pipeline_batch_block;
  template <class T>
  using column = std::array<T, size>;
  std::array<std::array<column<std::int64_t>, 3>, 2> centred{};  ///< raw mag counts, then centred
  std::array<column<std::int64_t>, 3> calibrated{};
  column<std::uint64_t> pitch{}, roll{};
  column<std::int64_t> attitude_magnitude{}, cos_pitch{}, sin_pitch{}, cos_roll{}, sin_roll{};
  column<std::int64_t> sin_roll_sin_pitch{}, sin_roll_cos_pitch{}, level_x{}, level_y{};
  column<std::uint64_t> magnetic_heading{}, double_heading{};  ///< CK and 2 CK
  column<std::int64_t> cos_heading{}, sin_heading{}, cos_2heading{}, sin_2heading{};
  column<std::int64_t> correction{};
  column<std::uint64_t> heading{};
  column<std::int64_t> status{};
  column<std::int64_t> x{}, y{}, z{};  ///< heading CORDIC registers
  column<std::int64_t> octant{};       ///< pre_rotate's flags: bits 0..4 as lanes_octant
};

/// The bit numbers of lanes_block::octant: cordic_atan2_state's flags of one lane.
namespace octant {
inline constexpr int swapped = 0, x_negative = 1, y_negative = 2, on_axis = 3, diagonal = 4;
}  // namespace octant

}  // namespace detail

inline void heading_pipeline::lanes_inputs(const pipeline_input* in, std::size_t n,
                                           detail::lanes_block& b) const {
  static constexpr pipeline_input zero{};  // a short block's tail lanes run on zeros
  for (std::size_t k = 0; k < b.size; ++k) {
    const pipeline_input& x = k < n ? in[k] : zero;
    for (std::size_t sn = 0; sn < 2; ++sn)
      for (std::size_t i = 0; i < 3; ++i) b.centred[sn][i][k] = x.mag[sn][i];
    b.pitch[k] = x.pitch;
    b.roll[k] = x.roll;
    b.status[k] = 0;
  }
  if (spec_.attitude == attitude_source::angles) return;
  // The accelerometer's two atan2 units stay scalar (their flags and magnitude per sample).
  pipeline_stages st;
  for (std::size_t k = 0; k < n; ++k) {
    st.status = 0;
    attitude(in[k], st);
    bool rail = false;
    for (const std::int64_t a : in[k].accel) rail = rail || detail::at_rail(a, spec_.accel_bits);
    b.pitch[k] = st.pitch;
    b.roll[k] = st.roll;
    b.attitude_magnitude[k] = st.attitude_magnitude;
    b.status[k] = st.status | status_if(rail, status_bit::input_at_rail);
  }
}

template <simd_path P>
inline void heading_pipeline::lanes_calibrate(detail::lanes_block& b) const noexcept {
  using L = detail::int64_lanes<P>;
  using S = typename L::S;
  const mac_config& mac = elab_.calibration_mac;
  const auto t = detail::lanes_shift::of(mac.acc_frac() - mac.out.frac, mac.out.round);
  const std::int64_t lim = std::int64_t{1} << (spec_.mag_bits - 1);
  const auto sensors = static_cast<std::size_t>(spec_.sensors);
  for (std::size_t j = 0; j < b.size; j += L::width) {
    S rail{}, clipped{}, st;
    std::array<std::array<S, 3>, 2> d{};
    for (std::size_t sn = 0; sn < sensors; ++sn)
      for (std::size_t i = 0; i < 3; ++i) {  // centre: d = mag 2^offset.frac - offset
        S& v = d[sn][i];
        L::load(v, &b.centred[sn][i][j]);
        S not_min, not_max;
        L::not_equal(not_min, v, S{} - lim);
        L::not_equal(not_max, v, S{} + (lim - 1));
        rail |= ~(not_min & not_max);
        L::shift_left(v, spec_.offset.frac);
        v -= k_.sensor[sn].offset[i];
        L::store(&b.centred[sn][i][j], v);
      }
    for (std::size_t r = 0; r < 3; ++r) {
      S acc{};  // exact: the plan bounds every partial sum by 2^63, the operands by 2^31
      for (std::size_t sn = 0; sn < sensors; ++sn)
        for (std::size_t i = 0; i < 3; ++i) acc += k_.sensor[sn].matrix[3 * r + i] * d[sn][i];
      L::requantize(acc, t, mac.out, clipped);
      L::store(&b.calibrated[r][j], acc);
    }
    L::load(st, &b.status[j]);
    st |= (rail & status_mask(status_bit::input_at_rail)) |
          (clipped & status_mask(status_bit::calibrated_clipped));
    L::store(&b.status[j], st);
  }
}

template <simd_path P>
inline void heading_pipeline::lanes_tilt(detail::lanes_block& b) const noexcept {
  using L = detail::int64_lanes<P>;
  using S = typename L::S;
  const int cf = spec_.calibrated.frac, tf = spec_.trig.frac, pf = spec_.trig_product.frac;
  const int f = std::max(tf, pf), lf = spec_.level.frac;
  const auto product = detail::lanes_shift::of(2 * tf - pf, spec_.trig_product.round);
  const auto level_x = detail::lanes_shift::of(cf + tf - lf, spec_.level.round);
  const auto level_y = detail::lanes_shift::of(cf + f - lf, spec_.level.round);
  for (std::size_t j = 0; j < b.size; j += L::width) {
    S cp, sp, cr, sr, c0, c1, c2, st, trig_clipped{}, level_clipped{};
    L::load(cp, &b.cos_pitch[j]);
    L::load(sp, &b.sin_pitch[j]);
    L::load(cr, &b.cos_roll[j]);
    L::load(sr, &b.sin_roll[j]);
    S srsp = sr * sp, srcp = sr * cp;  // operands within 32 bits: exact
    L::requantize(srsp, product, spec_.trig_product, trig_clipped);
    L::requantize(srcp, product, spec_.trig_product, trig_clipped);
    L::store(&b.sin_roll_sin_pitch[j], srsp);
    L::store(&b.sin_roll_cos_pitch[j], srcp);
    L::load(c0, &b.calibrated[0][j]);
    L::load(c1, &b.calibrated[1][j]);
    L::load(c2, &b.calibrated[2][j]);
    // Mx2 = Mx1 cos p + Mz1 sin p; My2 = Mx1 sr sp - Mz1 sr cp + My1 cos r, aligned to f.
    S mx2 = c0 * cp + c2 * sp, my2 = c0 * srsp - c2 * srcp, my2_roll = c1 * cr;
    L::shift_left(my2, f - pf);
    L::shift_left(my2_roll, f - tf);
    my2 += my2_roll;
    L::requantize(mx2, level_x, spec_.level, level_clipped);
    L::requantize(my2, level_y, spec_.level, level_clipped);
    L::store(&b.level_x[j], mx2);
    L::store(&b.level_y[j], my2);
    L::load(st, &b.status[j]);
    st |= (trig_clipped & status_mask(status_bit::trig_clipped)) |
          (level_clipped & status_mask(status_bit::level_clipped));
    L::store(&b.status[j], st);
  }
}

template <simd_path P>
inline void heading_pipeline::lanes_heading(detail::lanes_block& b) const noexcept {
  using L = detail::int64_lanes<P>;
  using S = typename L::S;
  namespace oct = detail::octant;
  const int g = heading_atan2_.config().xy_guard_bits;
  for (std::size_t j = 0; j < b.size; j += L::width) {  // pre_rotate: the octant fold
    S x, y;
    L::load(x, &b.level_x[j]);
    L::load(y, &b.level_y[j]);
    const S sx = x >> 63, sy = y >> 63;
    const S ax = (x ^ sx) - sx, ay = (y ^ sy) - sy;
    S swap, nonzero, unequal;
    L::less(swap, ax, ay);
    S hi = (swap & ay) | (~swap & ax), lo = (swap & ax) | (~swap & ay);
    L::not_equal(nonzero, lo, S{});
    L::not_equal(unequal, lo, hi);
    const S flags = (swap & (1 << oct::swapped)) | (sx & (1 << oct::x_negative)) |
                    (sy & (1 << oct::y_negative)) | (~nonzero & (1 << oct::on_axis)) |
                    (~unequal & nonzero & (1 << oct::diagonal));
    L::store(&b.octant[j], flags);
    L::shift_left(hi, g);
    L::shift_left(lo, g);
    L::store(&b.x[j], hi);
    L::store(&b.y[j], lo);
  }
  b.z.fill(0);
  detail::atan2_iterate_lanes<P>(heading_atan2_, b.x.data(), b.y.data(), b.z.data(), b.size);
  lanes_heading_finish<P>(b);
}

template <simd_path P>
inline void heading_pipeline::lanes_heading_finish(detail::lanes_block& b) const noexcept {
  using L = detail::int64_lanes<P>;
  using S = typename L::S;
  namespace oct = detail::octant;
  const cordic_atan2_config& c = heading_atan2_.config();
  const int w = c.angle_bits;
  const auto angle = detail::lanes_shift::of(c.angle_guard_bits, c.final_rounding);
  const auto magnitude = detail::lanes_shift::of(c.xy_guard_bits, c.final_rounding);
  const std::int64_t wmask = (std::int64_t{1} << w) - 1, eighth = std::int64_t{1} << (w - 3);
  const std::int64_t quarter = std::int64_t{1} << (w - 2), half = std::int64_t{1} << (w - 1);
  for (std::size_t j = 0; j < b.size; j += L::width) {  // as cordic_atan2::finish
    S o, a, mag, st;
    L::load(o, &b.octant[j]);
    L::load(a, &b.z[j]);
    L::shift_right(a, angle);
    const auto flag = [&o](int bit, S& m) { m = S{} - ((o >> bit) & 1); };
    S axis, diagonal, ms, mx, my, weak;
    flag(oct::on_axis, axis);
    flag(oct::diagonal, diagonal);
    flag(oct::swapped, ms);
    flag(oct::x_negative, mx);
    flag(oct::y_negative, my);
    a = (a & ~(axis | diagonal)) | (diagonal & eighth);  // exact first-octant 0 and 45 degrees
    a = ((a ^ ms) - ms) + (ms & quarter);                // swapped: quarter - r
    a = ((a ^ mx) - mx) + (mx & half);                   // x < 0: half - a
    a = (a ^ my) - my;                                   // y < 0: -a
    const S mh = (S{} - (a & wmask)) & wmask;            // CK = -atan2(My2, Mx2)
    L::store(&b.magnetic_heading[j], mh);
    S twice = mh;
    L::shift_left(twice, 1);
    L::store(&b.double_heading[j], twice & wmask);
    L::load(mag, &b.x[j]);
    L::shift_right(mag, magnitude);
    L::load(st, &b.status[j]);
    L::less(weak, mag, S{} + elab_.status.min_horizontal_magnitude);
    st |= weak & status_mask(status_bit::weak_horizontal_field);
    L::store(&b.status[j], st);
  }
}

template <simd_path P>
inline void heading_pipeline::lanes_correct(detail::lanes_block& b) const {
  using L = detail::int64_lanes<P>;
  using S = typename L::S;
  if (!spec_.deviation) {
    b.heading = b.magnetic_heading;
    return;
  }
  const cordic_rotate& u = *deviation_sincos_;
  detail::sincos_block(u, deviation_table_.get(), b.magnetic_heading, b.cos_heading, b.sin_heading);
  detail::sincos_block(u, deviation_table_.get(), b.double_heading, b.cos_2heading, b.sin_2heading);
  const auto& d = k_.deviation;
  const int tf = spec_.deviation_trig.frac;
  const auto t = detail::lanes_shift::of(spec_.deviation_coef.frac + tf, spec_.deviation_rounding);
  const std::int64_t constant = (d[0] + k_.declination) * (std::int64_t{1} << tf);
  const std::int64_t wmask = (std::int64_t{1} << spec_.heading_bits) - 1;
  for (std::size_t j = 0; j < b.size; j += L::width) {
    S sh, ch, s2h, c2h, mh;
    L::load(sh, &b.sin_heading[j]);
    L::load(ch, &b.cos_heading[j]);
    L::load(s2h, &b.sin_2heading[j]);
    L::load(c2h, &b.cos_2heading[j]);
    S corr = constant + d[1] * sh + d[2] * ch + d[3] * s2h + d[4] * c2h;  // exact
    L::shift_right(corr, t);
    L::store(&b.correction[j], corr);
    L::load(mh, &b.magnetic_heading[j]);
    L::store(&b.heading[j], (mh + corr) & wmask);
  }
}

inline void heading_pipeline::lanes_write(const detail::lanes_block& b, std::size_t k,
                                          pipeline_stages& st) noexcept {
  for (std::size_t sn = 0; sn < 2; ++sn)
    for (std::size_t i = 0; i < 3; ++i) st.centred[sn][i] = b.centred[sn][i][k];
  for (std::size_t i = 0; i < 3; ++i) st.calibrated[i] = b.calibrated[i][k];
  st.pitch = b.pitch[k];
  st.roll = b.roll[k];
  st.attitude_magnitude = b.attitude_magnitude[k];
  st.cos_pitch = b.cos_pitch[k];
  st.sin_pitch = b.sin_pitch[k];
  st.cos_roll = b.cos_roll[k];
  st.sin_roll = b.sin_roll[k];
  st.sin_roll_sin_pitch = b.sin_roll_sin_pitch[k];
  st.sin_roll_cos_pitch = b.sin_roll_cos_pitch[k];
  st.rotated_x = st.rotated_z = st.rolled_y = 0;  // cordic_rotation only
  st.level_x = b.level_x[k];
  st.level_y = b.level_y[k];
  st.magnetic_heading = b.magnetic_heading[k];
  st.cos_heading = b.cos_heading[k];
  st.sin_heading = b.sin_heading[k];
  st.cos_2heading = b.cos_2heading[k];
  st.sin_2heading = b.sin_2heading[k];
  st.correction = b.correction[k];
  st.heading = b.heading[k];
  st.status = static_cast<std::uint8_t>(b.status[k]);
}

template <simd_path P>
inline void heading_pipeline::lanes_run_block(const pipeline_input* in, std::size_t n,
                                              detail::lanes_block& b) const {
  lanes_inputs(in, n, b);
  detail::sincos_block(*tilt_sincos_, tilt_table_.get(), b.pitch, b.cos_pitch, b.sin_pitch);
  detail::sincos_block(*tilt_sincos_, tilt_table_.get(), b.roll, b.cos_roll, b.sin_roll);
  lanes_calibrate<P>(b);
  lanes_tilt<P>(b);
  lanes_heading<P>(b);
  lanes_correct<P>(b);
}

inline bool heading_pipeline::takes_lanes_path() const noexcept {
  const bool telemetry =
      sites_.calibrated != nullptr || sites_.trig_product != nullptr || sites_.level != nullptr;
  return !telemetry && detail::lanes_path_fits(spec_, elab_);
}

template <class Write>
inline void heading_pipeline::lanes_run(std::span<const pipeline_input> in, Write write) const {
  detail::lanes_block b;
  for (std::size_t base = 0; base < in.size(); base += b.size) {
    const std::size_t n = std::min(b.size, in.size() - base);
    check_block(in.data() + base, n);
    with_simd_path([&]<simd_path P>() { lanes_run_block<P>(in.data() + base, n, b); });
    write(base, n, b);
  }
}

inline void heading_pipeline::run_batch(std::span<const pipeline_input> in,
                                        std::span<pipeline_stages> out) const {
  if (in.size() != out.size())
    throw std::invalid_argument("heading_pipeline::run_batch: " + std::to_string(in.size()) +
                                " inputs but " + std::to_string(out.size()) + " outputs");
  if (takes_lanes_path())
    return lanes_run(in, [&](std::size_t base, std::size_t n, const detail::lanes_block& b) {
      for (std::size_t k = 0; k < n; ++k) lanes_write(b, k, out[base + k]);
    });
  constexpr std::size_t B = detail::pipeline_batch_block;
  for (std::size_t base = 0; base < in.size(); base += B)
    run_block(in.data() + base, out.data() + base, std::min(B, in.size() - base));
}

inline void heading_pipeline::run_batch(std::span<const pipeline_input> in,
                                        std::span<std::uint64_t> heading) const {
  if (in.size() != heading.size())
    throw std::invalid_argument("heading_pipeline::run_batch: " + std::to_string(in.size()) +
                                " inputs but " + std::to_string(heading.size()) + " headings");
  if (takes_lanes_path())
    return lanes_run(in, [&](std::size_t base, std::size_t n, const detail::lanes_block& b) {
      std::copy_n(b.heading.begin(), n, heading.begin() + static_cast<std::ptrdiff_t>(base));
    });
  constexpr std::size_t B = detail::pipeline_batch_block;
  std::array<pipeline_stages, B> st;
  for (std::size_t base = 0; base < in.size(); base += B) {
    const std::size_t n = std::min(B, in.size() - base);
    run_block(in.data() + base, st.data(), n);
    for (std::size_t k = 0; k < n; ++k) heading[base + k] = st[k].heading;
  }
}

}  // namespace magfx::fixed
