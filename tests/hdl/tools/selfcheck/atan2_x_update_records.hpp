// Directed records for the x update of each micro-rotation of the heading atan2, the target of
// the generated Verilog's operator and shift mutants there.
#pragma once

#include <random>
#include <vector>

#include "magfx/fixed/heading_pipeline.hpp"

namespace selfcheck {

namespace mf = magfx::fixed;

// Inputs for every mutated x update of the heading unit (up to 2 each), from random fields, small
// fields and fields near the offsets (magnitudes near the weak-field threshold).
void atan2_x_update_records(const mf::heading_pipeline& p, std::mt19937_64& g,
                            std::vector<mf::pipeline_input>& out);

}  // namespace selfcheck
