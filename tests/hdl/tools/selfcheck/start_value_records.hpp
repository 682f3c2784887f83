// Directed records for the start constants of the sin/cos units (vectors/start_value.hpp): inputs
// whose sin/cos words change when one of a unit's four per-quarter start values moves by one LSB.
#pragma once

#include <random>
#include <vector>

#include "magfx/fixed/heading_pipeline.hpp"

namespace selfcheck {

namespace mf = magfx::fixed;

// For each sin/cos unit, quarter and start value x0 + 1, x0 - 1, inputs whose sin/cos words
// change under it (four for the tilt unit, pitch twice and roll twice; twelve for the deviation
// unit, magnetic headings or twice them in that quarter, as the correction's rounding hides about
// half of such changes), so a one-LSB change of any one of the four start constants of a unit
// shows at an output.
void add_start_value_records(const mf::heading_pipeline& p, std::mt19937_64& g,
                             std::vector<mf::pipeline_input>& out);

}  // namespace selfcheck
