// The spec-level rounding and overflow sites of the pipeline, each as a copy of the spec with
// that site's mode changed the way the generated Verilog's mode mutants change it.
#pragma once

#include <string_view>
#include <vector>

#include "magfx/fixed/heading_pipeline.hpp"

namespace selfcheck {

namespace mf = magfx::fixed;

// A spec-level site: a copy of the spec with that site's mode changed.
struct site {
  const char* name;
  mf::pipeline_spec changed;

  [[nodiscard]] bool is_overflow() const { return std::string_view(name).ends_with("overflow"); }
};

// Every rounding site of the spec (its mode against one differing on ties only) and every
// overflow site (saturate against wrap); the names end in "rounding" or "overflow".
std::vector<site> rounding_and_overflow_sites(const mf::pipeline_spec& s);

}  // namespace selfcheck
