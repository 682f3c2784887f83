// hdl_selfcheck_vectors: writes a $readmemh vector folder (stream names and constant files of
// docs/vectors.md) straight from fixed::heading_pipeline: 343 corner records (every combination
// of 0, +-1, extremes and halves on the three axes), then random raw inputs over the full widths
// with pseudo-random constants (both sensors of a dual spec; accelerometer counts instead of
// angles when the spec levels with one). The HDL tests run it next to the committed golden sets of
// vectors/golden (it exercises saturation everywhere), and scripts/bench-verilator.sh uses it
// for its inputs. With `directed` (COUNT ignored): records aimed at every rounding and overflow
// site and every constant of the generated Verilog (docs/hdl.md, "Directed records"): pitch and
// roll at every multiple of 45 degrees and one LSB either side; for each rounding site, records
// where the spec's mode and a mode differing only on ties give different outputs (exact ties)
// with mag_x one LSB either side; the same for each saturating overflow site; and, with
// `directed-octant` (matrix rows x and y equal), level fields on the axes and diagonals; with
// `directed-saturate` (gains near 2, offsets near full scale), records that saturate every axis.
//   hdl_selfcheck_vectors SPEC COUNT SEED OUTDIR [directed|directed-octant|directed-saturate]
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "magfx/analysis/spec_json.hpp"
#include "magfx/fixed/cordic_atan2.hpp"
#include "magfx/fixed/elaborated_spec.hpp"
#include "magfx/fixed/heading_pipeline.hpp"
#include "magfx/fixed/status_word.hpp"
#include "magfx/vectors/start_value.hpp"

namespace mf = magfx::fixed;

namespace {

struct column {
  std::string name;
  int width;
  std::vector<std::uint64_t> v;
};

void write_hex(const std::string& dir, const column& c) {
  const std::string path = dir + "/" + c.name + ".hex";
  std::ofstream out(path);
  out << "// " << c.name << ": " << c.width << "-bit words, two's complement masked\n";
  const int digits = (c.width + 3) / 4;
  const std::uint64_t mask = c.width >= 64 ? ~0ULL : (1ULL << c.width) - 1;
  char buf[32];
  for (const std::uint64_t x : c.v) {
    std::snprintf(buf, sizeof buf, "%0*llx\n", digits, static_cast<unsigned long long>(x & mask));
    out << buf;
  }
  if (!out) throw std::runtime_error("cannot write " + path);
}

std::int64_t uniform(std::mt19937_64& g, std::int64_t lo, std::int64_t hi) {
  return std::uniform_int_distribution<std::int64_t>(lo, hi)(g);
}

mf::pipeline_input random_input(const mf::pipeline_spec& spec, std::mt19937_64& g) {
  const std::int64_t mhi = (std::int64_t{1} << (spec.mag_bits - 1)) - 1;
  const std::int64_t amax = (std::int64_t{1} << spec.attitude_bits) - 1;
  mf::pipeline_input x;
  x.mag[0] = {uniform(g, -mhi - 1, mhi), uniform(g, -mhi - 1, mhi), uniform(g, -mhi - 1, mhi)};
  x.pitch = static_cast<std::uint64_t>(uniform(g, 0, amax));
  x.roll = static_cast<std::uint64_t>(uniform(g, 0, amax));
  return x;
}

// The words the HDL testbench compares that differ, as bits (a trig word that changes but reaches
// no output kills no mutant): calibrated x, y, z (bits 0-2), level x, y (3, 4), magnetic heading,
// correction (modulo 2^heading_bits), heading.
unsigned differing_outputs(const mf::pipeline_spec& spec, const mf::pipeline_stages& a,
                           const mf::pipeline_stages& b) {
  const std::uint64_t hmask = (std::uint64_t{1} << spec.heading_bits) - 1U;
  unsigned m = 0;
  for (std::size_t i = 0; i < 3; ++i)
    if (a.calibrated[i] != b.calibrated[i]) m |= 1U << i;
  if (a.level_x != b.level_x) m |= 8U;
  if (a.level_y != b.level_y) m |= 16U;
  if (a.magnetic_heading != b.magnetic_heading) m |= 32U;
  if (((static_cast<std::uint64_t>(a.correction) ^ static_cast<std::uint64_t>(b.correction)) &
       hmask) != 0)
    m |= 64U;
  if (a.heading != b.heading) m |= 128U;
  return m;
}

// The rounding mode that differs from r on ties only (and on half of them): the mutant's choice.
mf::rounding tie_alternative(mf::rounding r) {
  return r == mf::rounding::half_away_from_zero ? mf::rounding::half_to_even
                                                : mf::rounding::half_away_from_zero;
}

// A spec-level site: a copy of the spec with that site's mode changed.
struct site {
  const char* name;
  mf::pipeline_spec changed;
};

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

// The quarter turn a sin/cos unit pre-rotates an angle by (cordic_rotate::pre_rotate): the
// generated Verilog has one start constant per quarter (+x0, +x0 on y, -x0, -x0 on y).
unsigned quarter_of(const mf::cordic_rotate& unit, std::uint64_t angle) {
  const int w = unit.config().angle_bits;
  const std::uint64_t a = angle & ((std::uint64_t{1} << w) - 1U);
  return static_cast<unsigned>(((a + (std::uint64_t{1} << (w - 3))) >> (w - 2)) & 3U);
}

// Start-value records per quarter (vectors/start_value.hpp): for each sin/cos unit, quarter and
// start value x0 + 1, x0 - 1, inputs whose sin/cos words change under it (four for the tilt unit,
// pitch twice and roll twice; twelve for the deviation unit, magnetic headings or twice them in
// that quarter, as the correction's rounding hides about half of such changes), so a one-LSB
// change of any one of the four start constants of a unit shows at an output.
void add_start_value_records(const mf::heading_pipeline& p, std::mt19937_64& g,
                             std::vector<mf::pipeline_input>& out) {
  const mf::pipeline_spec& spec = p.spec();
  const int per_rule = 4;
  if (spec.tilt == mf::tilt_form::eq5_sincos) {
    const mf::cordic_rotate& u = p.tilt_sincos_unit();
    const std::uint64_t amask = (std::uint64_t{1} << spec.attitude_bits) - 1U;
    for (const std::int64_t delta : {-1, 1})
      for (unsigned q = 0; q < 4; ++q) {
        int found = 0;
        for (std::uint64_t a = 0; a <= amask && found < per_rule; ++a) {
          if (quarter_of(u, a) != q || !magfx::vectors::start_value_visible(u, a, delta)) continue;
          mf::pipeline_input x = random_input(spec, g);
          (found % 2 == 0 ? x.pitch : x.roll) = a;
          out.push_back(x);
          ++found;
        }
        std::fprintf(stderr, "directed: tilt start value %+lld, quarter %u: %d records\n",
                     static_cast<long long>(delta), q, found);
      }
  }
  const mf::cordic_rotate* dev = p.deviation_unit();
  if (dev == nullptr) return;
  for (const std::int64_t delta : {-1, 1})
    for (unsigned q = 0; q < 4; ++q) {
      int found = 0;
      for (long t = 0; t < 200000 && found < 3 * per_rule; ++t) {
        const mf::pipeline_input x = random_input(spec, g);
        const std::uint64_t ck = p.run(x).magnetic_heading;
        const std::uint64_t twice = ck << 1;
        if ((quarter_of(*dev, ck) == q && magfx::vectors::start_value_visible(*dev, ck, delta)) ||
            (quarter_of(*dev, twice) == q &&
             magfx::vectors::start_value_visible(*dev, twice, delta))) {
          out.push_back(x);
          ++found;
        }
      }
      std::fprintf(stderr, "directed: deviation start value %+lld, quarter %u: %d records\n",
                   static_cast<long long>(delta), q, found);
    }
}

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

// Status bit 4 at its edge: records whose heading-unit magnitude K_n |(level_x, level_y)| is
// exactly the threshold (bit clear) and one below it (bit set), searched with fields of about
// H_min around the offsets, so that a compare off by one in either direction fails.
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

// Both level fields 0 (x = y = 0 at the heading atan2, where its octant fold's `>` against `>=`
// gives 0 against 90 degrees): every field equal to its offset in whole counts (the directed
// offsets have no fraction bits), so every calibrated axis is 0, under random attitudes.
void zero_level_records(const mf::heading_pipeline& p, std::mt19937_64& g,
                        std::vector<mf::pipeline_input>& out) {
  const mf::pipeline_spec& spec = p.spec();
  const mf::pipeline_constants& k = p.constants();
  int found = 0;
  for (int t = 0; t < 4; ++t) {
    mf::pipeline_input x = random_input(spec, g);
    for (std::size_t i = 0; i < 3; ++i) x.mag[0][i] = k.sensor[0].offset[i] >> spec.offset.frac;
    if (t == 0) x.pitch = x.roll = 0;
    const mf::pipeline_stages st = p.run(x);
    if (st.level_x != 0 || st.level_y != 0) continue;
    out.push_back(x);
    ++found;
  }
  std::fprintf(stderr, "directed: level fields both 0: %d records\n", found);
}

// cordic_rotation: the rotation units' gain constant round(2^30 / K_n) one lower (the generated
// Verilog's constant mutant) moves a product by |x| << 2^SH, so it shows only where the product
// sits within |x| of a rounding boundary: inputs whose rotated x (pitch unit: also its y, through
// the roll unit) change under the lower constant.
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

// Inputs for every atan2_x_mutant of the heading unit (up to 2 each), from random fields, small
// fields and fields near the offsets (magnitudes near the weak-field threshold).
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

// directed-saturate: for each overflow site, inputs near full scale whose outputs change with the
// site's overflow mode, until every axis of it differs (the constants saturate all three).
std::vector<mf::pipeline_input> saturating_inputs(const mf::pipeline_spec& spec,
                                                  const mf::pipeline_constants& k,
                                                  std::mt19937_64& g) {
  std::vector<mf::pipeline_input> out;
  const mf::heading_pipeline p(spec, k);
  const std::int64_t mhi = (std::int64_t{1} << (spec.mag_bits - 1)) - 1;
  for (const site& st : rounding_and_overflow_sites(spec)) {
    if (std::string(st.name).find("overflow") == std::string::npos) continue;
    const mf::heading_pipeline alt(st.changed, k);
    unsigned covered = 0;
    int found = 0;
    for (long t = 0; t < 200000 && found < 12; ++t) {
      mf::pipeline_input x = random_input(spec, g);
      for (auto& m : x.mag[0]) m = (m < 0 ? -1 : 1) * (mhi - uniform(g, 0, mhi / 8));
      const unsigned diff = differing_outputs(spec, p.run(x), alt.run(x));
      if (diff == 0 || (found >= 3 && (diff & ~covered) == 0)) continue;
      covered |= diff;
      ++found;
      out.push_back(x);
    }
    std::fprintf(stderr, "directed-saturate: %s: %d records (outputs differing: 0x%02x)\n", st.name,
                 found, covered);
  }
  return out;
}

// Records of the directed set: the 45-degree grid of the attitude, then for every site up to
// `hits` inputs that tell the site's mode from its alternative (with mag_x one LSB either side).
std::vector<mf::pipeline_input> directed_inputs(const mf::pipeline_spec& spec,
                                                const mf::pipeline_constants& k,
                                                std::mt19937_64& g) {
  std::vector<mf::pipeline_input> out;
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
  const mf::heading_pipeline p(spec, k);
  add_start_value_records(p, g, out);
  const std::int64_t mhi = (std::int64_t{1} << (spec.mag_bits - 1)) - 1;
  for (const site& st : rounding_and_overflow_sites(spec)) {
    const mf::heading_pipeline alt(st.changed, k);
    int found = 0;
    if (std::string(st.name) == "trig rounding") {
      // sin/cos depend on the angle alone: every pitch value (the unit's whole input space), so
      // 0 found proves the site's mode cannot matter.
      const mf::pipeline_input base = random_input(spec, g);
      for (std::uint64_t a = 0; a <= amask && found < 6; ++a) {
        mf::pipeline_input x = base;
        x.pitch = a;
        if (!(p.run(x) == alt.run(x))) {
          ++found;
          out.push_back(x);
        }
      }
      std::fprintf(stderr, "directed: %s: %d distinguishing records (every pitch tried)\n", st.name,
                   found);
      continue;
    }
    // Per-axis sites (the pipelined design has one requantiser per axis): until each axis differs.
    const std::string name = st.name;
    const unsigned wanted = name.rfind("calibrated", 0) == 0 ? 7U
                            : name.rfind("level", 0) == 0    ? 24U
                                                             : 0U;
    unsigned covered = 0;
    for (long t = 0; t < 1000000 && (found < 6 || (wanted & ~covered) != 0); ++t) {
      mf::pipeline_input x = random_input(spec, g);
      const bool ovf = std::string(st.name).find("overflow") != std::string::npos;
      for (auto& m : x.mag[0]) {
        if (ovf)  // overflow sites: fields near full scale, any signs
          m = (m < 0 ? -1 : 1) * (mhi - uniform(g, 0, mhi / 8));
        else if (t % 2 == 1)  // small fields too: ties are as likely, saturation is not
          m /= 64;
      }
      const unsigned diff = differing_outputs(spec, p.run(x), alt.run(x));
      if (diff == 0 || (found >= 6 && (diff & wanted & ~covered) == 0)) continue;
      covered |= diff;
      ++found;
      for (const std::int64_t d : {-1, 0, 1}) {
        mf::pipeline_input y = x;
        y.mag[0][0] = std::clamp<std::int64_t>(x.mag[0][0] + d, -mhi - 1, mhi);
        out.push_back(y);
      }
    }
    std::fprintf(stderr, "directed: %s: %d distinguishing records (outputs differing: 0x%02x)\n",
                 st.name, found, covered);
  }
  weak_field_edges(spec, k, g, out);
  zero_level_records(p, g, out);
  rotation_gain_records(p, g, out);
  atan2_x_update_records(p, g, out);
  return out;
}

// Level fields on the axes and diagonals (the atan2 unit's exact cases), searched with pitch and
// roll near 0 under constants whose x and y rows are equal.
std::vector<mf::pipeline_input> octant_inputs(const mf::pipeline_spec& spec,
                                              const mf::pipeline_constants& k, std::mt19937_64& g) {
  std::vector<mf::pipeline_input> out;
  const mf::heading_pipeline p(spec, k);
  const std::uint64_t amask = (std::uint64_t{1} << spec.attitude_bits) - 1U;
  const std::int64_t mhi = (std::int64_t{1} << (spec.mag_bits - 1)) - 1;
  int cases[4] = {0, 0, 0, 0};  // lx == ly, lx == -ly, lx == 0, ly == 0
  for (long t = 0; t < 2000000 && out.size() < 48; ++t) {
    mf::pipeline_input x = random_input(spec, g);
    const std::int64_t swap = uniform(g, 0, 3);
    if (swap == 0) x.mag[0][1] = x.mag[0][0];
    if (swap == 1) x.mag[0][1] = -std::max(x.mag[0][0], -mhi);
    if (swap == 2) x.mag[0][0] = 0;
    if (swap == 3) x.mag[0][1] = 0;
    x.pitch = static_cast<std::uint64_t>(uniform(g, -2, 2)) & amask;
    x.roll = static_cast<std::uint64_t>(uniform(g, -2, 2)) & amask;
    const mf::pipeline_stages s = p.run(x);
    const int c = s.level_x == s.level_y    ? 0
                  : s.level_x == -s.level_y ? 1
                  : s.level_x == 0          ? 2
                  : s.level_y == 0          ? 3
                                            : -1;
    if (c < 0 || cases[c] >= 12) continue;
    ++cases[c];
    out.push_back(x);
  }
  std::fprintf(stderr,
               "directed-octant: %d on the diagonal, %d anti-diagonal, %d lx = 0, %d ly = 0\n",
               cases[0], cases[1], cases[2], cases[3]);
  return out;
}

}  // namespace

int main(int argc, char** argv) try {
  if (argc != 5 && argc != 6) {
    std::fprintf(stderr,
                 "usage: hdl_selfcheck_vectors SPEC COUNT SEED OUTDIR "
                 "[directed|directed-octant|directed-saturate]\n");
    return 2;
  }
  const std::string mode = argc == 6 ? argv[5] : "";
  if (!mode.empty() && mode != "directed" && mode != "directed-octant" &&
      mode != "directed-saturate")
    throw std::invalid_argument("mode '" + mode +
                                "': expected directed, directed-octant or directed-saturate");
  const mf::pipeline_spec spec = magfx::analysis::load_spec(argv[1]);
  long count = std::stol(argv[2]);
  const std::uint64_t seed = std::stoull(argv[3]);
  const std::string dir = argv[4];
  std::filesystem::create_directories(dir);
  std::mt19937_64 g(seed);

  // Constants: a matrix near the identity, offsets and deviation coefficients well inside range.
  mf::pipeline_constants k;
  const std::int64_t one = std::int64_t{1} << spec.matrix.frac;
  // (directed: a gain of 1.5 and cross terms 0.3 to 0.45, offsets to 0.9 of half their range in
  // whole counts, so the calibrated and level fields saturate for large inputs, and exact ties
  // are reachable: an offset fraction fixes the low offset.frac bits of every calibrated sum.)
  const bool big = mode == "directed";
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
  if (mode == "directed-saturate") {  // gains near 2, offsets at -0.9 of their range: every axis
    auto& sc = k.sensor[0];           // of the calibrated and level fields saturates
    for (std::size_t i = 0; i < 9; ++i) sc.matrix[i] = i % 4 == 0 ? one * 15 / 8 : one * 3 / 8;
    const std::int64_t o = std::int64_t{1} << (spec.offset.width - 2);
    for (auto& v : sc.offset) v = -(o / 10 * 9) & ~((std::int64_t{1} << spec.offset.frac) - 1);
  }
  if (mode == "directed-octant") {  // row y = row x with x and y swapped, same offset
    auto& sc = k.sensor[0];
    for (std::size_t i = 0; i < 3; ++i) sc.matrix[3 + i] = sc.matrix[i];
    sc.matrix[3] = 0;
    sc.matrix[4] = sc.matrix[0];
    sc.matrix[1] = 0;
    sc.offset[1] = sc.offset[0];
  }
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
  const mf::heading_pipeline p(spec, k);

  const int mb = spec.mag_bits, ab = spec.attitude_bits, gb = spec.accel_bits;
  const bool dual = spec.sensors == 2, accel = spec.attitude == mf::attitude_source::accelerometer;
  const std::int64_t mlo = -(std::int64_t{1} << (mb - 1)), mhi = (std::int64_t{1} << (mb - 1)) - 1;
  const std::int64_t amax = (std::int64_t{1} << ab) - 1;
  const std::int64_t glo = -(std::int64_t{1} << (gb - 1)), ghi = (std::int64_t{1} << (gb - 1)) - 1;
  std::vector<column> in = {{"mag_x", mb, {}}, {"mag_y", mb, {}}, {"mag_z", mb, {}}};
  if (dual) in.insert(in.end(), {{"mag2_x", mb, {}}, {"mag2_y", mb, {}}, {"mag2_z", mb, {}}});
  if (accel)
    in.insert(in.end(), {{"accel_x", gb, {}}, {"accel_y", gb, {}}, {"accel_z", gb, {}}});
  else
    in.insert(in.end(), {{"pitch", ab, {}}, {"roll", ab, {}}});
  const int cw = spec.calibrated.width, lw = spec.level.width, hw = spec.heading_bits;
  std::vector<column> ex = {
      {"calibrated_x", cw, {}}, {"calibrated_y", cw, {}}, {"calibrated_z", cw, {}},
      {"level_x", lw, {}},      {"level_y", lw, {}},      {"magnetic_heading", hw, {}},
      {"correction", 64, {}},   {"heading", hw, {}},      {"status", mf::status_word_bits, {}}};
  if (accel) ex.insert(ex.end(), {{"pitch", ab, {}}, {"roll", ab, {}}});
  const std::int64_t corners[] = {0, 1, -1, mlo, mhi, mhi / 2, mlo / 2};
  std::vector<mf::pipeline_input> inputs;
  if (!mode.empty() && (dual || accel))
    throw std::invalid_argument("spec '" + spec.name + "': the " + mode +
                                " records are for one sensor and angle attitude");
  if (mode == "directed") inputs = directed_inputs(spec, k, g);
  if (mode == "directed-octant") inputs = octant_inputs(spec, k, g);
  if (mode == "directed-saturate") inputs = saturating_inputs(spec, k, g);
  if (!mode.empty()) count = static_cast<long>(inputs.size());
  for (long r = 0; r < count; ++r) {
    mf::pipeline_input x;
    if (!mode.empty()) {
      x = inputs[static_cast<std::size_t>(r)];
    } else if (r < 343) {  // every combination of corner values on the three axes, level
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
    const mf::pipeline_stages st = p.run(x);
    std::size_t c = 0;
    for (int n = 0; n < spec.sensors; ++n)
      for (std::size_t i = 0; i < 3; ++i)
        in[c++].v.push_back(static_cast<std::uint64_t>(x.mag[static_cast<std::size_t>(n)][i]));
    if (accel) {
      for (std::size_t i = 0; i < 3; ++i)
        in[c++].v.push_back(static_cast<std::uint64_t>(x.accel[i]));
      ex[9].v.push_back(st.pitch);
      ex[10].v.push_back(st.roll);
    } else {
      in[c++].v.push_back(x.pitch);
      in[c++].v.push_back(x.roll);
    }
    for (std::size_t i = 0; i < 3; ++i)
      ex[i].v.push_back(static_cast<std::uint64_t>(st.calibrated[i]));
    ex[3].v.push_back(static_cast<std::uint64_t>(st.level_x));
    ex[4].v.push_back(static_cast<std::uint64_t>(st.level_y));
    ex[5].v.push_back(st.magnetic_heading);
    ex[6].v.push_back(static_cast<std::uint64_t>(st.correction));
    ex[7].v.push_back(st.heading);
    ex[8].v.push_back(st.status);
  }
  for (const auto& c : in) write_hex(dir, c);
  for (const auto& c : ex) write_hex(dir, c);
  // Constants in the layout of docs/vectors.md.
  column ko{"const_offset", spec.offset.width, {}}, km{"const_matrix", spec.matrix.width, {}};
  column kd{"const_deviation", spec.deviation_coef.width, {}};
  for (int n = 0; n < spec.sensors; ++n) {
    for (const auto o : k.sensor[static_cast<std::size_t>(n)].offset)
      ko.v.push_back(static_cast<std::uint64_t>(o));
    for (const auto m : k.sensor[static_cast<std::size_t>(n)].matrix)
      km.v.push_back(static_cast<std::uint64_t>(m));
  }
  for (const auto d : k.deviation) kd.v.push_back(static_cast<std::uint64_t>(d));
  kd.v.push_back(static_cast<std::uint64_t>(k.declination));
  for (const auto* c : {&ko, &km, &kd}) write_hex(dir, *c);
  std::printf("%ld records of %s (seed %llu) in %s\n", count, spec.name.c_str(),
              static_cast<unsigned long long>(seed), dir.c_str());
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "hdl_selfcheck_vectors: error: %s\n", e.what());
  return 1;
}
