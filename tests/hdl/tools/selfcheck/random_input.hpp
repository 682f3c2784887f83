// Random raw draws of the self-check vectors: a uniform integer, one record with a random field on
// the first sensor and a random attitude over the full widths of the spec, and that field moved
// near full scale. Every record family draws from the one generator of a run, in a fixed order,
// so that the seed decides every record.
#pragma once

#include <cstdint>
#include <random>

#include "magfx/fixed/heading_pipeline.hpp"

namespace selfcheck {

namespace mf = magfx::fixed;

inline std::int64_t uniform(std::mt19937_64& g, std::int64_t lo, std::int64_t hi) {
  return std::uniform_int_distribution<std::int64_t>(lo, hi)(g);
}

inline mf::pipeline_input random_input(const mf::pipeline_spec& spec, std::mt19937_64& g) {
  const std::int64_t mhi = (std::int64_t{1} << (spec.mag_bits - 1)) - 1;
  const std::int64_t amax = (std::int64_t{1} << spec.attitude_bits) - 1;
  mf::pipeline_input x;
  x.mag[0] = {uniform(g, -mhi - 1, mhi), uniform(g, -mhi - 1, mhi), uniform(g, -mhi - 1, mhi)};
  x.pitch = static_cast<std::uint64_t>(uniform(g, 0, amax));
  x.roll = static_cast<std::uint64_t>(uniform(g, 0, amax));
  return x;
}

// The first sensor's field moved to within 1/8 of full scale, keeping each axis' sign: where the
// overflow sites saturate.
inline void near_full_scale(const mf::pipeline_spec& spec, mf::pipeline_input& x,
                            std::mt19937_64& g) {
  const std::int64_t mhi = (std::int64_t{1} << (spec.mag_bits - 1)) - 1;
  for (auto& m : x.mag[0]) m = (m < 0 ? -1 : 1) * (mhi - uniform(g, 0, mhi / 8));
}

}  // namespace selfcheck
