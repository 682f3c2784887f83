// Latency, throughput and handshake of both rtl-model architectures: first output exactly at the
// stated cycle, one sample per clock (pipelined), exact cycles per sample (serial), inputs offered
// while not ready are not lost, reset mid-stream clears valid, out_ready back-pressure loses
// nothing.
#include <vector>

#include "magfx/rtl_model/pipelined.hpp"
#include "magfx/rtl_model/serial.hpp"
#include "rtl_test_support.hpp"
#include "support/seed.hpp"
#include "support/test_name.hpp"

namespace {

using namespace magfx;
using rtl_model::pipelined_model;
using rtl_model::serial_model;

// docs/rtl-model.md, "Pipelined": stage of the level register, then heading and deviation.
int pipelined_latency_formula(const fixed::pipeline_spec& s) {
  const int att = s.attitude == fixed::attitude_source::accelerometer
                      ? 2 * s.attitude_cordic.iterations + 4
                      : 0;
  const int nt = s.tilt_cordic.iterations;
  const int lvl = s.tilt == fixed::tilt_form::eq5_sincos ? std::max(att + nt + 3, 3) + 1
                                                         : std::max(att, 3) + 2 * nt + 5;
  const int h = lvl + s.heading_cordic.iterations + 2;
  return s.deviation ? h + s.deviation_cordic.iterations + 3 : h;
}

// docs/rtl-model.md, "Serial": microcode words P.
int serial_program_formula(const fixed::pipeline_spec& s) {
  int p = 1 + 3 * (3 * s.sensors + 1);
  if (s.attitude == fixed::attitude_source::accelerometer)
    p += 2 * (s.attitude_cordic.iterations + 2);
  const int nt = s.tilt_cordic.iterations;
  p += s.tilt == fixed::tilt_form::eq5_sincos ? 2 * (nt + 2) + 2 + 5 : 2 * nt + 6;
  p += s.heading_cordic.iterations + 2;
  if (s.deviation) p += 2 * (s.deviation_cordic.iterations + 2) + 4;
  return p;
}

class Timing : public ::testing::TestWithParam<std::string> {};

TEST_P(Timing, pipelined_first_output_is_valid_exactly_at_latency) {
  const auto s = rtl_test::spec(GetParam());
  std::mt19937_64 g(magfx::test_support::test_seed(11));
  const auto k = rtl_test::constants(s, g);
  pipelined_model m(s, k);
  ASSERT_EQ(m.latency(), pipelined_latency_formula(s));
  const auto in = rtl_test::input(s, g);
  EXPECT_TRUE(m.step({true, in}));  // edge 1 accepts
  for (int e = 1; e < m.latency(); ++e) {
    m.step({});
    ASSERT_FALSE(m.output().valid) << "edge " << e + 1;
  }
  m.step({});  // edge 1 + latency
  ASSERT_TRUE(m.output().valid);
  EXPECT_EQ(*m.output().stages, fixed::heading_pipeline(s, k).run(in));
  m.step({});
  EXPECT_FALSE(m.output().valid);  // valid for exactly one clock
}

TEST_P(Timing, pipelined_accepts_one_sample_per_clock_and_keeps_bubbles) {
  const auto s = rtl_test::spec(GetParam());
  std::mt19937_64 g(magfx::test_support::test_seed(12));
  const auto k = rtl_test::constants(s, g);
  pipelined_model m(s, k);
  const fixed::heading_pipeline ref(s, k);
  std::vector<bool> offered;
  std::vector<fixed::pipeline_input> ins;
  const int n = 3000;
  for (int e = 0; e < n + m.latency(); ++e) {
    const bool v = e < n && (e < 1000 || g() % 3 != 0);  // 1000 back to back, then bubbles
    const auto in = rtl_test::input(s, g);
    ASSERT_TRUE(m.in_ready());
    ASSERT_EQ(m.step({v, in}), v);
    offered.push_back(v);
    ins.push_back(in);
    const int src = e - m.latency();
    const bool expect_valid = src >= 0 && offered[static_cast<std::size_t>(src)];
    ASSERT_EQ(m.output().valid, expect_valid) << "edge " << e + 1;
    if (expect_valid) {
      ASSERT_EQ(*m.output().stages, ref.run(ins[static_cast<std::size_t>(src)]));
    }
  }
}

TEST_P(Timing, serial_cycles_per_sample_are_exact_and_ready_drops_while_busy) {
  const auto s = rtl_test::spec(GetParam());
  std::mt19937_64 g(magfx::test_support::test_seed(13));
  const auto k = rtl_test::constants(s, g);
  serial_model m(s, k);
  const fixed::heading_pipeline ref(s, k);
  ASSERT_EQ(m.latency(), serial_program_formula(s));
  ASSERT_EQ(m.cycles_per_sample(), m.latency() + 1);
  // The environment offers every clock and holds a sample until it is accepted.
  std::vector<std::uint64_t> accept_edges, output_edges;
  std::vector<fixed::pipeline_input> accepted;
  auto next = rtl_test::input(s, g);
  for (std::uint64_t e = 1; output_edges.size() < 5; ++e) {
    const bool ready = m.in_ready();
    const bool acc = m.step({true, next});
    ASSERT_EQ(acc, ready) << "edge " << e;
    if (acc) {
      accept_edges.push_back(e);
      accepted.push_back(next);
      next = rtl_test::input(s, g);
    }
    if (m.output().valid) {
      output_edges.push_back(e);
      ASSERT_EQ(*m.output().stages, ref.run(accepted[output_edges.size() - 1]));
    }
  }
  for (std::size_t i = 0; i < output_edges.size(); ++i)
    EXPECT_EQ(output_edges[i], accept_edges[i] + static_cast<std::uint64_t>(m.latency()));
  for (std::size_t i = 1; i < accept_edges.size(); ++i)
    EXPECT_EQ(accept_edges[i] - accept_edges[i - 1],
              static_cast<std::uint64_t>(m.cycles_per_sample()));
}

TEST_P(Timing, reset_mid_stream_clears_valid) {
  const auto s = rtl_test::spec(GetParam());
  std::mt19937_64 g(magfx::test_support::test_seed(14));
  const auto k = rtl_test::constants(s, g);
  const fixed::heading_pipeline ref(s, k);
  pipelined_model p(s, k);
  for (int e = 0; e < 10; ++e) p.step({true, rtl_test::input(s, g)});
  p.reset();
  for (int e = 0; e < p.latency() + 5; ++e) {
    p.step({});
    ASSERT_FALSE(p.output().valid) << "pipelined edge " << e;
  }
  serial_model m(s, k);
  m.step({true, rtl_test::input(s, g)});
  for (int e = 0; e < 7; ++e) m.step({});
  ASSERT_FALSE(m.in_ready());
  m.reset();
  ASSERT_TRUE(m.in_ready());
  for (int e = 0; e < m.cycles_per_sample() + 5; ++e) {
    m.step({});
    ASSERT_FALSE(m.output().valid) << "serial edge " << e;
  }
  const auto in = rtl_test::input(s, g);  // and the next sample runs normally
  ASSERT_TRUE(m.step({true, in}));
  for (int e = 0; e < m.latency(); ++e) m.step({});
  ASSERT_TRUE(m.output().valid);
  EXPECT_EQ(*m.output().stages, ref.run(in));
}

// Back-pressure: random out_ready stalls (and one long one) on a source that offers every clock;
// every result comes out once, in order, equal to fixed/, and a result not taken stays on the
// output ports (heading, correction: the serial design runs the next sample meanwhile, so its
// other stage registers move on).
template <class Model>
void check_back_pressure(Model& m, const fixed::pipeline_spec& s,
                         const fixed::pipeline_constants& k, std::mt19937_64& g) {
  const fixed::heading_pipeline ref(s, k);
  std::vector<fixed::pipeline_input> sent;
  std::size_t taken = 0;
  bool ready_dropped = false;
  const int long_stall = 3 * (m.latency() + 2);
  for (int e = 0; taken < 40 && e < 200 * m.cycles_per_sample() + 1000; ++e) {
    rtl_model::input_port p{true, rtl_test::input(s, g)};
    p.out_ready = e >= 20 + long_stall || (e >= 20 && g() % 3 != 0);
    ready_dropped |= !m.in_ready();
    const bool was_valid = m.output().valid;
    const auto out = was_valid ? *m.output().stages : fixed::pipeline_stages{};
    if (was_valid && p.out_ready) {
      ASSERT_LT(taken, sent.size());
      const auto want = ref.run(sent[taken]);
      ASSERT_EQ(out.heading, want.heading) << "result " << taken;
      ASSERT_EQ(out.correction, want.correction) << "result " << taken;
      ++taken;
    }
    if (m.step(p)) sent.push_back(p.data);
    if (was_valid && !p.out_ready) {
      ASSERT_TRUE(m.output().valid) << "edge " << e;
      ASSERT_EQ(m.output().stages->heading, out.heading) << "edge " << e;
      ASSERT_EQ(m.output().stages->correction, out.correction) << "edge " << e;
    }
  }
  EXPECT_EQ(taken, 40U);
  EXPECT_TRUE(ready_dropped);  // the long stall filled the design
}

TEST_P(Timing, out_ready_back_pressure_loses_nothing_in_either_architecture) {
  const auto s = rtl_test::spec(GetParam());
  std::mt19937_64 g(magfx::test_support::test_seed(15));
  const auto k = rtl_test::constants(s, g);
  pipelined_model p(s, k);
  check_back_pressure(p, s, k, g);
  serial_model m(s, k);
  check_back_pressure(m, s, k, g);
}

TEST(Timing, out_of_range_input_is_refused_with_its_field_named) {
  const auto s = rtl_test::spec("default-16");
  std::mt19937_64 g(1);
  const auto k = rtl_test::constants(s, g);
  pipelined_model p(s, k);
  serial_model m(s, k);
  fixed::pipeline_input in;
  in.mag[0][1] = 40000;
  try {
    p.step({true, in});
    FAIL() << "no exception";
  } catch (const std::out_of_range& e) {
    EXPECT_NE(std::string(e.what()).find("mag[0][1] = 40000"), std::string::npos) << e.what();
  }
  EXPECT_THROW(m.step({true, in}), std::out_of_range);
  EXPECT_TRUE(m.in_ready());  // nothing was captured
}

INSTANTIATE_TEST_SUITE_P(Specs, Timing,
                         ::testing::Values("default-16", "low-power-12", "precise-24", "dual-16",
                                           "accel-16", "accel-rot-12"),
                         [](const auto& p) { return magfx::test_support::gtest_name(p.param); });

}  // namespace
