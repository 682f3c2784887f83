#include <cstdint>

#include "random_input.hpp"
#include "record_families.hpp"

namespace selfcheck {

std::vector<mf::pipeline_input> corner_and_random_inputs(const mf::pipeline_spec& spec, long count,
                                                         std::mt19937_64& g) {
  const int mb = spec.mag_bits, ab = spec.attitude_bits, gb = spec.accel_bits;
  const std::int64_t mlo = -(std::int64_t{1} << (mb - 1)), mhi = (std::int64_t{1} << (mb - 1)) - 1;
  const std::int64_t amax = (std::int64_t{1} << ab) - 1;
  const std::int64_t glo = -(std::int64_t{1} << (gb - 1)), ghi = (std::int64_t{1} << (gb - 1)) - 1;
  const std::int64_t corners[] = {0, 1, -1, mlo, mhi, mhi / 2, mlo / 2};
  std::vector<mf::pipeline_input> out;
  for (long r = 0; r < count; ++r) {
    mf::pipeline_input x;
    if (r < 343) {  // every combination of corner values on the three axes, level
      x.mag[0] = {corners[r % 7], corners[(r / 7) % 7], corners[(r / 49) % 7]};
      x.mag[1] = {corners[(r / 49) % 7], corners[r % 7], corners[(r / 7) % 7]};
      x.accel = {0, 0, glo / 2};  // level, at rest
    } else {
      x.mag[0] = {uniform(g, mlo, mhi), uniform(g, mlo, mhi), uniform(g, mlo, mhi)};
      x.mag[1] = {uniform(g, mlo, mhi), uniform(g, mlo, mhi), uniform(g, mlo, mhi)};
      x.pitch = static_cast<std::uint64_t>(uniform(g, 0, amax));
      x.roll = static_cast<std::uint64_t>(uniform(g, 0, amax));
      x.accel = {uniform(g, glo, ghi), uniform(g, glo, ghi), uniform(g, glo, ghi)};
    }
    out.push_back(x);
  }
  return out;
}

}  // namespace selfcheck
