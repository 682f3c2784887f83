// Directed records for the inverse-gain constant of the cordic_rotation tilt units.
#pragma once

#include <random>
#include <vector>

#include "magfx/fixed/heading_pipeline.hpp"

namespace selfcheck {

namespace mf = magfx::fixed;

// cordic_rotation: the rotation units' gain constant round(2^30 / K_n) one lower (the generated
// Verilog's constant mutant) moves a product by |x| << 2^SH, so it shows only where the product
// sits within |x| of a rounding boundary: inputs whose rotated x (pitch unit: also its y, through
// the roll unit) change under the lower constant. (No records for the other tilt forms.)
void rotation_gain_records(const mf::heading_pipeline& p, std::mt19937_64& g,
                           std::vector<mf::pipeline_input>& out);

}  // namespace selfcheck
