// Reading and writing pipeline specs as JSON, with errors that name the file, key and value.
//
//   auto spec = magfx::analysis::load_spec("default-16");   // a shipped spec, or a file path
//   std::string text = magfx::analysis::spec_to_json(spec);  // canonical form, for manifests
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "magfx/fixed/pipeline_spec.hpp"

namespace magfx::analysis {

/// Parses a spec from JSON text; `origin` (a file name) prefixes every error message.
/// Unknown keys, missing keys, wrong types and values out of range throw fixed::spec_error
/// "origin: key.path: problem"; the result is validated.
fixed::pipeline_spec parse_spec(std::string_view json_text, const std::string& origin = "spec");

/// Loads a spec from a file path, or by name from the shipped specs (e.g. "default-16"; a
/// relative name like "modes/m0" is specs/modes/m0.json, the mode-matrix family of docs/hdl.md).
fixed::pipeline_spec load_spec(const std::string& name_or_path);

/// The names of the shipped specs, sorted.
std::vector<std::string> shipped_spec_names();

/// Canonical JSON of a spec (every key, fixed order); parse_spec(spec_to_json(s)) == s.
std::string spec_to_json(const fixed::pipeline_spec& spec);

}  // namespace magfx::analysis
