#include <cstdint>
#include <cstdio>

#include "magfx/fixed/cordic_rotate.hpp"
#include "random_input.hpp"
#include "record_families.hpp"

namespace selfcheck {

void rotation_gain_records(const mf::heading_pipeline& p, std::mt19937_64& g,
                           std::vector<mf::pipeline_input>& out) {
  const mf::pipeline_spec& spec = p.spec();
  if (spec.tilt != mf::tilt_form::cordic_rotation) return;
  const mf::cordic_rotate& pitch_unit = *p.tilt_pitch_unit();
  const mf::cordic_rotate& roll_unit = *p.tilt_roll_unit();
  auto lowered = [](const mf::cordic_rotate& u, std::int64_t x, std::int64_t y, std::uint64_t a) {
    mf::cordic_rotate_state s = u.start_rotate(x, y, a);
    for (int i = 0; i < u.config().iterations; ++i) s = u.iterate(s, i);
    const int shift = u.config().xy_guard_bits + mf::inverse_gain_bits;
    const std::int64_t ig = u.inverse_gain_q30() - 1;
    const mf::rounding r = u.config().final_rounding;
    return mf::cordic_vec2{mf::shift_right(s.x * ig, shift, r),
                           mf::shift_right(s.y * ig, shift, r)};
  };
  int found[2] = {0, 0};  // pitch unit, roll unit
  for (long t = 0; t < 400000 && found[0] + found[1] < 12; ++t) {
    const mf::pipeline_input x = random_input(spec, g);
    const mf::pipeline_stages st = p.run(x);
    const auto& c = st.calibrated;
    const std::uint64_t negp = mf::negate_angle(x.pitch, spec.attitude_bits);
    const mf::cordic_vec2 r1 = pitch_unit.rotate(c[0], c[2], negp);
    const mf::cordic_vec2 m1 = lowered(pitch_unit, c[0], c[2], negp);
    const bool pitch_shows = m1.x != r1.x || roll_unit.rotate(c[1], m1.y, x.roll).x !=
                                                 roll_unit.rotate(c[1], r1.y, x.roll).x;
    const bool roll_shows = lowered(roll_unit, c[1], r1.y, x.roll).x != st.rolled_y;
    const int u = pitch_shows && found[0] < 6 ? 0 : roll_shows && found[1] < 6 ? 1 : -1;
    if (u < 0) continue;
    ++found[u];
    out.push_back(x);
  }
  std::fprintf(stderr, "directed: rotation gain constant - 1: %d records (pitch), %d (roll)\n",
               found[0], found[1]);
}

}  // namespace selfcheck
