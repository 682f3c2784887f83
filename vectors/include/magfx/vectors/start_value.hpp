// Sensitivity to the sin/cos start value (docs/cordic.md): which records of a set tell the
// implemented start value x0 = shift_right(round(2^30/K_n) << (B-2+G), 30, half_to_even) from
// x0 + 1 and x0 - 1 (the only values another rounding of 2^(B-2+G)/K_n can give). The scenarios
// add directed records until every sin/cos unit of the spec is seen both ways.
#pragma once

#include <cstdint>

#include "magfx/fixed/cordic_rotate.hpp"
#include "magfx/fixed/heading_pipeline.hpp"

namespace magfx::vectors {

/// True if unit.sincos(angle) changes when the start value is x0 + delta.
bool start_value_visible(const fixed::cordic_rotate& unit, std::uint64_t angle, std::int64_t delta);

/// The start-value rules of a pipeline, as bits: tilt sin/cos (eq5_sincos) x0 + 1, x0 - 1, then
/// deviation sin/cos x0 + 1, x0 - 1.
enum start_value_rule : unsigned {
  tilt_plus = 1U,
  tilt_minus = 2U,
  deviation_plus = 4U,
  deviation_minus = 8U,
};

/// The rules the pipeline's spec has (its sin/cos units).
unsigned start_value_rules(const fixed::heading_pipeline& p);

/// The rules one sample exposes: a rule is seen when its unit's words for this sample (sin/cos
/// of pitch or roll; of CK or 2 CK) change under it.
unsigned start_value_rules_seen(const fixed::heading_pipeline& p, const fixed::pipeline_stages& st);

}  // namespace magfx::vectors
