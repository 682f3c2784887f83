// Internal to magfx::rtl_model: the calibration and deviation coefficients as both models (the
// pipelined and the serial one) hold and count them.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "magfx/fixed/heading_pipeline.hpp"

namespace magfx::rtl_model::detail {

/// The calibration matrix as multiplier operands: row j, operand k = 3 * sensor + column (up to
/// two sensors, so six operands a row).
inline std::array<std::array<std::int64_t, 6>, 3> matrix_operands(
    const fixed::pipeline_spec& spec, const fixed::pipeline_constants& constants) {
  std::array<std::array<std::int64_t, 6>, 3> coef{};
  const int n3 = 3 * spec.sensors;
  for (std::size_t j = 0; j < 3; ++j)
    for (int k = 0; k < n3; ++k)
      coef[j][static_cast<std::size_t>(k)] = constants.sensor[static_cast<std::size_t>(k / 3)]
                                                 .matrix[3 * j + static_cast<std::size_t>(k % 3)];
  return coef;
}

/// Bits of the coefficient registers: offsets and matrix of every sensor, and the deviation
/// coefficients when the spec has them.
inline long coefficient_bits(const fixed::pipeline_spec& s) noexcept {
  return static_cast<long>(s.sensors) * (3L * s.offset.width + 9L * s.matrix.width) +
         (s.deviation ? 6L * s.deviation_coef.width : 0L);
}

}  // namespace magfx::rtl_model::detail
