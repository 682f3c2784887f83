#include <cstdint>
#include <cstdio>

#include "magfx/fixed/cordic_rotate.hpp"
#include "magfx/vectors/start_value.hpp"
#include "random_input.hpp"
#include "record_families.hpp"

namespace selfcheck {

namespace {

// The quarter turn a sin/cos unit pre-rotates an angle by (cordic_rotate::pre_rotate): the
// generated Verilog has one start constant per quarter (+x0, +x0 on y, -x0, -x0 on y).
unsigned quarter_of(const mf::cordic_rotate& unit, std::uint64_t angle) {
  const int w = unit.config().angle_bits;
  const std::uint64_t a = angle & ((std::uint64_t{1} << w) - 1U);
  return static_cast<unsigned>(((a + (std::uint64_t{1} << (w - 3))) >> (w - 2)) & 3U);
}

}  // namespace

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

}  // namespace selfcheck
