// Bit-exact CORDIC rotation: rotate a vector (x, y) by a binary angle (tilt compensation without
// explicit sin/cos) and sin/cos of a binary angle, gain compensated, from public micro-steps.
//
//   magfx::fixed::cordic_rotate rot{magfx::fixed::cordic_rotate_config::sized(16, 16)};
//   auto v = rot.rotate(x, y, angle);   // R(angle) (x, y), input units, 17-bit signed
//   auto sc = rot.sincos(angle);        // cos, sin in Q2.14 (vector_bits = 16)
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <numbers>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "magfx/fixed/binary_angle.hpp"
#include "magfx/fixed/cordic_lanes.hpp"
#include "magfx/fixed/cordic_sizing.hpp"
#include "magfx/fixed/cordic_table.hpp"
#include "magfx/fixed/int128.hpp"
#include "magfx/fixed/rounding.hpp"

namespace magfx::fixed {

/// Configuration of a CORDIC rotation unit (docs/cordic.md, "Rotation").
struct cordic_rotate_config {
  int vector_bits = 16;      ///< B: input x, y signed B bits; sin/cos output Q2.(B-2), B bits
  int angle_bits = 16;       ///< W: input binary angle, 2^W = one turn
  int iterations = 20;       ///< micro-rotations i = 0 .. iterations-1
  int xy_guard_bits = 8;     ///< G: fraction bits added to the x/y registers
  int angle_guard_bits = 9;  ///< Ga: extra fraction bits of the angle register and table
  rounding final_rounding = rounding::half_to_even;  ///< output rounding

  /// Sizing (docs/cordic.md): n = B + 4, G = ceil(log2(10 n)),
  /// Ga = max(0, ceil(log2(10 pi n) + B - W - 1/2)); each of the three error terms <= 0.1 LSB.
  static cordic_rotate_config sized(int vector_bits, int angle_bits) {
    cordic_rotate_config c;
    c.vector_bits = vector_bits;
    c.angle_bits = angle_bits;
    c.iterations = vector_bits + 4;
    c.xy_guard_bits = static_cast<int>(std::ceil(std::log2(10.0 * c.iterations)));
    const double ga = std::ceil(std::log2(10.0 * std::numbers::pi * c.iterations) + vector_bits -
                                angle_bits - 0.5);
    c.angle_guard_bits = ga > 0 ? static_cast<int>(ga) : 0;
    return c;
  }

  /// Fraction bits of sin/cos: B - 2 (so +-1 is representable in B signed bits).
  [[nodiscard]] int sincos_frac_bits() const noexcept { return vector_bits - 2; }
  /// Internal signed x/y register width: B + 2 + G (pre-rotation negation and gain < 1.65).
  [[nodiscard]] int datapath_bits() const noexcept {
    return cordic_register_bits(vector_bits, xy_guard_bits);
  }
  /// Width the gain-compensated rotation is rounded into: the x/y register less its G guard
  /// bits, B + 2 (the value itself fits rotated_bits).
  [[nodiscard]] int result_bits() const noexcept { return datapath_bits() - xy_guard_bits; }
  /// Signed angle register width: W + Ga + 1.
  [[nodiscard]] int angle_register_bits() const noexcept {
    return cordic_angle_register_bits(angle_bits, angle_guard_bits);
  }
  /// Width of a rotated vector's components: |R v| <= sqrt2 2^(B-1) < 2^B, signed B + 1 bits.
  [[nodiscard]] static constexpr int rotated_bits(int vector_bits) noexcept {
    return vector_bits + 1;
  }

  /// Throws std::invalid_argument naming the first invalid field and its value.
  void validate() const {
    auto fail = [](const char* field, int v, const char* range) {
      throw std::invalid_argument(std::string("cordic_rotate_config: ") + field + " = " +
                                  std::to_string(v) + " outside " + range);
    };
    if (vector_bits < 3 || vector_bits > 30) fail("vector_bits", vector_bits, "3..30");
    if (angle_bits < cordic_min_angle_bits || angle_bits > cordic_max_angle_bits)
      fail("angle_bits", angle_bits, "3..40");  // cordic_sizing.hpp's constants
    static_assert(cordic_min_angle_bits == 3 && cordic_max_angle_bits == 40);
    if (iterations < 1 || iterations > 48) fail("iterations", iterations, "1..48");
    if (xy_guard_bits < 0 || datapath_bits() + inverse_gain_bits > 62)
      fail("xy_guard_bits", xy_guard_bits, "0..(30 - vector_bits)");
    if (angle_guard_bits < 0 || angle_bits + angle_guard_bits > 60)
      fail("angle_guard_bits", angle_guard_bits, "0..(60 - angle_bits)");
  }

  friend bool operator==(const cordic_rotate_config&, const cordic_rotate_config&) = default;
};

/// Registers between micro-steps of the rotation.
struct cordic_rotate_state {
  std::int64_t x;  ///< x register, G guard bits
  std::int64_t y;  ///< y register, G guard bits
  std::int64_t z;  ///< remaining angle, 2^-(W+Ga) turn units, driven toward 0
  friend bool operator==(const cordic_rotate_state&, const cordic_rotate_state&) = default;
};

/// A rotated vector (input units) or (cos, sin) in Q2.(B-2).
struct cordic_vec2 {
  std::int64_t x;  ///< first component (cos for sincos)
  std::int64_t y;  ///< second component (sin for sincos)
  friend bool operator==(const cordic_vec2&, const cordic_vec2&) = default;
};

/// CORDIC in rotation mode. The angle's nearest quarter turn is applied exactly by swap/negate,
/// leaving |phi| <= 45 degrees for n micro-rotations driven by the sign of z.
class cordic_rotate {
 public:
  /// Validates cfg and computes the angle table and the gain constant.
  explicit cordic_rotate(const cordic_rotate_config& cfg) : cfg_(cfg) {
    cfg_.validate();
    table_ = cordic_angle_table(cfg_.iterations, cfg_.angle_bits + cfg_.angle_guard_bits);
    inverse_gain_ = inverse_gain(cfg_.iterations);
  }

  [[nodiscard]] const cordic_rotate_config& config() const noexcept { return cfg_; }
  /// round(2^30 / K_n), unsigned Q0.30.
  [[nodiscard]] std::int64_t inverse_gain_q30() const noexcept { return inverse_gain_; }

  /// Quarter-turn pre-rotation of register values (x, y) (already scaled) by the angle's nearest
  /// multiple k of 90 degrees; z = (angle - k 2^(W-2)) 2^Ga in [-2^(W+Ga-3), 2^(W+Ga-3)).
  [[nodiscard]] cordic_rotate_state pre_rotate(std::int64_t x, std::int64_t y,
                                               std::uint64_t angle) const noexcept {
    const int w = cfg_.angle_bits;
    const std::uint64_t a = angle & ((std::uint64_t{1} << w) - 1U);
    const std::uint64_t k = ((a + (std::uint64_t{1} << (w - 3))) >> (w - 2)) & 3U;
    const std::int64_t phi = signed_angle(a - (k << (w - 2)), w);
    cordic_rotate_state s{x, y, phi * (std::int64_t{1} << cfg_.angle_guard_bits)};
    if (k == 1) s = {-y, x, s.z};
    if (k == 2) s = {-x, -y, s.z};
    if (k == 3) s = {y, -x, s.z};
    return s;
  }

  /// Micro-rotation i: z >= 0 rotates counter-clockwise by atan(2^-i); floor shifts.
  [[nodiscard]] cordic_rotate_state iterate(cordic_rotate_state s, int i) const noexcept {
    const std::int64_t xs = s.x >> i, ys = s.y >> i;
    const std::int64_t t = table_[static_cast<std::size_t>(i)];
    // Branchless (the direction is data-dependent and mispredicts half the time): m is the sign
    // mask of z and (v ^ m) - m is v for z >= 0, -v for z < 0.
    const std::int64_t m = s.z >> 63;
    s.x -= (ys ^ m) - m;
    s.y += (xs ^ m) - m;
    s.z -= (t ^ m) - m;
    return s;
  }

  /// R(angle) (x, y) for signed vector_bits inputs, gain compensated by one constant multiply
  /// with round(2^30 / K_n), rounded once: signed (B+1)-bit result in input units.
  [[nodiscard]] cordic_vec2 rotate(std::int64_t x, std::int64_t y, std::uint64_t angle) const {
    cordic_rotate_state s = start_rotate(x, y, angle);
    for (int i = 0; i < cfg_.iterations; ++i) s = iterate(s, i);
    return finish_rotate(s);
  }

  /// First step of rotate(): input check, G guard bits appended, quarter-turn pre-rotation.
  [[nodiscard]] cordic_rotate_state start_rotate(std::int64_t x, std::int64_t y,
                                                 std::uint64_t angle) const {
    check_input(x, "x");
    check_input(y, "y");
    const int g = cfg_.xy_guard_bits;
    return pre_rotate(x * (std::int64_t{1} << g), y * (std::int64_t{1} << g), angle);
  }

  /// Last step of rotate(): gain compensation by round(2^30 / K_n) and the one output rounding.
  [[nodiscard]] cordic_vec2 finish_rotate(const cordic_rotate_state& s) const noexcept {
    const int shift = cfg_.xy_guard_bits + inverse_gain_bits;
    return {shift_right(s.x * inverse_gain_, shift, cfg_.final_rounding),
            shift_right(s.y * inverse_gain_, shift, cfg_.final_rounding)};
  }

  /// (cos, sin) of a binary angle in Q2.(B-2): rotates (2^(B-2+G) / K_n, 0) so no multiply is
  /// needed; the start value comes from the Q0.30 constant, rounded to nearest.
  [[nodiscard]] cordic_vec2 sincos(std::uint64_t angle) const noexcept {
    cordic_rotate_state s = start_sincos(angle);
    for (int i = 0; i < cfg_.iterations; ++i) s = iterate(s, i);
    return finish_sincos(s);
  }

  /// First step of sincos(): the constant start vector (2^(B-2+G) / K_n, 0), pre-rotated.
  [[nodiscard]] cordic_rotate_state start_sincos(std::uint64_t angle) const noexcept {
    const int g = cfg_.xy_guard_bits, f = cfg_.sincos_frac_bits();
    const i128 scaled = static_cast<i128>(inverse_gain_) << (f + g);
    const auto x0 =
        static_cast<std::int64_t>(shift_right(scaled, inverse_gain_bits, rounding::half_to_even));
    return pre_rotate(x0, 0, angle);
  }

  /// Last step of sincos(): the G guard bits rounded off (no multiply).
  [[nodiscard]] cordic_vec2 finish_sincos(const cordic_rotate_state& s) const noexcept {
    const int g = cfg_.xy_guard_bits;
    return {shift_right(s.x, g, cfg_.final_rounding), shift_right(s.y, g, cfg_.final_rounding)};
  }

  /// True if sincos_batch() runs in int32 lanes: |x|, |y| <= 2^(B-2+G) + 2 n stays below 2^31
  /// when B - 2 + G <= 29, and |z| <= 2^(W+Ga-3) when W + Ga <= 32.
  [[nodiscard]] bool sincos_batch_uses_int32() const noexcept {
    return cfg_.sincos_frac_bits() + cfg_.xy_guard_bits <= 29 &&
           cfg_.angle_bits + cfg_.angle_guard_bits <= 32;
  }

  /// (c[k], s[k]) = sincos(angle[k]) for every k, bit for bit: the micro-rotations run over
  /// blocks of lanes (int32 when sincos_batch_uses_int32(), else int64) on active_simd_path();
  /// start_sincos and finish_sincos are the scalar steps. Throws std::invalid_argument if the
  /// three sizes differ.
  void sincos_batch(std::span<const std::uint64_t> angle, std::span<std::int64_t> c,
                    std::span<std::int64_t> s) const;

  /// The angle table: entry i = round(atan(2^-i) / 2 pi * 2^(W+Ga)).
  [[nodiscard]] std::span<const std::int64_t> angle_table() const noexcept { return table_; }

  /// Error budget per output component, in output LSB, for a vector of length `magnitude` (input
  /// units; 2^(B-2) for sincos): e_round + |v| (2^-(n-1) + 2 pi n 2^-(W+Ga+1))
  ///   + 1.65 n 2^-G (floor shifts) + |v| 2^-30 + 2^-G (constant and its rounding).
  [[nodiscard]] double error_bound_lsb(double magnitude) const {
    const double n = cfg_.iterations;
    const double e_round = final_rounding_error(cfg_.final_rounding);
    const double angle_err = std::ldexp(1.0, -(cfg_.iterations - 1)) +
                             2.0 * std::numbers::pi * n *
                                 std::ldexp(1.0, -(cfg_.angle_bits + cfg_.angle_guard_bits + 1));
    return e_round + magnitude * angle_err + 1.65 * n * std::ldexp(1.0, -cfg_.xy_guard_bits) +
           magnitude * std::ldexp(1.0, -inverse_gain_bits) + std::ldexp(1.0, -cfg_.xy_guard_bits);
  }

 private:
  static double final_rounding_error(rounding m) noexcept {
    return (m == rounding::trunc_to_neg_inf || m == rounding::trunc_to_zero) ? 1.0 : 0.5;
  }
  void check_input(std::int64_t v, const char* name) const {
    const std::int64_t lim = std::int64_t{1} << (cfg_.vector_bits - 1);
    if (v < -lim || v >= lim)
      throw std::out_of_range(std::string("cordic_rotate: input ") + name + " = " +
                              std::to_string(v) + " outside signed " +
                              std::to_string(cfg_.vector_bits) + "-bit range");
  }

  template <class T, simd_path P>
  void sincos_lanes(const std::uint64_t* angle, std::int64_t* c, std::int64_t* s,
                    std::size_t count) const noexcept;
  template <class T>
  void finish_lanes(const T* x, const T* y, std::int64_t* c, std::int64_t* s, std::size_t m,
                    int g) const noexcept;

  cordic_rotate_config cfg_;
  std::vector<std::int64_t> table_;
  std::int64_t inverse_gain_ = 0;
};

template <class T, simd_path P>
void cordic_rotate::sincos_lanes(const std::uint64_t* angle, std::int64_t* c, std::int64_t* s,
                                 std::size_t count) const noexcept {
  // Blocks of path P's lanes: the x, y, z registers of a block stay in vector registers across
  // the micro-rotations. Values fit T (see sincos_batch_uses_int32), so T arithmetic equals
  // int64's.
  constexpr auto block = static_cast<std::size_t>(detail::cordic_lanes<P, T>);
  const int n = cfg_.iterations;
  T table[48];
  for (int i = 0; i < n; ++i) table[i] = static_cast<T>(table_[static_cast<std::size_t>(i)]);
  const std::int64_t x0 = start_sincos(0).x;
  const int w = cfg_.angle_bits, g = cfg_.xy_guard_bits;
  const std::uint64_t wmask = (std::uint64_t{1} << w) - 1U, eighth = std::uint64_t{1} << (w - 3);
  const std::int64_t ga = std::int64_t{1} << cfg_.angle_guard_bits;
  for (std::size_t base = 0; base < count; base += block) {
    const std::size_t m = std::min(block, count - base);
    T bx[block] = {}, by[block] = {}, bz[block] = {};  // a short tail runs on zeros
    for (std::size_t k = 0; k < m; ++k) {
      // pre_rotate(x0, 0, angle), branchless: quarter k gives (x0, 0), (0, x0), (-x0, 0), (0, -x0).
      const std::uint64_t a = angle[base + k] & wmask;
      const std::uint64_t q = ((a + eighth) >> (w - 2)) & 3U;
      const std::int64_t phi = signed_angle(a - (q << (w - 2)), w);
      const std::int64_t sign = -static_cast<std::int64_t>(q >> 1);  // -1 for quarters 2, 3
      const std::int64_t v = (x0 ^ sign) - sign;
      const std::int64_t odd = -static_cast<std::int64_t>(q & 1U);
      bx[k] = static_cast<T>(v & ~odd);
      by[k] = static_cast<T>(v & odd);
      bz[k] = static_cast<T>(phi * ga);
    }
    detail::cordic_iterate_lanes<false, P>(bx, by, bz, table, n);
    finish_lanes(bx, by, c + base, s + base, m, g);  // finish_sincos: the G bits rounded off
  }
}

template <class T>
void cordic_rotate::finish_lanes(const T* x, const T* y, std::int64_t* c, std::int64_t* s,
                                 std::size_t m, int g) const noexcept {
  with_rounding(cfg_.final_rounding, [&]<rounding R>() {
    for (std::size_t k = 0; k < m; ++k) {
      c[k] = shift_right<R>(std::int64_t{x[k]}, g);
      s[k] = shift_right<R>(std::int64_t{y[k]}, g);
    }
  });
}

inline void cordic_rotate::sincos_batch(std::span<const std::uint64_t> angle,
                                        std::span<std::int64_t> c,
                                        std::span<std::int64_t> s) const {
  if (angle.size() != c.size() || angle.size() != s.size())
    throw std::invalid_argument("cordic_rotate::sincos_batch: angle, c and s sizes differ (" +
                                std::to_string(angle.size()) + ", " + std::to_string(c.size()) +
                                ", " + std::to_string(s.size()) + ")");
  const bool narrow = sincos_batch_uses_int32();
  with_simd_path([&]<simd_path P>() {
    if (narrow)
      sincos_lanes<std::int32_t, P>(angle.data(), c.data(), s.data(), angle.size());
    else
      sincos_lanes<std::int64_t, P>(angle.data(), c.data(), s.data(), angle.size());
  });
}

}  // namespace magfx::fixed
