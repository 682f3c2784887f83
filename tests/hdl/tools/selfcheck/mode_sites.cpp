#include "mode_sites.hpp"

namespace selfcheck {

namespace {

// The rounding mode that differs from r on ties only (and on half of them): the mutant's choice.
mf::rounding tie_alternative(mf::rounding r) {
  return r == mf::rounding::half_away_from_zero ? mf::rounding::half_to_even
                                                : mf::rounding::half_away_from_zero;
}

}  // namespace

std::vector<site> rounding_and_overflow_sites(const mf::pipeline_spec& s) {
  std::vector<site> v;
  auto add = [&](const char* n, auto edit) {
    mf::pipeline_spec c = s;
    edit(c);
    v.push_back({n, c});
  };
  add("calibrated rounding",
      [](auto& c) { c.calibrated.round = tie_alternative(c.calibrated.round); });
  add("trig rounding", [](auto& c) { c.trig.round = tie_alternative(c.trig.round); });
  add("trig_product rounding",
      [](auto& c) { c.trig_product.round = tie_alternative(c.trig_product.round); });
  add("level rounding", [](auto& c) { c.level.round = tie_alternative(c.level.round); });
  add("heading rounding",
      [](auto& c) { c.heading_rounding = tie_alternative(c.heading_rounding); });
  if (s.deviation) {
    add("deviation trig rounding",
        [](auto& c) { c.deviation_trig.round = tie_alternative(c.deviation_trig.round); });
    add("deviation rounding",
        [](auto& c) { c.deviation_rounding = tie_alternative(c.deviation_rounding); });
  }
  auto wrap = [](mf::qformat& f) {
    f.ovf = f.ovf == mf::overflow::wrap ? mf::overflow::saturate : mf::overflow::wrap;
  };
  add("calibrated overflow", [&](auto& c) { wrap(c.calibrated); });
  add("trig_product overflow", [&](auto& c) { wrap(c.trig_product); });
  add("level overflow", [&](auto& c) { wrap(c.level); });
  return v;
}

}  // namespace selfcheck
