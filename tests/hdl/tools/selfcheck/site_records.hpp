// Directed records for every rounding and overflow site of the spec (mode_sites.hpp): inputs
// whose outputs differ between the spec's mode and the mutant's at that site.
#pragma once

#include <random>
#include <vector>

#include "magfx/fixed/heading_pipeline.hpp"

namespace selfcheck {

namespace mf = magfx::fixed;

// For every site, records that tell the site's mode from its alternative (ties at a rounding
// site, fields near full scale at an overflow site), each with mag_x one LSB either side; at the
// per-axis sites until every axis differs.
void site_records(const mf::heading_pipeline& p, std::mt19937_64& g,
                  std::vector<mf::pipeline_input>& out);

}  // namespace selfcheck
