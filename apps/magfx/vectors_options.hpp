// The `magfx vectors` command line parsed into vectors::vectors_args (shared by the command, the
// golden tests and the cross-compiler determinism check, so all three record the same line).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "magfx/vectors/run.hpp"

namespace magfx::app {

/// Parses `args` (without the program and subcommand names). Prints the help and returns nullopt
/// for -h/--help. Throws std::invalid_argument with the option's name for a malformed value
/// (e.g. "--shard 3/2: need 0 <= i < n").
std::optional<vectors::vectors_args> parse_vectors_args(const std::vector<std::string>& args);

}  // namespace magfx::app
