// Bit-exact CORDIC vectoring atan2(y, x): binary-angle output and magnitude, runtime configured,
// built from public micro-steps (pre_rotate, iterate, finish) that the rtl-model reuses.
//
//   magfx::fixed::cordic_atan2 atan2{magfx::fixed::cordic_atan2_config::sized(16, 16)};
//   auto r = atan2(y, x);        // r.angle: 16-bit binary angle, r.magnitude: |(x, y)| rounded
#pragma once

#include <algorithm>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "magfx/fixed/binary_angle.hpp"
#include "magfx/fixed/cordic_angle_estimate.hpp"
#include "magfx/fixed/cordic_lanes.hpp"
#include "magfx/fixed/cordic_sizing.hpp"
#include "magfx/fixed/cordic_table.hpp"
#include "magfx/fixed/int128.hpp"
#include "magfx/fixed/rounding.hpp"
#include "magfx/fixed/simd_path.hpp"

namespace magfx::fixed {

/// Configuration of a CORDIC vectoring unit (see docs/cordic.md for formats and widths).
struct cordic_atan2_config {
  int input_bits = 16;        ///< x, y: signed two's complement, most negative value included
  int angle_bits = 16;        ///< output binary angle W: unsigned, 2^W = one turn
  int iterations = 19;        ///< micro-rotations i = 0 .. iterations-1
  int xy_guard_bits = 11;     ///< G: fraction bits added to x, y before the iterations
  int angle_guard_bits = 10;  ///< Ga: extra fraction bits of the angle accumulator and table
  rounding final_rounding = rounding::half_to_even;  ///< angle (and magnitude) output rounding
  bool compensate_gain = true;  ///< magnitude multiplied by round(2^30 / K_n) (one constant)

  /// Inputs x, y, config from default_cordic_atan2_sizing(input_bits, angle_bits).
  static cordic_atan2_config sized(int input_bits, int angle_bits) {
    const cordic_sizing s = default_cordic_atan2_sizing(input_bits, angle_bits);
    cordic_atan2_config c;
    c.input_bits = input_bits;
    c.angle_bits = angle_bits;
    c.iterations = s.iterations;
    c.xy_guard_bits = s.xy_guard_bits;
    c.angle_guard_bits = s.angle_guard_bits;
    return c;
  }

  /// Internal signed x/y register width: input_bits + 2 + G (|v| <= sqrt2 2^(N-1), gain < 1.65).
  [[nodiscard]] int datapath_bits() const noexcept {
    return cordic_register_bits(input_bits, xy_guard_bits);
  }
  /// Unsigned width of the magnitude output: K_n |v| <= 1.65 sqrt2 2^(N-1) < 2^(N+1), N + 1 bits
  /// (gain compensated or not).
  [[nodiscard]] int magnitude_bits() const noexcept { return input_bits + 1; }
  /// Signed angle register width: W + Ga + 1.
  [[nodiscard]] int angle_register_bits() const noexcept {
    return cordic_angle_register_bits(angle_bits, angle_guard_bits);
  }
  /// Accumulator fraction bits per turn: W + Ga (signed accumulator, |z| < 2^(W+Ga-1)).
  [[nodiscard]] int accumulator_bits() const noexcept { return angle_bits + angle_guard_bits; }

  /// Throws std::invalid_argument naming the first invalid field and its value.
  void validate() const {
    auto fail = [](const char* field, int v, const char* range) {
      throw std::invalid_argument(std::string("cordic_atan2_config: ") + field + " = " +
                                  std::to_string(v) + " outside " + range);
    };
    if (input_bits < 2 || input_bits > 32) fail("input_bits", input_bits, "2..32");
    if (angle_bits < cordic_min_angle_bits || angle_bits > cordic_max_angle_bits)
      fail("angle_bits", angle_bits, "3..40");  // cordic_sizing.hpp's constants
    static_assert(cordic_min_angle_bits == 3 && cordic_max_angle_bits == 40);
    if (iterations < 1 || iterations > 48) fail("iterations", iterations, "1..48");
    if (xy_guard_bits < 0 || datapath_bits() > 62)
      fail("xy_guard_bits", xy_guard_bits, "0..(60 - input_bits)");
    if (angle_guard_bits < 0 || accumulator_bits() > 60)
      fail("angle_guard_bits", angle_guard_bits, "0..(60 - angle_bits)");
  }

  friend bool operator==(const cordic_atan2_config&, const cordic_atan2_config&) = default;
};

/// Output of cordic_atan2.
struct cordic_atan2_result {
  std::uint64_t angle;     ///< atan2(y, x) as a binary angle of angle_bits bits (0 for (0, 0))
  std::int64_t magnitude;  ///< |(x, y)| in input units; times K_n unless compensate_gain
  friend bool operator==(const cordic_atan2_result&, const cordic_atan2_result&) = default;
};

/// Register contents between micro-steps.
struct cordic_atan2_state {
  std::int64_t x;   ///< x register (G guard bits), >= 0 after pre_rotate
  std::int64_t y;   ///< y register, driven toward 0
  std::int64_t z;   ///< angle accumulator, 2^-(W+Ga) turn units
  bool swapped;     ///< octant fold: |y| > |x|, so x and y were exchanged
  bool x_negative;  ///< x < 0 (reflected about the y axis)
  bool y_negative;  ///< y < 0 (reflected about the x axis)
  bool on_axis;     ///< min(|x|, |y|) == 0: first-octant angle exactly 0
  bool diagonal;    ///< |x| == |y| != 0: first-octant angle exactly 45 degrees
  friend bool operator==(const cordic_atan2_state&, const cordic_atan2_state&) = default;
};

/// CORDIC vectoring atan2. Octant pre-rotation (abs, swap) brings every input into
/// 0 <= y <= x, n micro-rotations drive y to 0 accumulating the angle, and finish() rounds the
/// first-octant angle once and unfolds it exactly, so the result is exactly symmetric under the
/// eight reflections of the square (odd in y, mirror in x, swap of x and y).
class cordic_atan2 {
 public:
  /// Validates cfg (std::invalid_argument) and computes the angle table and gain constant.
  explicit cordic_atan2(const cordic_atan2_config& cfg)
      : cfg_((cfg.validate(), cfg)),
        table_(cordic_angle_table(cfg.iterations, cfg.accumulator_bits())),
        estimate_({cfg.input_bits, cfg.angle_bits, cfg.iterations, cfg.xy_guard_bits,
                   cfg.angle_guard_bits, cfg.final_rounding},
                  table_) {
    inverse_gain_ = inverse_gain(cfg_.iterations);
    if (batch_uses_int32())
      for (const std::int64_t t : table_) table32_.push_back(static_cast<std::int32_t>(t));
  }

  [[nodiscard]] const cordic_atan2_config& config() const noexcept { return cfg_; }
  /// Table entry i: round(atan(2^-i) / 2 pi * 2^(W+Ga)).
  [[nodiscard]] std::span<const std::int64_t> angle_table() const noexcept { return table_; }
  /// round(2^30 / K_n), the unsigned Q0.30 gain compensation constant.
  [[nodiscard]] std::int64_t inverse_gain_q30() const noexcept { return inverse_gain_; }

  /// Throws std::out_of_range unless v fits input_bits signed bits.
  [[gnu::cold]] void check_input(std::int64_t v, const char* name) const {
    const std::int64_t lim = std::int64_t{1} << (cfg_.input_bits - 1);
    if (v < -lim || v >= lim)
      throw std::out_of_range(std::string("cordic_atan2: input ") + name + " = " +
                              std::to_string(v) + " outside signed " +
                              std::to_string(cfg_.input_bits) + "-bit range");
  }

  /// Octant fold: x' = max(|x|, |y|) 2^G, y' = min(|x|, |y|) 2^G, z = 0, flags recorded.
  [[nodiscard]] cordic_atan2_state pre_rotate(std::int64_t y, std::int64_t x) const {
    const octant o = fold(y, x);
    const int g = cfg_.xy_guard_bits;
    return {o.hi << g,    o.lo << g,    0,         o.swapped,
            o.x_negative, o.y_negative, o.lo == 0, o.lo == o.hi && o.lo != 0};
  }

  /// Micro-rotation i: floor shifts, direction from the sign of y (y >= 0 rotates clockwise:
  /// x += y >> i, y -= x >> i, z += t_i; y < 0 the opposite). Branchless: m = sign mask of y and
  /// (v ^ m) - m is v or -v, as the batch lanes do.
  [[nodiscard]] cordic_atan2_state iterate(cordic_atan2_state s, int i) const noexcept {
    return rotate_toward_zero(s, i, table_[static_cast<std::size_t>(i)]);
  }

  /// Round the accumulator to W bits (final_rounding), apply the exact axis/diagonal values,
  /// unfold the octant modulo 2^W; magnitude = x with G removed (times the inverse gain).
  [[nodiscard]] cordic_atan2_result finish(const cordic_atan2_state& s) const noexcept {
    std::int64_t mag = 0;
    if (cfg_.compensate_gain)
      mag = static_cast<std::int64_t>(shift_right(static_cast<i128>(s.x) * inverse_gain_,
                                                  cfg_.xy_guard_bits + inverse_gain_bits,
                                                  cfg_.final_rounding));
    else
      mag = shift_right(s.x, cfg_.xy_guard_bits, cfg_.final_rounding);
    return {finish_angle(s), mag};
  }

  /// The angle of finish(s) alone.
  [[nodiscard]] std::uint64_t finish_angle(const cordic_atan2_state& s) const noexcept {
    std::int64_t r = shift_right(s.z, cfg_.angle_guard_bits, cfg_.final_rounding);
    if (s.on_axis) r = 0;
    if (s.diagonal) r = std::int64_t{1} << (cfg_.angle_bits - 3);
    return unfold(r, s.swapped, s.x_negative, s.y_negative);
  }

  /// atan2(y, x) and |(x, y)|: pre_rotate, iterations 0..n-1, finish.
  [[nodiscard]] cordic_atan2_result operator()(std::int64_t y, std::int64_t x) const {
    return finish(rotate_all(pre_rotate(y, x)));
  }

  /// operator()(y, x).angle, mostly without the micro-rotations: the exact first-octant angle in
  /// double decides the rounded output whenever it lies farther from a rounding boundary than the
  /// proven bound on the accumulator's error (cordic_angle_estimate.hpp; about 89 % of uniform
  /// 16-bit pairs); the others run every micro-rotation. Equal on every input (exhaustive at
  /// 16 bits).
  [[nodiscard]] std::uint64_t angle(std::int64_t y, std::int64_t x) const {
    const octant o = fold(y, x);
    const std::int64_t r = estimate_.rounded(o.lo, o.hi);
    if (r >= 0) [[likely]]
      return unfold(r, o.swapped, o.x_negative, o.y_negative);
    return rotated_angle(y, x);
  }

  /// The rounding test of angle() (windows by input length, the exact angle).
  [[nodiscard]] const cordic_angle_estimate& estimate() const noexcept { return estimate_; }

  /// True if batch() runs in int32 lanes (datapath and accumulator fit 31 bits, W <= 32).
  [[nodiscard]] bool batch_uses_int32() const noexcept {
    return cfg_.datapath_bits() <= 31 && cfg_.accumulator_bits() <= 30 && cfg_.angle_bits <= 32;
  }

  /// Angles of many pairs, equal to operator()(y[k], x[k]).angle for every k. Branchless blocks
  /// of int32 lanes on active_simd_path() when batch_uses_int32(), else the scalar path.
  /// Throws std::invalid_argument on size mismatch or angle_bits > 32, std::out_of_range on an
  /// input outside input_bits.
  void batch(std::span<const std::int32_t> y, std::span<const std::int32_t> x,
             std::span<std::uint32_t> angle) const;

 private:
  /// Micro-rotations 0 .. n-1 from a pre-rotated state. pre_rotate leaves 0 <= y <= x, so
  /// micro-rotation 0 is clockwise for every input: its direction needs no sign test
  /// (iterate(s, 0) computes the same state).
  [[nodiscard]] cordic_atan2_state rotate_all(cordic_atan2_state s) const noexcept {
    s = rotate_by_mask(s, 0, table_[0], 0);
    for (int i = 1; i < cfg_.iterations; ++i) s = iterate(s, i);
    return s;
  }

  /// angle()'s fallback, out of line (and from y, x again, so the shortcut keeps no state in
  /// memory for it) so the shortcut stays small where it is inlined.
  [[gnu::noinline]] std::uint64_t rotated_angle(std::int64_t y, std::int64_t x) const {
    return finish_angle(rotate_all(pre_rotate(y, x)));
  }

  /// The octant fold of pre_rotate before the guard bits: hi = max(|x|, |y|), lo = min.
  struct octant {
    std::int64_t hi, lo;
    bool swapped, x_negative, y_negative;
  };
  [[nodiscard]] octant fold(std::int64_t y, std::int64_t x) const {
    // One unsigned compare per input (v + lim < 2 lim); check_input names the offender.
    const auto lim = std::uint64_t{1} << (cfg_.input_bits - 1);
    if (static_cast<std::uint64_t>(y) + lim >= 2 * lim ||
        static_cast<std::uint64_t>(x) + lim >= 2 * lim) [[unlikely]] {
      check_input(y, "y");
      check_input(x, "x");
    }
    const std::int64_t ax = x < 0 ? -x : x, ay = y < 0 ? -y : y;
    const bool swap = ay > ax;
    return {swap ? ay : ax, swap ? ax : ay, swap, x < 0, y < 0};
  }

  /// The first-octant angle r (W bits) unfolded by the octant flags, modulo 2^W. Branchless (the
  /// flags are data-dependent): with m = -flag, (a ^ m) - m is a or -a, and base & m adds the
  /// base only when the flag is set.
  [[nodiscard]] std::uint64_t unfold(std::int64_t r, bool swapped, bool x_negative,
                                     bool y_negative) const noexcept {
    const std::int64_t ms = -static_cast<std::int64_t>(swapped);
    const std::int64_t mx = -static_cast<std::int64_t>(x_negative);
    const std::int64_t my = -static_cast<std::int64_t>(y_negative);
    std::int64_t a = ((r ^ ms) - ms) + (quarter_ & ms);  // swapped: quarter - r
    a = ((a ^ mx) - mx) + (half_ & mx);                  // x < 0: half - a
    a = (a ^ my) - my;                                   // y < 0: -a
    return static_cast<std::uint64_t>(a) & angle_mask_;  // modulo 2^W (wrap_angle)
  }

  /// iterate(s, i) with table entry t.
  [[gnu::always_inline]] static cordic_atan2_state rotate_toward_zero(cordic_atan2_state s, int i,
                                                                      std::int64_t t) noexcept {
    return rotate_by_mask(s, i, t, s.y >> 63);  // m: 0 when y >= 0, -1 when y < 0
  }

  /// Micro-rotation i in the direction of mask m (0 clockwise, -1 counter-clockwise). Written
  /// (y + m) - (xs ^ m) rather than y - ((xs ^ m) - m): the same integer, but y + m and xs ^ m
  /// run in parallel, so y's dependency chain (the sign test of the next iteration waits on it)
  /// is 3 operations per iteration instead of 4; the scalar atan2 is bound by that chain.
  [[gnu::always_inline]] static cordic_atan2_state rotate_by_mask(cordic_atan2_state s, int i,
                                                                  std::int64_t t,
                                                                  std::int64_t m) noexcept {
    const std::int64_t xs = s.x >> i, ys = s.y >> i;  // arithmetic shift = floor (C++20)
    s.x = (s.x - m) + (ys ^ m);
    s.y = (s.y + m) - (xs ^ m);
    s.z += (t ^ m) - m;
    return s;
  }

  template <rounding R, simd_path P>
  void batch_block32(const std::int32_t* y, const std::int32_t* x, std::uint32_t* out,
                     std::size_t count) const noexcept;

  cordic_atan2_config cfg_;
  std::vector<std::int64_t> table_;
  cordic_angle_estimate estimate_;     // after table_, from which it is built
  std::vector<std::int32_t> table32_;  // the same table for the int32 batch lanes
  std::int64_t inverse_gain_ = 0;
  // unfold()'s constants: a quarter and a half turn, and 2^W - 1.
  std::int64_t quarter_ = std::int64_t{1} << (cfg_.angle_bits - 2);
  std::int64_t half_ = std::int64_t{1} << (cfg_.angle_bits - 1);
  std::uint64_t angle_mask_ = (std::uint64_t{1} << cfg_.angle_bits) - 1U;
};

template <rounding R, simd_path P>
void cordic_atan2::batch_block32(const std::int32_t* y, const std::int32_t* x, std::uint32_t* out,
                                 std::size_t count) const noexcept {
  // Blocks of path P's lane count: small enough that the registers of a whole block stay in
  // vector registers across all micro-rotations (no loads/stores inside the iteration loop).
  constexpr auto block = static_cast<std::size_t>(detail::cordic_lanes<P, std::int32_t>);
  const int g = cfg_.xy_guard_bits, ga = cfg_.angle_guard_bits, w = cfg_.angle_bits;
  const int n = cfg_.iterations;
  const std::uint32_t mask = w == 32 ? ~0U : (1U << w) - 1U;
  const auto quarter = static_cast<std::int32_t>(1U << (w - 2));
  const auto half = static_cast<std::uint32_t>(1U << (w - 1));
  const auto eighth = static_cast<std::int32_t>(1U << (w - 3));
  for (std::size_t base = 0; base < count; base += block) {
    const std::size_t m = std::min(block, count - base);
    std::int32_t xin[block] = {}, yin[block] = {};  // a short tail is padded with (0, 0)
    for (std::size_t k = 0; k < m; ++k) {
      xin[k] = x[base + k];
      yin[k] = y[base + k];
    }
    std::int32_t bx[block], by[block], bz[block], flags[block];
    for (std::size_t k = 0; k < block; ++k) {  // octant fold, flags packed in one lane
      const std::int32_t xv = xin[k], yv = yin[k];
      const std::int32_t sx = xv >> 31, sy = yv >> 31;
      const std::int32_t ax = (xv ^ sx) - sx, ay = (yv ^ sy) - sy;
      const std::int32_t sw = -static_cast<std::int32_t>(ay > ax);
      const std::int32_t hi = (ax & ~sw) | (ay & sw), lo = (ay & ~sw) | (ax & sw);
      bx[k] = static_cast<std::int32_t>(static_cast<std::uint32_t>(hi) << g);
      by[k] = static_cast<std::int32_t>(static_cast<std::uint32_t>(lo) << g);
      bz[k] = 0;
      flags[k] = (sw & 1) | (sx & 2) | (sy & 4) | (static_cast<std::int32_t>(lo == 0) << 3) |
                 (static_cast<std::int32_t>(lo == hi && lo != 0) << 4);
    }
    detail::cordic_iterate_lanes<true, P>(bx, by, bz, table32_.data(), n);
    std::uint32_t res[block];
    for (std::size_t k = 0; k < block; ++k) {
      // int32 rounding (the accumulator fits 30 bits): no int128 fallback, so the loop
      // vectorises.
      std::int32_t r = detail::shift_right_impl<std::int32_t, std::uint32_t>(bz[k], ga, R);
      const std::int32_t f = flags[k];
      const std::int32_t axis = -((f >> 3) & 1), diag = -((f >> 4) & 1);
      r = (r & ~axis) & ~diag;
      r |= eighth & diag;
      const std::int32_t sw = -(f & 1);
      const std::int32_t a1 = (r & ~sw) | ((quarter - r) & sw);
      const auto ua1 = static_cast<std::uint32_t>(a1);
      const std::uint32_t sxm = 0U - static_cast<std::uint32_t>((f >> 1) & 1);
      const std::uint32_t sym = 0U - static_cast<std::uint32_t>((f >> 2) & 1);
      const std::uint32_t a2 = (ua1 & ~sxm) | ((half - ua1) & sxm);
      const std::uint32_t a3 = (a2 ^ sym) - sym;  // -a2 when y < 0, mod 2^32
      res[k] = a3 & mask;
    }
    for (std::size_t k = 0; k < m; ++k) out[base + k] = res[k];
  }
}

inline void cordic_atan2::batch(std::span<const std::int32_t> y, std::span<const std::int32_t> x,
                                std::span<std::uint32_t> angle) const {
  if (y.size() != x.size() || y.size() != angle.size())
    throw std::invalid_argument("cordic_atan2::batch: y, x and angle sizes differ (" +
                                std::to_string(y.size()) + ", " + std::to_string(x.size()) + ", " +
                                std::to_string(angle.size()) + ")");
  if (cfg_.angle_bits > 32)
    throw std::invalid_argument(
        "cordic_atan2::batch: angle_bits = " + std::to_string(cfg_.angle_bits) + " above 32");
  // Range check first (a vectorisable min/max pass), then name the first offender.
  const std::int64_t lim = std::int64_t{1} << (cfg_.input_bits - 1);
  std::int32_t lo = 0, hi = 0;
  for (std::size_t k = 0; k < y.size(); ++k) {
    lo = std::min({lo, y[k], x[k]});
    hi = std::max({hi, y[k], x[k]});
  }
  if (lo < -lim || hi >= lim) {
    for (std::size_t k = 0; k < y.size(); ++k) {
      check_input(y[k], ("y[" + std::to_string(k) + "]").c_str());
      check_input(x[k], ("x[" + std::to_string(k) + "]").c_str());
    }
  }
  if (!batch_uses_int32()) {
    for (std::size_t k = 0; k < y.size(); ++k)
      angle[k] = static_cast<std::uint32_t>((*this)(y[k], x[k]).angle);
    return;
  }
  with_rounding(cfg_.final_rounding, [&]<rounding R>() {
    with_simd_path(
        [&]<simd_path P>() { batch_block32<R, P>(y.data(), x.data(), angle.data(), y.size()); });
  });
}

}  // namespace magfx::fixed
