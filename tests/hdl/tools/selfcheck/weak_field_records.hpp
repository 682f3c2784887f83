// Directed records for the weak-field flag (status bit 4): heading-unit magnitudes at the
// threshold and one below it, and magnitude ties just below it that tell the rounding modes apart.
#pragma once

#include <random>
#include <vector>

#include "magfx/fixed/heading_pipeline.hpp"

namespace selfcheck {

namespace mf = magfx::fixed;

// Status bit 4 at its edge: records whose heading-unit magnitude K_n |(level_x, level_y)| is
// exactly the threshold (bit clear) and one below it (bit set), searched with fields of about
// H_min around the offsets, so that a compare off by one in either direction fails; then the
// magnitude ties at threshold - 1.
void weak_field_edges(const mf::pipeline_spec& spec, const mf::pipeline_constants& k,
                      std::mt19937_64& g, std::vector<mf::pipeline_input>& out);

}  // namespace selfcheck
