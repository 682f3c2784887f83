// The rtl-model architectures in vector sets: expected output cycles for generation, and the
// models as replay checks. Empty when magfx was built without rtl-model/.
#pragma once

#include <vector>

#include "magfx/vectors/generate.hpp"
#include "magfx/vectors/replay.hpp"

namespace magfx::vectors {

/// One cycle stream per architecture (pipelined, serial). Each run also checks that the model's
/// outputs equal fixed/'s for every record (std::logic_error naming the record otherwise).
std::vector<cycle_source> rtl_cycle_sources(const fixed::pipeline_spec& spec,
                                            const fixed::pipeline_constants& constants);

/// The architectures as replay models: every pipeline output column and cycle_<arch>.
std::vector<replay_model> rtl_replay_models();

}  // namespace magfx::vectors
