// Integer synthesis of readings: default constants, exact inverse calibration, CORDIC rotations.
#include "magfx/vectors/reading_synthesis.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "magfx/fixed/binary_angle.hpp"
#include "magfx/fixed/qformat.hpp"

namespace magfx::vectors {

namespace {
using fixed::i128;

/// floor(n / d) for d > 0.
i128 floor_div(i128 n, i128 d) {
  i128 q = n / d;
  if (n % d != 0 && n < 0) --q;
  return q;
}
/// n / d rounded half up, d > 0.
i128 round_div(i128 n, i128 d) {
  return floor_div(2 * n + d, 2 * d);
}

std::int64_t clip(std::int64_t v, int bits) {
  const std::int64_t lim = std::int64_t{1} << (bits - 1);
  return v < -lim ? -lim : (v > lim - 1 ? lim - 1 : v);
}

/// The rotation unit of the synthesis: 27-bit vectors, 32-bit angles. Its accuracy only shapes
/// the inputs (the expected outputs are computed from the inputs), so it needs no budget.
fixed::cordic_rotate_config synth_rotation() {
  fixed::cordic_rotate_config c;
  c.vector_bits = 27;
  c.angle_bits = 32;
  c.iterations = 16;  // residual angle atan(2^-15): plenty for shaping inputs, and fast
  c.xy_guard_bits = 3;
  c.angle_guard_bits = 2;
  c.final_rounding = fixed::rounding::half_to_even;
  return c;
}
/// Fraction bits of the matrix and offset used by the synthesis inverse (see the constructor).
constexpr int synth_frac = 20;
}  // namespace

fixed::pipeline_constants default_constants(const fixed::pipeline_spec& s) {
  fixed::pipeline_constants k;
  const double offset_frac[3] = {0.047, -0.027, 0.020};
  const double matrix[9] = {1.021, 0.014, -0.009, 0.014, 0.987, 0.011, -0.009, 0.011, 0.994};
  const double deviation_deg[5] = {0.8, -1.3, 0.6, 0.25, -0.35};
  const double full = std::ldexp(1.0, s.mag_bits - 1);
  for (std::size_t n = 0; n < 2; ++n) {
    for (std::size_t i = 0; i < 3; ++i) {
      const double o = offset_frac[i] * full * (n == 0 ? 1.0 : -1.0);
      k.sensor[n].offset[i] = fixed::from_double(o, s.offset);
    }
    for (std::size_t i = 0; i < 9; ++i)
      k.sensor[n].matrix[i] = fixed::from_double(matrix[i], s.matrix);
  }
  if (s.deviation) {
    const double lsb_per_deg = std::ldexp(1.0, s.heading_bits) / 360.0;
    for (std::size_t i = 0; i < 5; ++i)
      k.deviation[i] = fixed::from_double(deviation_deg[i] * lsb_per_deg, s.deviation_coef);
    k.declination = fixed::from_double(3.5 * lsb_per_deg, s.deviation_coef);
  }
  return k;
}

std::uint64_t degrees_to_angle(std::int64_t num, std::int64_t den, int bits) {
  const i128 n = static_cast<i128>(num) * (i128{1} << bits);
  const i128 d = static_cast<i128>(den) * 360;
  const i128 r = d > 0 ? round_div(n, d) : round_div(-n, -d);
  return static_cast<std::uint64_t>(r) & ((std::uint64_t{1} << bits) - 1U);
}

reading_synth::reading_synth(const fixed::pipeline_spec& spec,
                             const fixed::pipeline_constants& constants)
    : spec_(spec), k_(constants), rot_(synth_rotation()) {
  if (spec.mag_bits > 25)
    throw std::invalid_argument("vectors: magnetometer.bits = " + std::to_string(spec.mag_bits) +
                                " above 25, the synthesis limit");
  if (spec.attitude == fixed::attitude_source::accelerometer && spec.accel_bits > 25)
    throw std::invalid_argument("vectors: accelerometer_bits = " + std::to_string(spec.accel_bits) +
                                " above 25, the synthesis limit");
  e_ = std::min(8, 25 - spec.mag_bits);
  for (std::size_t n = 0; n < static_cast<std::size_t>(spec.sensors); ++n) {
    // The inverse only shapes the inputs (outputs are computed from them), so the matrix is
    // rounded to at most synth_frac bits first: that keeps every product inside 128 bits.
    const auto& m = k_.sensor[n].matrix;
    const int drop = std::max(0, spec.matrix.frac - synth_frac);
    auto a = [&](int r, int c) {
      return static_cast<i128>(
          fixed::shift_right(m[3 * static_cast<std::size_t>(r) + static_cast<std::size_t>(c)], drop,
                             fixed::rounding::half_to_even));
    };
    auto& j = adj_[n];
    // adj(m)_rc = cofactor_cr.
    j[0] = a(1, 1) * a(2, 2) - a(1, 2) * a(2, 1);
    j[1] = a(0, 2) * a(2, 1) - a(0, 1) * a(2, 2);
    j[2] = a(0, 1) * a(1, 2) - a(0, 2) * a(1, 1);
    j[3] = a(1, 2) * a(2, 0) - a(1, 0) * a(2, 2);
    j[4] = a(0, 0) * a(2, 2) - a(0, 2) * a(2, 0);
    j[5] = a(0, 2) * a(1, 0) - a(0, 0) * a(1, 2);
    j[6] = a(1, 0) * a(2, 1) - a(1, 1) * a(2, 0);
    j[7] = a(0, 1) * a(2, 0) - a(0, 0) * a(2, 1);
    j[8] = a(0, 0) * a(1, 1) - a(0, 1) * a(1, 0);
    det_[n] = a(0, 0) * j[0] + a(0, 1) * j[3] + a(0, 2) * j[6];
    if (det_[n] == 0)
      throw std::invalid_argument("vectors: calibration matrix of sensor " + std::to_string(n + 1) +
                                  " is singular");
  }
}

std::array<std::int64_t, 3> reading_synth::level_to_body(std::array<std::int64_t, 3> v,
                                                         std::uint32_t pitch,
                                                         std::uint32_t roll) const {
  // (Rx(roll) Ry(pitch))^T = Ry(-pitch) Rx(-roll): Rx turns (y, z), Ry turns (z, x).
  const fixed::cordic_vec2 r1 = rot_.rotate(v[1], v[2], fixed::negate_angle(roll, 32));
  const fixed::cordic_vec2 r2 = rot_.rotate(r1.y, v[0], fixed::negate_angle(pitch, 32));
  return {r2.y, r1.x, r2.x};
}

std::array<std::int64_t, 3> reading_synth::body_field(std::int64_t field, std::uint32_t incl,
                                                      std::uint32_t psi, std::uint32_t pitch,
                                                      std::uint32_t roll) const {
  const fixed::cordic_vec2 hv = rot_.rotate(field, 0, incl);  // (H, V)
  const fixed::cordic_vec2 h = rot_.rotate(hv.x, 0, fixed::negate_angle(psi, 32));
  return level_to_body({h.x, h.y, hv.y}, pitch, roll);
}

std::array<std::int64_t, 3> reading_synth::raw_for(const std::array<std::int64_t, 3>& b,
                                                   int n) const {
  const auto s = static_cast<std::size_t>(n);
  const int f = std::min(spec_.matrix.frac, synth_frac),
            of = std::min(spec_.offset.frac, synth_frac);
  i128 det = det_[s];
  std::array<i128, 9> adj = adj_[s];
  if (det < 0) {
    det = -det;
    for (auto& x : adj) x = -x;
  }
  std::array<std::int64_t, 3> raw{};
  for (std::size_t i = 0; i < 3; ++i) {
    const i128 ab = adj[3 * i] * b[0] + adj[3 * i + 1] * b[1] + adj[3 * i + 2] * b[2];
    // raw = 2^f adj b / (det 2^e) + offset / 2^of, over one common denominator.
    const std::int64_t o = fixed::shift_right(k_.sensor[s].offset[i], spec_.offset.frac - of,
                                              fixed::rounding::half_to_even);
    const i128 num = ab * (i128{1} << (f + of)) + static_cast<i128>(o) * det * (i128{1} << e_);
    const i128 den = det * (i128{1} << (e_ + of));
    const i128 r = round_div(num, den);
    const i128 lim = i128{1} << 40;
    raw[i] = clip(static_cast<std::int64_t>(r < -lim ? -lim : (r > lim ? lim : r)), spec_.mag_bits);
  }
  return raw;
}

std::array<std::int64_t, 3> reading_synth::accel_for(std::uint32_t pitch,
                                                     std::uint32_t roll) const {
  const std::int64_t g = std::int64_t{1} << (spec_.accel_bits - 2);
  const auto gb = level_to_body({0, 0, g}, pitch, roll);
  return {clip(-gb[0], spec_.accel_bits), clip(-gb[1], spec_.accel_bits),
          clip(-gb[2], spec_.accel_bits)};
}

}  // namespace magfx::vectors
