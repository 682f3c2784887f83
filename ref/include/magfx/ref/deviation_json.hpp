// Deviation model files (JSON, Boost.JSON): {"A": .., "B": .., "C": .., "D": .., "E": ..} in
// degrees (eq. 4, Delta = A + B sin CK + C cos CK + D sin 2CK + E cos 2CK); other keys are ignored.
#pragma once

#include <string>

#include "magfx/ref/deviation.hpp"

namespace magfx::ref {

/// Pretty-printed JSON object with keys A..E, ending in a newline.
std::string deviation_to_json(const deviation_model& model);
/// Parses and validates (all five keys present, finite numbers). Throws std::runtime_error
/// "<name>: key 'C': <problem>" or "<name>: <JSON syntax error>".
deviation_model parse_deviation_json(const std::string& text, const std::string& name);
/// Reads a file; throws std::runtime_error naming the path if it cannot be read.
deviation_model read_deviation_json(const std::string& path);

}  // namespace magfx::ref
