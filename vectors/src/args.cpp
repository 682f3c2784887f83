// The generate options that the `magfx vectors` arguments stand for (run.hpp); apart from run.cpp
// so that the cross-compiler determinism check builds it without magfx::ref and the rtl-model.
#include "magfx/analysis/spec_json.hpp"
#include "magfx/vectors/reading_synthesis.hpp"
#include "magfx/vectors/run.hpp"

namespace magfx::vectors {

generate_options options_with_defaults(const vectors_args& a) {
  generate_options o;
  o.spec_arg = a.spec;
  o.spec = analysis::load_spec(a.spec);
  o.constants = default_constants(o.spec);
  o.constants_source = "default (docs/vectors.md, Default constants)";
  o.scenario = a.scenario;
  o.count = a.count;
  o.seed = a.seed;
  o.shard_index = a.shard_index;
  o.shard_count = a.shard_count;
  o.exhaustive_bits = a.bits;
  o.out_dir = a.out;
  o.force = a.force;
  o.command_line = a.command_line;
  return o;
}

}  // namespace magfx::vectors
