// The constants of a self-check vector folder (offsets, matrix, deviation coefficients and
// declination), drawn for the record family: near the identity and well inside range for the
// random records, large enough to saturate and to reach exact ties for the directed ones.
#pragma once

#include <random>
#include <string>

#include "magfx/fixed/heading_pipeline.hpp"

namespace selfcheck {

namespace mf = magfx::fixed;

// mode: "" (random records), directed, directed-octant or directed-saturate.
mf::pipeline_constants random_constants(const mf::pipeline_spec& spec, const std::string& mode,
                                        std::mt19937_64& g);

}  // namespace selfcheck
