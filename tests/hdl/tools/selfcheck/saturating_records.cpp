#include <cstdio>

#include "differing_outputs.hpp"
#include "mode_sites.hpp"
#include "random_input.hpp"
#include "record_families.hpp"

namespace selfcheck {

std::vector<mf::pipeline_input> saturating_inputs(const mf::pipeline_spec& spec,
                                                  const mf::pipeline_constants& k,
                                                  std::mt19937_64& g) {
  std::vector<mf::pipeline_input> out;
  const mf::heading_pipeline p(spec, k);
  for (const site& st : rounding_and_overflow_sites(spec)) {
    if (!st.is_overflow()) continue;
    const mf::heading_pipeline alt(st.changed, k);
    unsigned covered = 0;
    int found = 0;
    for (long t = 0; t < 200000 && found < 12; ++t) {
      mf::pipeline_input x = random_input(spec, g);
      near_full_scale(spec, x, g);
      const unsigned diff = differing_outputs(spec, p.run(x), alt.run(x));
      if (diff == 0 || (found >= 3 && (diff & ~covered) == 0)) continue;
      covered |= diff;
      ++found;
      out.push_back(x);
    }
    std::fprintf(stderr, "directed-saturate: %s: %d records (outputs differing: 0x%02x)\n", st.name,
                 found, covered);
  }
  return out;
}

}  // namespace selfcheck
