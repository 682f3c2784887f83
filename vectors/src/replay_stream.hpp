// The streamed comparisons of replay (private to vectors/): the folder read once more, chunk by
// chunk, with the fixed model, the extra models and the user's results files compared against it.
#pragma once

#include "magfx/vectors/replay.hpp"
#include "replay_folder.hpp"

namespace magfx::vectors::detail {

/// Runs every comparison `o` asks for on the checked folder `f` (f.ok names the columns that
/// loaded) and adds their outcomes to `rep`.
void compare_streamed(const replay_folder& f, const replay_options& o, replay_report& rep);

}  // namespace magfx::vectors::detail
