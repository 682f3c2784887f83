// Directed records for the heading atan2's octant fold, whose `>` against `>=` compares differ
// only on exact cases: level fields on the axes and diagonals, and both level fields 0.
#pragma once

#include <random>
#include <vector>

#include "magfx/fixed/heading_pipeline.hpp"

namespace selfcheck {

namespace mf = magfx::fixed;

// directed-octant: level fields on the axes and diagonals (the atan2 unit's exact cases),
// searched with pitch and roll near 0 under constants whose x and y rows are equal.
std::vector<mf::pipeline_input> octant_inputs(const mf::pipeline_spec& spec,
                                              const mf::pipeline_constants& k, std::mt19937_64& g);

// Both level fields 0 (x = y = 0 at the heading atan2, where its octant fold's `>` against `>=`
// gives 0 against 90 degrees): every field equal to its offset in whole counts (the directed
// offsets have no fraction bits), so every calibrated axis is 0, under random attitudes.
void zero_level_records(const mf::heading_pipeline& p, std::mt19937_64& g,
                        std::vector<mf::pipeline_input>& out);

}  // namespace selfcheck
