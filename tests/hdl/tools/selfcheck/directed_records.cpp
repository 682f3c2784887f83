#include <cstdint>

#include "random_input.hpp"
#include "record_families.hpp"

namespace selfcheck {

namespace {

// Pitch, then roll, at every multiple of 45 degrees and one LSB either side (the other fields
// random): the sin/cos units' exact values and their neighbours.
void attitude_grid_records(const mf::pipeline_spec& spec, std::mt19937_64& g,
                           std::vector<mf::pipeline_input>& out) {
  const int ab = spec.attitude_bits;
  const std::uint64_t amask = (std::uint64_t{1} << ab) - 1U, eighth = std::uint64_t{1} << (ab - 3);
  for (std::uint64_t o = 0; o < 8; ++o)
    for (const std::uint64_t d : {amask, std::uint64_t{0}, std::uint64_t{1}}) {
      const std::uint64_t a = (o * eighth + d) & amask;
      mf::pipeline_input x = random_input(spec, g);
      x.pitch = a;
      out.push_back(x);
      x = random_input(spec, g);
      x.roll = a;
      out.push_back(x);
    }
}

}  // namespace

std::vector<mf::pipeline_input> directed_inputs(const mf::pipeline_spec& spec,
                                                const mf::pipeline_constants& k,
                                                std::mt19937_64& g) {
  std::vector<mf::pipeline_input> out;
  attitude_grid_records(spec, g, out);
  const mf::heading_pipeline p(spec, k);
  add_start_value_records(p, g, out);
  site_records(p, g, out);
  weak_field_edges(spec, k, g, out);
  zero_level_records(p, g, out);
  rotation_gain_records(p, g, out);
  atan2_x_update_records(p, g, out);
  return out;
}

}  // namespace selfcheck
