#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>

#include "magfx/fixed/cordic_atan2.hpp"
#include "magfx/fixed/elaborated_spec.hpp"
#include "random_input.hpp"
#include "record_families.hpp"

namespace selfcheck {

namespace {

// The heading atan2's x update of one micro-rotation changed as the generated Verilog's
// operator and shift mutants change it: in the y >= 0 branch (x += y >> i) or the y < 0 branch
// (x -= y >> i), the sign of the update flipped or its shift one more. Such a change moves x by a
// few LSB, which reaches the angle only through a later y close to 0, and the magnitude (the
// weak-field flag) only near its threshold: a search for inputs where either changes.
struct atan2_x_mutant {
  int iteration;
  bool y_negative_branch;
  bool shift_plus_one;  // else the sign flipped
};

mf::cordic_atan2_result mutated_atan2(const mf::cordic_atan2& u, const atan2_x_mutant& m,
                                      std::int64_t y, std::int64_t x) {
  mf::cordic_atan2_state s = u.pre_rotate(y, x);
  for (int i = 0; i < u.config().iterations; ++i) {
    const mf::cordic_atan2_state before = s;
    s = u.iterate(s, i);
    if (i != m.iteration || (before.y < 0) != m.y_negative_branch) continue;
    // Unmutated: x += y >> i (y >= 0), x -= y >> i (y < 0); y and z stay as iterate left them.
    const std::int64_t d = before.y >> (m.shift_plus_one ? i + 1 : i);
    const bool add = before.y >= 0 ? m.shift_plus_one : !m.shift_plus_one;
    s.x = add ? before.x + d : before.x - d;
  }
  return u.finish(s);
}

}  // namespace

void atan2_x_update_records(const mf::heading_pipeline& p, std::mt19937_64& g,
                            std::vector<mf::pipeline_input>& out) {
  const mf::pipeline_spec& spec = p.spec();
  const mf::pipeline_constants& k = p.constants();
  const mf::elaborated_spec e(spec);
  const mf::cordic_atan2 unit(e.heading_atan2);
  const std::int64_t thr = e.status.min_horizontal_magnitude;
  const std::int64_t mhi = (std::int64_t{1} << (spec.mag_bits - 1)) - 1;
  const auto reach = static_cast<std::int64_t>(8.0 * spec.status.min_horizontal) + 2;
  std::vector<atan2_x_mutant> ms;
  for (int i = 0; i < unit.config().iterations; ++i)
    for (const bool neg : {false, true})
      for (const bool plus_one : {false, true}) ms.push_back({i, neg, plus_one});
  std::vector<int> found(ms.size(), 0);
  for (long t = 0; t < 300000; ++t) {
    mf::pipeline_input x = random_input(spec, g);
    for (std::size_t i = 0; i < 3; ++i) {
      if (t % 3 == 1) x.mag[0][i] /= 64;
      if (t % 3 == 2)
        x.mag[0][i] = std::clamp<std::int64_t>(
            (k.sensor[0].offset[i] >> spec.offset.frac) + uniform(g, -reach, reach), -mhi - 1, mhi);
    }
    const mf::pipeline_stages st = p.run(x);
    const mf::cordic_atan2_result r = unit(st.level_y, st.level_x);
    bool keep = false;
    for (std::size_t m = 0; m < ms.size(); ++m) {
      if (found[m] >= 2) continue;
      const mf::cordic_atan2_result q = mutated_atan2(unit, ms[m], st.level_y, st.level_x);
      if (q.angle == r.angle && (q.magnitude < thr) == (r.magnitude < thr)) continue;
      ++found[m];
      keep = true;
    }
    if (keep) out.push_back(x);
  }
  int killed = 0;
  for (const int f : found) killed += f > 0 ? 1 : 0;
  std::fprintf(stderr, "directed: heading atan2 x updates: %d of %zu mutated updates shown\n",
               killed, ms.size());
  for (std::size_t m = 0; m < ms.size(); ++m)
    if (found[m] == 0)
      std::fprintf(stderr, "  (none for iteration %d, y %s 0, %s)\n", ms[m].iteration,
                   ms[m].y_negative_branch ? "<" : ">=",
                   ms[m].shift_plus_one ? "shift + 1" : "sign flipped");
}

}  // namespace selfcheck
