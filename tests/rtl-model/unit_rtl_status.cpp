// The status word through both rtl-models: directed samples that set each bit, streamed back to
// back between clean ones (the word travels with its sample and starts clear for each), and a
// short random equivalence run whose statuses are checked to cover the bits.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <deque>
#include <random>
#include <string>
#include <vector>

#include "magfx/rtl_model/pipelined.hpp"
#include "magfx/rtl_model/serial.hpp"
#include "rtl_test_support.hpp"
#include "support/scaled_identity.hpp"
#include "support/seed.hpp"
#include "support/test_name.hpp"

namespace {

using magfx::test_support::scaled_identity;
using namespace magfx;
using fixed::pipeline_input;
using fixed::pipeline_spec;
using fixed::pipeline_stages;

/// Streams `ins` through a Model (offered every clock, results taken at once); the outputs in
/// order.
template <class Model>
std::vector<pipeline_stages> stream(const pipeline_spec& s, const fixed::pipeline_constants& k,
                                    const std::vector<pipeline_input>& ins) {
  Model m(s, k);
  std::vector<pipeline_stages> out;
  std::size_t offered = 0;
  for (std::uint64_t clock = 0; out.size() < ins.size() && clock < 100000 * (ins.size() + 1);
       ++clock) {
    const bool offer = offered < ins.size();
    if (m.step({offer, offer ? ins[offered] : pipeline_input{}})) ++offered;
    if (m.output().valid) out.push_back(*m.output().stages);
  }
  return out;
}

/// Directed samples for spec s, alternating with a clean one: level clip (MR = 1.5 I makes
/// 30000 counts saturate level), a weak field, a rail, and for the accelerometer source free
/// fall.
std::vector<pipeline_input> directed(const pipeline_spec& s) {
  const std::int64_t full = (std::int64_t{1} << (s.mag_bits - 1)) - 1;
  const std::int64_t g = std::int64_t{1} << (s.accel_bits - 2);
  auto sample = [&](std::int64_t x, std::int64_t y, std::int64_t z, std::int64_t az) {
    pipeline_input in;
    in.mag[0] = {x, y, z};
    in.mag[1] = {x, y, z};
    if (s.attitude == fixed::attitude_source::accelerometer) in.accel = {0, 0, az};
    return in;
  };
  const std::int64_t clean = full / 8;
  std::vector<pipeline_input> v;
  for (const auto& bad : {sample(full - 1, -(full / 2), 0, -g), sample(2, 1, clean, -g),
                          sample(full, clean, 0, -g), sample(-full - 1, 0, 0, -g),
                          sample(clean, clean, 0, 0), sample(clean, clean, 0, -3 * g / 2 - 100)}) {
    v.push_back(bad);
    v.push_back(sample(clean, -clean, clean / 2, -g));
  }
  return v;
}

class RtlStatus : public ::testing::TestWithParam<std::string> {};

TEST_P(RtlStatus, directed_statuses_equal_the_fixed_model_and_travel_with_their_sample) {
  const pipeline_spec s = rtl_test::spec(GetParam());
  const auto k = scaled_identity(s, 1.5);
  const fixed::heading_pipeline ref(s, k);
  const std::vector<pipeline_input> ins = directed(s);
  const auto pipelined = stream<rtl_model::pipelined_model>(s, k, ins);
  const auto serial = stream<rtl_model::serial_model>(s, k, ins);
  ASSERT_EQ(pipelined.size(), ins.size());
  ASSERT_EQ(serial.size(), ins.size());
  std::uint8_t seen = 0;
  for (std::size_t i = 0; i < ins.size(); ++i) {
    const pipeline_stages want = ref.run(ins[i]);
    EXPECT_EQ(pipelined[i].status, want.status) << s.name << " sample " << i;
    EXPECT_EQ(serial[i].status, want.status) << s.name << " sample " << i;
    EXPECT_TRUE(pipelined[i] == want && serial[i] == want) << s.name << " sample " << i;
    if (i % 2 == 1) {
      EXPECT_EQ(want.status, 0) << s.name << ": the clean sample " << i;
    }
    seen |= want.status;
  }
  // The directed samples reach a weak field and the rails in every spec, level clipping where
  // 1.5 full scale exceeds the level format, the accelerometer window where there is one.
  const double full = std::ldexp(1.0, s.mag_bits - 1);
  const bool level_clips = 1.5 * full > std::ldexp(1.0, s.level.width - 1 - s.level.frac);
  const int expect = (level_clips ? 0x04 : 0) | 0x10 | 0x40 |
                     (s.attitude == fixed::attitude_source::accelerometer ? 0x20 : 0);
  EXPECT_EQ(seen & expect, expect) << s.name << " saw " << fixed::status_text(seen);
}

TEST_P(RtlStatus, random_full_width_samples_equal_and_cover_the_clip_bits) {
  const pipeline_spec s = rtl_test::spec(GetParam());
  const std::uint64_t seed = test_support::test_seed(20261223, "rtl_status_random");
  EXPECT_EQ(rtl_test::run_equivalence<rtl_model::pipelined_model>(s, 3000, seed), 0U);
  EXPECT_EQ(rtl_test::run_equivalence<rtl_model::serial_model>(s, 1000, seed), 0U);
  // The same inputs and constants: which bits do they reach (so the comparisons above compared
  // set bits, not only zeros)?
  std::mt19937_64 g(seed);
  const auto k = rtl_test::constants(s, g);
  const fixed::heading_pipeline ref(s, k);
  std::uint8_t seen = 0;
  for (int i = 0; i < 3000; ++i) seen |= ref.run(rtl_test::input(s, g)).status;
  EXPECT_NE(seen & 0x40, 0) << s.name << ": " << fixed::status_text(seen);
  // and a clip bit (16-bit and wider specs: level) or a weak field (12-bit specs).
  EXPECT_NE(seen & 0x17, 0) << s.name << ": " << fixed::status_text(seen);
}

INSTANTIATE_TEST_SUITE_P(Specs, RtlStatus,
                         ::testing::Values("default-16", "low-power-12", "precise-24", "dual-16",
                                           "accel-16", "accel-rot-12", "rounded-16"),
                         [](const auto& p) { return magfx::test_support::gtest_name(p.param); });

}  // namespace
