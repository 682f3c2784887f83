#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>

#include "random_input.hpp"
#include "record_families.hpp"

namespace selfcheck {

std::vector<mf::pipeline_input> octant_inputs(const mf::pipeline_spec& spec,
                                              const mf::pipeline_constants& k, std::mt19937_64& g) {
  std::vector<mf::pipeline_input> out;
  const mf::heading_pipeline p(spec, k);
  const std::uint64_t amask = (std::uint64_t{1} << spec.attitude_bits) - 1U;
  const std::int64_t mhi = (std::int64_t{1} << (spec.mag_bits - 1)) - 1;
  int cases[4] = {0, 0, 0, 0};  // lx == ly, lx == -ly, lx == 0, ly == 0
  for (long t = 0; t < 2000000 && out.size() < 48; ++t) {
    mf::pipeline_input x = random_input(spec, g);
    const std::int64_t swap = uniform(g, 0, 3);
    if (swap == 0) x.mag[0][1] = x.mag[0][0];
    if (swap == 1) x.mag[0][1] = -std::max(x.mag[0][0], -mhi);
    if (swap == 2) x.mag[0][0] = 0;
    if (swap == 3) x.mag[0][1] = 0;
    x.pitch = static_cast<std::uint64_t>(uniform(g, -2, 2)) & amask;
    x.roll = static_cast<std::uint64_t>(uniform(g, -2, 2)) & amask;
    const mf::pipeline_stages s = p.run(x);
    const int c = s.level_x == s.level_y    ? 0
                  : s.level_x == -s.level_y ? 1
                  : s.level_x == 0          ? 2
                  : s.level_y == 0          ? 3
                                            : -1;
    if (c < 0 || cases[c] >= 12) continue;
    ++cases[c];
    out.push_back(x);
  }
  std::fprintf(stderr,
               "directed-octant: %d on the diagonal, %d anti-diagonal, %d lx = 0, %d ly = 0\n",
               cases[0], cases[1], cases[2], cases[3]);
  return out;
}

void zero_level_records(const mf::heading_pipeline& p, std::mt19937_64& g,
                        std::vector<mf::pipeline_input>& out) {
  const mf::pipeline_spec& spec = p.spec();
  const mf::pipeline_constants& k = p.constants();
  int found = 0;
  for (int t = 0; t < 4; ++t) {
    mf::pipeline_input x = random_input(spec, g);
    for (std::size_t i = 0; i < 3; ++i) x.mag[0][i] = k.sensor[0].offset[i] >> spec.offset.frac;
    if (t == 0) x.pitch = x.roll = 0;
    const mf::pipeline_stages st = p.run(x);
    if (st.level_x != 0 || st.level_y != 0) continue;
    out.push_back(x);
    ++found;
  }
  std::fprintf(stderr, "directed: level fields both 0: %d records\n", found);
}

}  // namespace selfcheck
