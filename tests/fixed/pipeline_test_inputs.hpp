// Random pipeline constants and inputs that fit a spec, shared by the run_batch tests
// (unit_heading_pipeline_batch.cpp, unit_simd_paths.cpp). Needs magfx::analysis (quantise).
#pragma once

#include <cmath>
#include <cstdint>
#include <random>

#include "magfx/analysis/quantise.hpp"
#include "magfx/fixed/heading_pipeline.hpp"

namespace magfx::fixed::test {

/// Random constants that fit the spec: offsets up to 0.3 of full scale, a matrix near identity
/// with off-diagonals (the products and sums use all their bits), a deviation model of a few
/// degrees and a declination.
inline pipeline_constants random_constants(const pipeline_spec& spec, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double fs = std::ldexp(1.0, spec.mag_bits - 1);
  analysis::reference_constants rc;
  for (auto& cal : rc.calibration) {
    cal.offset = ref::vec3(0.3 * fs * u(rng), 0.3 * fs * u(rng), 0.3 * fs * u(rng));
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) cal.matrix(i, j) = (i == j ? 1.0 : 0.0) + 0.15 * u(rng);
  }
  rc.deviation = {2 * u(rng), 3 * u(rng), 3 * u(rng), 1.5 * u(rng), 1.5 * u(rng)};
  rc.declination_deg = 20 * u(rng);
  return analysis::quantise(spec, rc);
}

/// Random inputs over the full widths; one in eight components is an extreme of its width
/// (min, max, -1, 0, 1) so the saturating and wrapping corners are exercised.
inline pipeline_input random_input(const pipeline_spec& spec, std::mt19937_64& rng) {
  const auto signed_value = [&](int bits) {
    const std::int64_t lim = std::int64_t{1} << (bits - 1);
    if (rng() % 8U == 0U) {
      const std::int64_t corners[] = {-lim, lim - 1, -1, 0, 1, -lim + 1};
      return corners[rng() % 6U];
    }
    return static_cast<std::int64_t>(rng() % static_cast<std::uint64_t>(2 * lim)) - lim;
  };
  const auto angle = [&](int bits) {
    const std::uint64_t mask = (std::uint64_t{1} << bits) - 1U;
    if (rng() % 8U == 0U) {
      const std::uint64_t corners[] = {0, mask, mask >> 1, (mask >> 1) + 1, mask >> 2, mask >> 3};
      return corners[rng() % 6U];
    }
    return rng() & mask;
  };
  pipeline_input in;
  for (auto& m : in.mag)
    for (auto& v : m) v = signed_value(spec.mag_bits);
  in.pitch = angle(spec.attitude_bits);
  in.roll = angle(spec.attitude_bits);
  for (auto& v : in.accel) v = signed_value(spec.accel_bits);
  if (spec.attitude == attitude_source::angles) in.accel = {};
  if (spec.sensors == 1) in.mag[1] = {};
  return in;
}

}  // namespace magfx::fixed::test
