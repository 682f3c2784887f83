#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <numbers>

#include "magfx/fixed/cordic_atan2.hpp"
#include "magfx/fixed/elaborated_spec.hpp"
#include "random_input.hpp"
#include "record_families.hpp"

namespace selfcheck {

namespace {

// Magnitude ties below the weak-field threshold: the heading unit's x register exactly half an
// LSB above thr - 1 (its G guard bits 10...0), where half_to_even and half_away_from_zero give
// thr - 1 and thr when thr - 1 is even, so the weak-field bit tells the modes apart. A field
// count moves the level fields by hundreds of their LSB, so random fields hit one x value
// rarely: the search aims instead. With the level fields' linear response J to the field counts
// at a small attitude, it takes a random direction and z count, solves for the x and y counts
// that put the level pair on the circle of that magnitude, and keeps exact ties (the magnitude
// without gain compensation only: x >> G is the rounding).
void magnitude_tie_records(const mf::heading_pipeline& p, const mf::cordic_atan2& unit,
                           std::int64_t thr, std::mt19937_64& g,
                           std::vector<mf::pipeline_input>& out) {
  const mf::pipeline_spec& spec = p.spec();
  const int gb = unit.config().xy_guard_bits;
  if (unit.config().compensate_gain || gb < 1) return;
  const std::int64_t tie = ((thr - 1) << gb) + (std::int64_t{1} << (gb - 1));
  const std::int64_t mhi = (std::int64_t{1} << (spec.mag_bits - 1)) - 1;
  const std::uint64_t amask = (std::uint64_t{1} << spec.attitude_bits) - 1U;
  const auto& off = p.constants().sensor[0].offset;
  mf::pipeline_input base{};
  for (std::size_t i = 0; i < 3; ++i) base.mag[0][i] = off[i] >> spec.offset.frac;
  auto level = [&](const mf::pipeline_input& x) {
    const mf::pipeline_stages st = p.run(x);
    return std::array<double, 2>{static_cast<double>(st.level_x), static_cast<double>(st.level_y)};
  };
  const std::array<double, 2> l0 = level(base);
  const std::int64_t step = std::max<std::int64_t>(1, mhi / 64);
  std::array<std::array<double, 2>, 3> jac{};  // level per count, per axis
  for (std::size_t i = 0; i < 3; ++i) {
    mf::pipeline_input x = base;
    x.mag[0][i] = std::clamp<std::int64_t>(x.mag[0][i] + step, -mhi - 1, mhi);
    const std::array<double, 2> l = level(x);
    const auto d = static_cast<double>(x.mag[0][i] - base.mag[0][i]);
    if (d != 0) jac[i] = {(l[0] - l0[0]) / d, (l[1] - l0[1]) / d};
  }
  const double det = jac[0][0] * jac[1][1] - jac[1][0] * jac[0][1];
  if (det == 0) return;
  // The vectoring gain K_n = prod sqrt(1 + 2^-2i) (the magnitude is not compensated).
  double gain = 1;
  for (int i = 0; i < unit.config().iterations; ++i) gain *= std::sqrt(1 + std::ldexp(1.0, -2 * i));
  const double radius = (static_cast<double>(thr) - 0.5) / gain;
  std::uniform_real_distribution<double> turn(0, 2 * std::numbers::pi);
  const std::int64_t tilt = std::int64_t{1} << std::max(0, spec.attitude_bits - 9);  // 0.7 deg
  int found = 0;
  for (long t = 0; t < 3000000 && found < 4; ++t) {
    const double th = turn(g);
    mf::pipeline_input x = base;
    x.mag[0][2] =
        std::clamp<std::int64_t>(base.mag[0][2] + uniform(g, -mhi / 8, mhi / 8), -mhi - 1, mhi);
    x.pitch = static_cast<std::uint64_t>(uniform(g, -tilt, tilt)) & amask;
    x.roll = static_cast<std::uint64_t>(uniform(g, -tilt, tilt)) & amask;
    const auto dz = static_cast<double>(x.mag[0][2] - base.mag[0][2]);
    const double rx = radius * std::cos(th) - l0[0] - jac[2][0] * dz;
    const double ry = radius * std::sin(th) - l0[1] - jac[2][1] * dz;
    const double a = (rx * jac[1][1] - ry * jac[1][0]) / det;
    const double b = (ry * jac[0][0] - rx * jac[0][1]) / det;
    x.mag[0][0] = base.mag[0][0] + std::llround(a);
    x.mag[0][1] = base.mag[0][1] + std::llround(b);
    if (x.mag[0][0] < -mhi - 1 || x.mag[0][0] > mhi || x.mag[0][1] < -mhi - 1 || x.mag[0][1] > mhi)
      continue;
    const mf::pipeline_stages st = p.run(x);
    mf::cordic_atan2_state s = unit.pre_rotate(st.level_y, st.level_x);
    for (int i = 0; i < unit.config().iterations; ++i) s = unit.iterate(s, i);
    if (s.x != tie) continue;
    out.push_back(x);
    ++found;
  }
  std::fprintf(stderr, "directed: magnitude tie at threshold - 1 (%s): %d records\n",
               (thr - 1) % 2 == 0 ? "even: the modes differ" : "odd", found);
}

}  // namespace

void weak_field_edges(const mf::pipeline_spec& spec, const mf::pipeline_constants& k,
                      std::mt19937_64& g, std::vector<mf::pipeline_input>& out) {
  const mf::elaborated_spec e(spec);
  const mf::heading_pipeline p(spec, k);
  const mf::cordic_atan2 heading_unit(e.heading_atan2);
  const std::int64_t thr = e.status.min_horizontal_magnitude;
  const auto reach = static_cast<std::int64_t>(4.0 * spec.status.min_horizontal) + 2;
  int found[2] = {0, 0};  // magnitude == thr - 1, == thr
  const std::int64_t mhi = (std::int64_t{1} << (spec.mag_bits - 1)) - 1;
  for (long t = 0; t < 2000000 && found[0] + found[1] < 8; ++t) {
    mf::pipeline_input x = random_input(spec, g);
    for (std::size_t i = 0; i < 3; ++i)  // (clamped: an offset near full scale plus the reach
                                         // can leave the sensor's range)
      x.mag[0][i] = std::clamp<std::int64_t>(
          (k.sensor[0].offset[i] >> spec.offset.frac) + uniform(g, -reach, reach), -mhi - 1, mhi);
    const mf::pipeline_stages st = p.run(x);
    const std::int64_t m = heading_unit(st.level_y, st.level_x).magnitude;
    const int c = m == thr - 1 ? 0 : m == thr ? 1 : -1;
    if (c < 0 || found[c] >= 4) continue;
    ++found[c];
    out.push_back(x);
  }
  std::fprintf(stderr, "directed: weak field edge: %d records at threshold - 1, %d at threshold\n",
               found[0], found[1]);
  magnitude_tie_records(p, heading_unit, thr, g, out);
}

}  // namespace selfcheck
