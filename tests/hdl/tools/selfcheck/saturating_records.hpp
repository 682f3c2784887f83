// directed-saturate: records near full scale for every overflow site, under constants that
// saturate every axis of the calibrated and level fields.
#pragma once

#include <random>
#include <vector>

#include "magfx/fixed/heading_pipeline.hpp"

namespace selfcheck {

namespace mf = magfx::fixed;

// For each overflow site, inputs near full scale whose outputs change with the site's overflow
// mode, until every axis of it differs (the constants saturate all three).
std::vector<mf::pipeline_input> saturating_inputs(const mf::pipeline_spec& spec,
                                                  const mf::pipeline_constants& k,
                                                  std::mt19937_64& g);

}  // namespace selfcheck
