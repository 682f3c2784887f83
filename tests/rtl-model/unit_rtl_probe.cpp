// Waveforms, activity and resources of the rtl-model: the VCD is well formed and holds value
// changes only, toggle counts equal the bit changes of the VCD, every register value fits its
// declared width, and the resource counts follow the architecture's structure.
#include <bit>
#include <map>
#include <sstream>

#include "magfx/rtl_model/activity.hpp"
#include "magfx/rtl_model/pipelined.hpp"
#include "magfx/rtl_model/serial.hpp"
#include "magfx/rtl_model/vcd_writer.hpp"
#include "rtl_test_support.hpp"
#include "support/seed.hpp"
#include "support/test_name.hpp"

namespace {

using namespace magfx;

template <class Model>
std::string run_with_probe(const fixed::pipeline_spec& s, int samples, rtl_model::probe& p,
                           Model& m, std::mt19937_64& g) {
  std::ostringstream vcd;
  rtl_model::vcd_writer w(vcd, m.registers(), "top", "test");
  p.vcd = &w;
  m.attach_probe(&p);
  int out = 0;
  while (out < samples) {
    m.step({true, rtl_test::input(s, g)});
    if (m.output().valid) ++out;
  }
  m.attach_probe(nullptr);
  return vcd.str();
}

struct parsed_vcd {
  std::map<std::string, int> widths;  // id -> width
  std::uint64_t repeats = 0;          // value records equal to the previous value of their id
  std::uint64_t bit_changes = 0;      // sum of popcount(new ^ old) over the body (clock excluded)
  bool has_timescale = false, has_enddefinitions = false;
  int scopes = 0, upscopes = 0;
};

parsed_vcd parse(const std::string& text) {
  parsed_vcd r;
  std::istringstream in(text);
  std::string tok;
  std::map<std::string, std::uint64_t> last;
  bool body = false, dumpvars = false;
  while (in >> tok) {
    if (!body) {
      if (tok == "$timescale") r.has_timescale = true;
      if (tok == "$scope") ++r.scopes;
      if (tok == "$upscope") ++r.upscopes;
      if (tok == "$var") {
        std::string type, width, id, name;
        in >> type >> width >> id >> name;
        r.widths[id] = std::stoi(width);
      }
      if (tok == "$enddefinitions") {
        r.has_enddefinitions = true;
        body = true;
      }
      continue;
    }
    if (tok == "$dumpvars") {
      dumpvars = true;
      continue;
    }
    if (tok == "$end") {
      dumpvars = false;
      continue;
    }
    if (tok[0] == '#') continue;
    std::uint64_t v = 0;
    std::string id;
    if (tok[0] == 'b') {
      v = std::stoull(tok.substr(1), nullptr, 2);
      in >> id;
    } else {
      v = tok[0] == '1' ? 1 : 0;
      id = tok.substr(1);
    }
    if (id == "!") continue;  // the clock
    if (!dumpvars) {
      if (last.count(id) && last[id] == v) ++r.repeats;
      r.bit_changes += static_cast<std::uint64_t>(std::popcount(v ^ last[id]));
    }
    last[id] = v;
  }
  return r;
}

class Probe : public ::testing::TestWithParam<std::string> {};

TEST_P(Probe, vcd_is_well_formed_with_value_changes_only_and_toggles_match_it) {
  const auto s = rtl_test::spec(GetParam());
  std::mt19937_64 g(magfx::test_support::test_seed(21));
  const auto k = rtl_test::constants(s, g);
  auto check = [&](auto& m, const char* arch) {
    rtl_model::activity_counter act(m.registers());
    rtl_model::probe p;
    p.activity = &act;
    const std::string text = run_with_probe(s, 40, p, m, g);
    const parsed_vcd v = parse(text);
    EXPECT_TRUE(v.has_timescale) << arch;
    EXPECT_TRUE(v.has_enddefinitions) << arch;
    EXPECT_EQ(v.scopes, v.upscopes) << arch;
    ASSERT_EQ(v.widths.size(), m.registers().size() + 1) << arch;  // + clk
    EXPECT_EQ(v.repeats, 0U) << arch;
    EXPECT_GT(act.total_toggles(), 0U) << arch;
    EXPECT_EQ(act.total_toggles(), v.bit_changes) << arch;
    EXPECT_EQ(act.edges(), m.cycle()) << arch;
    EXPECT_EQ(p.width_violations, 0U) << arch;
  };
  rtl_model::pipelined_model pm(s, k);
  check(pm, "pipelined");
  rtl_model::serial_model sm(s, k);
  check(sm, "serial");
}

TEST_P(Probe, every_register_value_fits_its_declared_width) {
  const auto s = rtl_test::spec(GetParam());
  std::mt19937_64 g(magfx::test_support::test_seed(22));
  for (int round = 0; round < 4; ++round) {
    const auto k = rtl_test::constants(s, g);
    rtl_model::probe p;
    rtl_model::pipelined_model pm(s, k);
    pm.attach_probe(&p);
    for (int e = 0; e < 3000; ++e) pm.step({true, rtl_test::input(s, g)});
    rtl_model::serial_model sm(s, k);
    sm.attach_probe(&p);
    for (int e = 0; e < 300 * sm.cycles_per_sample(); ++e) sm.step({true, rtl_test::input(s, g)});
    ASSERT_EQ(p.width_violations, 0U) << "round " << round;
  }
}

TEST_P(Probe, resources_follow_the_architecture) {
  const auto s = rtl_test::spec(GetParam());
  std::mt19937_64 g(1);
  const auto k = rtl_test::constants(s, g);
  const rtl_model::pipelined_model pm(s, k);
  const rtl_model::serial_model sm(s, k);
  const auto rp = pm.resources(), rs = sm.resources();
  using K = rtl_model::op_kind;
  // Pipelined: 3 x 3n matrix multipliers, eq. 5 adds 2 + 5, the deviation 4; serial: one.
  const long mults =
      9L * s.sensors + (s.tilt == fixed::tilt_form::eq5_sincos ? 7 : 0) + (s.deviation ? 4 : 0);
  EXPECT_EQ(rp.count(K::multiplier), mults);
  EXPECT_EQ(rs.count(K::multiplier), 1);
  EXPECT_GT(rp.count(K::add_sub), 10 * rs.count(K::add_sub));
  EXPECT_EQ(rs.rom_bits > 0, true);
  long pbits = 0, sbits = 0;
  for (const auto& r : pm.registers()) pbits += r.width;
  for (const auto& r : sm.registers()) sbits += r.width;
  EXPECT_EQ(rp.register_bits, pbits);
  EXPECT_EQ(rs.register_bits, sbits);
  EXPECT_GT(rp.register_bits, 5 * rs.register_bits);
  long stage_bits = 0;
  for (const auto& st : pm.stages()) stage_bits += st.register_bits;
  EXPECT_EQ(stage_bits, pbits);
  EXPECT_NE(rp.table().find("multiplier"), std::string::npos);
}

TEST(Probe, activity_top_lists_registers_by_toggles) {
  const std::vector<rtl_model::register_info> regs{{"a", "x", 8}, {"a", "y", 8}, {"b", "z", 4}};
  rtl_model::activity_counter c(regs);
  const std::uint64_t v1[] = {0xFF, 0x01, 0x3};
  const std::uint64_t v2[] = {0x00, 0x01, 0x0};
  c.observe(v1, 3);
  c.observe(v2, 3);
  EXPECT_EQ(c.toggles()[0], 16U);
  EXPECT_EQ(c.toggles()[1], 1U);
  EXPECT_EQ(c.toggles()[2], 4U);
  EXPECT_EQ(c.total_toggles(), 21U);
  const auto t = c.top(2);
  ASSERT_EQ(t.size(), 2U);
  EXPECT_EQ(t[0].index, 0U);
  EXPECT_EQ(t[1].index, 2U);
}

INSTANTIATE_TEST_SUITE_P(Specs, Probe,
                         ::testing::Values("default-16", "low-power-12", "precise-24", "dual-16",
                                           "accel-16", "accel-rot-12"),
                         [](const auto& p) { return magfx::test_support::gtest_name(p.param); });

}  // namespace
