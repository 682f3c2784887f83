#include "differing_outputs.hpp"

#include <cstddef>
#include <cstdint>

namespace selfcheck {

unsigned differing_outputs(const mf::pipeline_spec& spec, const mf::pipeline_stages& a,
                           const mf::pipeline_stages& b) {
  const std::uint64_t hmask = (std::uint64_t{1} << spec.heading_bits) - 1U;
  unsigned m = 0;
  for (std::size_t i = 0; i < 3; ++i)
    if (a.calibrated[i] != b.calibrated[i]) m |= 1U << i;
  if (a.level_x != b.level_x) m |= 8U;
  if (a.level_y != b.level_y) m |= 16U;
  if (a.magnetic_heading != b.magnetic_heading) m |= 32U;
  if (((static_cast<std::uint64_t>(a.correction) ^ static_cast<std::uint64_t>(b.correction)) &
       hmask) != 0)
    m |= 64U;
  if (a.heading != b.heading) m |= 128U;
  return m;
}

}  // namespace selfcheck
