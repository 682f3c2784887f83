// Pipeline constants for directed status tests: offsets 0, MR = scale * I, no deviation or
// declination, so a raw sample reaches the level stage as `scale` times itself (1.5 makes 30000
// counts saturate level).
#pragma once

#include <cmath>
#include <cstddef>

#include "magfx/fixed/heading_pipeline.hpp"

namespace magfx::test_support {

inline fixed::pipeline_constants scaled_identity(const fixed::pipeline_spec& s, double scale) {
  fixed::pipeline_constants k;
  for (auto& sc : k.sensor)
    for (std::size_t i = 0; i < 3; ++i)
      sc.matrix[4 * i] = std::llround(std::ldexp(scale, s.matrix.frac));
  return k;
}

}  // namespace magfx::test_support
