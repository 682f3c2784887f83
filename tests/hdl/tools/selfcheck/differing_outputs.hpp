// Which of the words the HDL testbench compares differ between two runs of the pipeline: the
// measure every directed search keeps a record by.
#pragma once

#include "magfx/fixed/heading_pipeline.hpp"

namespace selfcheck {

namespace mf = magfx::fixed;

// The words the HDL testbench compares that differ, as bits (a trig word that changes but reaches
// no output kills no mutant): calibrated x, y, z (bits 0-2), level x, y (3, 4), magnetic heading,
// correction (modulo 2^heading_bits), heading.
unsigned differing_outputs(const mf::pipeline_spec& spec, const mf::pipeline_stages& a,
                           const mf::pipeline_stages& b);

}  // namespace selfcheck
