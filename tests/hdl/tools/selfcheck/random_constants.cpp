#include "random_constants.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "random_input.hpp"

namespace selfcheck {

namespace {

// A matrix near the identity, offsets well inside range. (directed, `big`: a gain of 1.5 and
// cross terms 0.3 to 0.45, offsets to 0.9 of half their range in whole counts, so the calibrated
// and level fields saturate for large inputs, and exact ties are reachable: an offset fraction
// fixes the low offset.frac bits of every calibrated sum.)
void draw_sensor_constants(const mf::pipeline_spec& spec, bool big, mf::pipeline_constants& k,
                           std::mt19937_64& g) {
  const std::int64_t one = std::int64_t{1} << spec.matrix.frac;
  const std::int64_t omax = std::int64_t{1} << (spec.offset.width - (big ? 2 : 4));
  for (int n = 0; n < spec.sensors; ++n) {
    auto& sc = k.sensor[static_cast<std::size_t>(n)];
    for (int i = 0; i < 9; ++i) {
      const std::int64_t base = (i % 4 == 0) ? (big ? one + one / 2 : one) : 0;
      const std::int64_t spread = big ? one * 9 / 20 : one / 16;
      std::int64_t d = uniform(g, -spread, spread);
      if (big) d = (d < 0 ? -1 : 1) * (spread * 2 / 3 + std::abs(d) / 3);
      sc.matrix[static_cast<std::size_t>(i)] = base + d;
    }
    for (std::size_t i = 0; i < 3; ++i) {
      std::int64_t& o = sc.offset[i];
      o = uniform(g, -omax, omax);
      if (!big) continue;
      o = (i % 2 == 0 ? -1 : 1) * (omax / 10 * 9 + uniform(g, 0, omax / 20));
      o -= o % (std::int64_t{1} << spec.offset.frac);
    }
  }
}

// directed-saturate: gains near 2, offsets at -0.9 of their range: every axis of the calibrated
// and level fields saturates.
void saturating_sensor_constants(const mf::pipeline_spec& spec, mf::pipeline_constants& k) {
  const std::int64_t one = std::int64_t{1} << spec.matrix.frac;
  auto& sc = k.sensor[0];
  for (std::size_t i = 0; i < 9; ++i) sc.matrix[i] = i % 4 == 0 ? one * 15 / 8 : one * 3 / 8;
  const std::int64_t o = std::int64_t{1} << (spec.offset.width - 2);
  for (auto& v : sc.offset) v = -(o / 10 * 9) & ~((std::int64_t{1} << spec.offset.frac) - 1);
}

// directed-octant: row y = row x with x and y swapped, same offset, so that the level fields meet
// the axes and diagonals.
void octant_sensor_constants(mf::pipeline_constants& k) {
  auto& sc = k.sensor[0];
  for (std::size_t i = 0; i < 3; ++i) sc.matrix[3 + i] = sc.matrix[i];
  sc.matrix[3] = 0;
  sc.matrix[4] = sc.matrix[0];
  sc.matrix[1] = 0;
  sc.offset[1] = sc.offset[0];
}

}  // namespace

mf::pipeline_constants random_constants(const mf::pipeline_spec& spec, const std::string& mode,
                                        std::mt19937_64& g) {
  mf::pipeline_constants k;
  const bool big = mode == "directed";
  draw_sensor_constants(spec, big, k, g);
  if (mode == "directed-saturate") saturating_sensor_constants(spec, k);
  if (mode == "directed-octant") octant_sensor_constants(k);
  // (directed: deviation coefficients to half their range, so that one LSB of a deviation sin/cos
  // word moves the correction by about half an LSB and the start-value records reach the output)
  const std::int64_t dmax = std::int64_t{1} << (spec.deviation_coef.width - (big ? 2 : 5));
  for (auto& d : k.deviation) {
    d = uniform(g, -dmax, dmax);
    // (directed: low bits clear, so the correction sum has fewer random low bits and exact ties
    // at the deviation rounding are within reach of the search)
    if (big) d -= d % (std::int64_t{1} << (spec.deviation_coef.width / 2));
  }
  k.declination = uniform(g, -dmax, dmax);
  return k;
}

}  // namespace selfcheck
