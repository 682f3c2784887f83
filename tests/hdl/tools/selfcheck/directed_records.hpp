// The `directed` set of the self-check vectors (docs/hdl.md, "Directed records"): records aimed at
// every rounding and overflow site and every constant of the generated Verilog.
#pragma once

#include <random>
#include <vector>

#include "magfx/fixed/heading_pipeline.hpp"

namespace selfcheck {

namespace mf = magfx::fixed;

// Pitch and roll at every multiple of 45 degrees and one LSB either side, then the start-value,
// rounding and overflow site, weak-field, zero-level, rotation-gain and heading atan2 x-update
// records, in that order (one generator stream: the order is part of the set).
std::vector<mf::pipeline_input> directed_inputs(const mf::pipeline_spec& spec,
                                                const mf::pipeline_constants& k,
                                                std::mt19937_64& g);

}  // namespace selfcheck
