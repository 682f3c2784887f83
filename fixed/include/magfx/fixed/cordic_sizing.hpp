// CORDIC vectoring sizing: the documented error budget of cordic_atan2 and the helper that picks
// iterations and guard bits from input width, output width and accuracy targets (docs/cordic.md).
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>
#include <span>
#include <stdexcept>
#include <string>

#include "magfx/fixed/rounding.hpp"

namespace magfx::fixed {

/// Worst-case error of the final rounding, in output LSB: 1/2 for round-to-nearest modes, 1 for
/// the truncations.
constexpr double final_rounding_error_lsb(rounding mode) noexcept {
  return (mode == rounding::trunc_to_neg_inf || mode == rounding::trunc_to_zero) ? 1.0 : 0.5;
}

/// The error budget of cordic_atan2 (docs/cordic.md, "Error budget"), in output LSB, for an input
/// vector of length `magnitude` (input units, > 0):
///   e <= e_round + e_resid + e_table + e_path, with LSB = 2 pi / 2^W radians and
///   e_resid = 2^-(n-1) / LSB       residual angle after n micro-rotations (< sum_{i>=n} atan 2^-i)
///   e_table = n 2^-(Ga+1)          each table entry rounded to nearest at 2^-(W+Ga) turn
///   e_path  = 2 n / (|v| 2^G LSB)  floor shifts: < 1 unit per step per coordinate, grown by
///                                 <= K_n / K_(i+1); once in the final vector, once in decisions.
/// Axis and diagonal inputs are exact (0 error).
inline double cordic_atan2_error_bound_lsb(int angle_bits, int iterations, int xy_guard_bits,
                                           int angle_guard_bits, rounding final, double magnitude) {
  const double lsb_rad = 2.0 * std::numbers::pi / std::ldexp(1.0, angle_bits);
  const double n = iterations;
  const double resid = std::ldexp(1.0, -(iterations - 1)) / lsb_rad;
  const double table = n * std::ldexp(1.0, -(angle_guard_bits + 1));
  const double path = 2.0 * n / (magnitude * std::ldexp(1.0, xy_guard_bits) * lsb_rad);
  return final_rounding_error_lsb(final) + resid + table + path;
}

/// Signed width of a CORDIC unit's x/y registers for operands of `operand_bits` (rotation:
/// vector_bits, vectoring: input_bits) and G guard bits: |v| <= sqrt2 2^(B-1) grows by the gain
/// K_n < 1.65 (and the pre-rotation negates -2^(B-1)), so below 2^(B+1): B + 2 + G.
constexpr int cordic_register_bits(int operand_bits, int guard_bits) noexcept {
  return operand_bits + 2 + guard_bits;
}

/// Signed width of a CORDIC unit's angle register (z): W + Ga bits per turn and a sign bit (the
/// rotation's remaining angle and the vectoring's sum both stay within half a turn).
constexpr int cordic_angle_register_bits(int angle_bits, int angle_guard_bits) noexcept {
  return angle_bits + angle_guard_bits + 1;
}

/// Binary-angle widths a CORDIC unit takes (atan2 and rotation, and their sizing): the one range
/// every message states.
inline constexpr int cordic_min_angle_bits = 3;
inline constexpr int cordic_max_angle_bits = 40;

/// One accuracy requirement: max error <= max_error_lsb for every input of length >= 2^min_log2.
struct cordic_accuracy_target {
  double max_error_lsb;    ///< allowed max error, output LSB (must exceed the final rounding's)
  int min_magnitude_log2;  ///< applies to |(x, y)| >= 2^min_magnitude_log2 (input units)
};

/// Iterations and guard bits chosen by size_cordic_atan2.
struct cordic_sizing {
  int iterations;        ///< micro-rotations i = 0 .. iterations-1
  int xy_guard_bits;     ///< extra fraction bits of the x/y datapath
  int angle_guard_bits;  ///< extra fraction bits of the angle accumulator
};

/// Smallest sizing meeting every target under the budget above, with the margin
/// d = target - e_round split 40 % residual, 10 % table, 50 % datapath:
///   n  = 1 + ceil(log2(1 / (0.4 d LSB)))
///   Ga = ceil(log2(n / (2 * 0.1 d)))
///   G  = max(0, ceil(log2(2 n / (0.5 d 2^m LSB))))
/// taking the maximum of each over the targets.
inline cordic_sizing size_cordic_atan2(int angle_bits,
                                       std::span<const cordic_accuracy_target> targets,
                                       rounding final) {
  if (angle_bits < cordic_min_angle_bits || angle_bits > cordic_max_angle_bits)
    throw std::invalid_argument("size_cordic_atan2: angle_bits = " + std::to_string(angle_bits) +
                                " outside " + std::to_string(cordic_min_angle_bits) + ".." +
                                std::to_string(cordic_max_angle_bits));
  const double lsb_rad = 2.0 * std::numbers::pi / std::ldexp(1.0, angle_bits);
  cordic_sizing s{1, 0, 0};
  for (const auto& t : targets) {
    const double d = t.max_error_lsb - final_rounding_error_lsb(final);
    if (!(d > 0.0))
      throw std::invalid_argument("size_cordic_atan2: target " + std::to_string(t.max_error_lsb) +
                                  " LSB is not above the final rounding error");
    const int n = 1 + static_cast<int>(std::ceil(std::log2(1.0 / (0.4 * d * lsb_rad))));
    const int ga = static_cast<int>(std::ceil(std::log2(n / (2.0 * 0.1 * d))));
    const int g = static_cast<int>(std::ceil(
        std::log2(2.0 * n / (0.5 * d * std::ldexp(1.0, t.min_magnitude_log2) * lsb_rad))));
    s.iterations = std::max(s.iterations, n);
    s.angle_guard_bits = std::max(s.angle_guard_bits, ga);
    s.xy_guard_bits = std::max(s.xy_guard_bits, std::max(g, 0));
  }
  // n from the largest target may exceed what a smaller-margin target assumed for Ga and G;
  // recompute those with the final n (both grow with n) so the budget holds for every target.
  for (const auto& t : targets) {
    const double d = t.max_error_lsb - final_rounding_error_lsb(final);
    const double n = s.iterations;
    const double resid = std::ldexp(1.0, -(s.iterations - 1)) / lsb_rad;
    const double rest = d - resid;  // what the table and datapath may use
    const int ga = static_cast<int>(std::ceil(std::log2(n / (2.0 * 0.2 * rest))));
    const int g = static_cast<int>(std::ceil(
        std::log2(2.0 * n / (0.8 * rest * std::ldexp(1.0, t.min_magnitude_log2) * lsb_rad))));
    s.angle_guard_bits = std::max(s.angle_guard_bits, ga);
    s.xy_guard_bits = std::max(s.xy_guard_bits, std::max(g, 0));
  }
  return s;
}

/// The default targets for `input_bits`-bit inputs (the 16-bit requirement generalised):
/// <= 0.6 LSB for |v| >= 2^(N-2) and <= 0.95 LSB (faithful) for |v| >= 2^(N-6).
inline cordic_sizing default_cordic_atan2_sizing(int input_bits, int angle_bits) {
  const cordic_accuracy_target targets[] = {{0.6, input_bits - 2},
                                            {0.95, std::max(input_bits - 6, 0)}};
  return size_cordic_atan2(angle_bits, targets, rounding::half_to_even);
}

}  // namespace magfx::fixed
