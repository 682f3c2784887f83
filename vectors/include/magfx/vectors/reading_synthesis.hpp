// Integer-only synthesis of sensor readings for the vector scenarios: a counter-based random
// generator, the documented default constants, and raw readings for a given field and attitude
// computed with exact integer CORDIC rotations and an exact integer inverse of the calibration.
// Nothing here uses floating point, so the vector bits cannot depend on the compiler.
#pragma once

#include <array>
#include <cstdint>

#include "magfx/fixed/cordic_rotate.hpp"
#include "magfx/fixed/heading_pipeline.hpp"
#include "magfx/fixed/int128.hpp"
#include "magfx/ref/splitmix64.hpp"

namespace magfx::vectors {

/// splitmix64 (Steele, Lea, Flood 2014): the n-th output of a stream is a pure function of
/// (seed, n), so record k of a set can be generated without generating records 0..k-1.
class counter_rng {
 public:
  /// The stream of record `record` of a set with seed `seed`.
  counter_rng(std::uint64_t seed, std::uint64_t record) noexcept
      : state_(mix(seed ^ mix(record + 0x632BE59BD9B4E019ULL))) {}
  /// Next 64 random bits.
  std::uint64_t next() noexcept { return mix(state_ += ref::splitmix64_gamma); }
  /// Uniform integer in [lo, hi] (multiply-shift: bias below 2^-64 * (hi - lo + 1)).
  std::int64_t uniform(std::int64_t lo, std::int64_t hi) noexcept {
    const auto range = static_cast<std::uint64_t>(hi) - static_cast<std::uint64_t>(lo) + 1U;
    const auto r = static_cast<std::uint64_t>((static_cast<fixed::u128>(next()) * range) >> 64);
    return static_cast<std::int64_t>(static_cast<std::uint64_t>(lo) + r);
  }
  static constexpr std::uint64_t mix(std::uint64_t z) noexcept { return ref::splitmix64_mix(z); }

 private:
  std::uint64_t state_;
};

/// The documented default constants (docs/vectors.md, "Default constants") in `spec`'s formats:
/// offset (0.047, -0.027, 0.020) x 2^(mag_bits-1) counts, a symmetric soft-iron matrix
/// [[1.021, 0.014, -0.009], [0.014, 0.987, 0.011], [-0.009, 0.011, 0.994]], deviation
/// A..E = (0.8, -1.3, 0.6, 0.25, -0.35) degrees and declination 3.5 degrees east; sensor 2 of a
/// dual spec has the offset negated. Quantised with each format's rounding by exact
/// double-to-integer conversion (fixed::from_double), so the result is the same everywhere.
fixed::pipeline_constants default_constants(const fixed::pipeline_spec& spec);

/// Exact integer conversion of degrees (a rational num / den) to a binary angle of `bits` bits,
/// rounded half up and wrapped.
std::uint64_t degrees_to_angle(std::int64_t num, std::int64_t den, int bits);

/// Raw readings for one true body-frame situation, synthesised in integers.
class reading_synth {
 public:
  /// Throws std::invalid_argument if the spec's widths are outside what the synthesis supports
  /// (mag_bits <= 25, accel_bits <= 25) or the calibration matrix is singular.
  reading_synth(const fixed::pipeline_spec& spec, const fixed::pipeline_constants& constants);

  /// Fraction bits of the field values passed in (2^-frac counts).
  [[nodiscard]] int field_frac() const noexcept { return e_; }
  /// 1 count in field units.
  [[nodiscard]] std::int64_t count() const noexcept { return std::int64_t{1} << e_; }

  /// Body-frame field of a vehicle at heading psi, pitch, roll (32-bit binary angles) in a field
  /// of strength `field` (2^-frac counts) and inclination `incl` (32-bit signed binary angle,
  /// positive down): b = (Rx(roll) Ry(pitch))^T (F cos i cos psi, -F cos i sin psi, F sin i).
  [[nodiscard]] std::array<std::int64_t, 3> body_field(std::int64_t field, std::uint32_t incl,
                                                       std::uint32_t psi, std::uint32_t pitch,
                                                       std::uint32_t roll) const;
  /// Rotates a level-frame vector into body axes: (Rx(roll) Ry(pitch))^T v.
  [[nodiscard]] std::array<std::int64_t, 3> level_to_body(std::array<std::int64_t, 3> v,
                                                          std::uint32_t pitch,
                                                          std::uint32_t roll) const;
  /// Raw counts of sensor n reading calibrated body field b (2^-frac counts):
  /// round(MR^-1 b + MR0) computed exactly in integers with MR and MR0 rounded to at most 20
  /// fraction bits, clipped to the signed mag_bits range like an ADC.
  [[nodiscard]] std::array<std::int64_t, 3> raw_for(const std::array<std::int64_t, 3>& b,
                                                    int n) const;
  /// Accelerometer counts at rest for pitch and roll: -g_b with 1 g = 2^(accel_bits-2) counts.
  [[nodiscard]] std::array<std::int64_t, 3> accel_for(std::uint32_t pitch,
                                                      std::uint32_t roll) const;

 private:
  fixed::pipeline_spec spec_;
  fixed::pipeline_constants k_;
  int e_ = 8;
  fixed::cordic_rotate rot_;
  std::array<std::array<fixed::i128, 9>, 2> adj_{};  // adjugate of each sensor's matrix (raw)
  std::array<fixed::i128, 2> det_{};                 // its determinant (raw, frac 3 * matrix.frac)
};

}  // namespace magfx::vectors
