#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <string>

#include "differing_outputs.hpp"
#include "mode_sites.hpp"
#include "random_input.hpp"
#include "record_families.hpp"

namespace selfcheck {

namespace {

// sin/cos depend on the angle alone: every pitch value (the unit's whole input space), so 0 found
// proves the site's mode cannot matter.
void every_pitch_records(const mf::heading_pipeline& p, const site& st,
                         const mf::heading_pipeline& alt, std::mt19937_64& g,
                         std::vector<mf::pipeline_input>& out) {
  const mf::pipeline_spec& spec = p.spec();
  const std::uint64_t amask = (std::uint64_t{1} << spec.attitude_bits) - 1U;
  int found = 0;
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
}

// A random search for records whose outputs differ between the two pipelines.
void searched_records(const mf::heading_pipeline& p, const site& st,
                      const mf::heading_pipeline& alt, std::mt19937_64& g,
                      std::vector<mf::pipeline_input>& out) {
  const mf::pipeline_spec& spec = p.spec();
  const std::int64_t mhi = (std::int64_t{1} << (spec.mag_bits - 1)) - 1;
  // Per-axis sites (the pipelined design has one requantiser per axis): until each axis differs.
  const std::string name = st.name;
  const unsigned wanted = name.rfind("calibrated", 0) == 0 ? 7U
                          : name.rfind("level", 0) == 0    ? 24U
                                                           : 0U;
  unsigned covered = 0;
  int found = 0;
  for (long t = 0; t < 1000000 && (found < 6 || (wanted & ~covered) != 0); ++t) {
    mf::pipeline_input x = random_input(spec, g);
    if (st.is_overflow())  // overflow sites: fields near full scale, any signs
      near_full_scale(spec, x, g);
    else if (t % 2 == 1)  // small fields too: ties are as likely, saturation is not
      for (auto& m : x.mag[0]) m /= 64;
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

}  // namespace

void site_records(const mf::heading_pipeline& p, std::mt19937_64& g,
                  std::vector<mf::pipeline_input>& out) {
  for (const site& st : rounding_and_overflow_sites(p.spec())) {
    const mf::heading_pipeline alt(st.changed, p.constants());
    if (std::string(st.name) == "trig rounding")
      every_pitch_records(p, st, alt, g, out);
    else
      searched_records(p, st, alt, g, out);
  }
}

}  // namespace selfcheck
