// Which samples tell the sin/cos start value from its neighbours (start_value.hpp).
#include "magfx/vectors/start_value.hpp"

#include "magfx/fixed/binary_angle.hpp"

namespace magfx::vectors {

bool start_value_visible(const fixed::cordic_rotate& unit, std::uint64_t angle,
                         std::int64_t delta) {
  // start_sincos(0) is the start vector itself: angle 0 needs no quarter-turn pre-rotation.
  const std::int64_t x0 = unit.start_sincos(0).x;
  fixed::cordic_rotate_state s = unit.pre_rotate(x0 + delta, 0, angle);
  for (int i = 0; i < unit.config().iterations; ++i) s = unit.iterate(s, i);
  return !(unit.finish_sincos(s) == unit.sincos(angle));
}

unsigned start_value_rules(const fixed::heading_pipeline& p) {
  unsigned r = 0;
  if (p.spec().tilt == fixed::tilt_form::eq5_sincos) r |= tilt_plus | tilt_minus;
  if (p.deviation_unit() != nullptr) r |= deviation_plus | deviation_minus;
  return r;
}

unsigned start_value_rules_seen(const fixed::heading_pipeline& p,
                                const fixed::pipeline_stages& st) {
  unsigned seen = 0;
  auto check = [&](const fixed::cordic_rotate& u, std::uint64_t a, std::uint64_t b, unsigned plus,
                   unsigned minus) {
    if (start_value_visible(u, a, 1) || start_value_visible(u, b, 1)) seen |= plus;
    if (start_value_visible(u, a, -1) || start_value_visible(u, b, -1)) seen |= minus;
  };
  const unsigned rules = start_value_rules(p);
  if ((rules & tilt_plus) != 0U)
    check(p.tilt_sincos_unit(), st.pitch, st.roll, tilt_plus, tilt_minus);
  if ((rules & deviation_plus) != 0U) {
    const std::uint64_t twice = fixed::wrap_angle(
        static_cast<std::int64_t>(st.magnetic_heading << 1), p.spec().heading_bits);
    check(*p.deviation_unit(), st.magnetic_heading, twice, deviation_plus, deviation_minus);
  }
  return seen;
}

}  // namespace magfx::vectors
