// The default (not directed) records of the self-check vectors: every combination of corner
// values on the three axes, level, then random raw inputs over the full widths.
#pragma once

#include <random>
#include <vector>

#include "magfx/fixed/heading_pipeline.hpp"

namespace selfcheck {

namespace mf = magfx::fixed;

// `count` records: the first 343 every combination of 0, +-1, the extremes and the halves on the
// three axes (both sensors of a dual spec, at rest and level with an accelerometer), the rest
// random fields, attitudes and accelerometer counts.
std::vector<mf::pipeline_input> corner_and_random_inputs(const mf::pipeline_spec& spec, long count,
                                                         std::mt19937_64& g);

}  // namespace selfcheck
