// heading_pipeline::run_batch against run(), field for field with ==, with and without the
// memoised sin/cos tables, and cordic_rotate::sincos_batch against sincos(): random samples per
// shipped spec (plus a dual-sensor and an accelerometer variant), the extremes of every input
// width, odd block sizes.
#include <gtest/gtest.h>

#include <cstdint>
#include <ostream>
#include <random>
#include <string>
#include <vector>

#include "fixed_test_support.hpp"
#include "magfx/analysis/quantise.hpp"
#include "magfx/analysis/spec_json.hpp"
#include "magfx/fixed/cordic_rotate.hpp"
#include "magfx/fixed/heading_pipeline.hpp"
#include "magfx/fixed/telemetry.hpp"
#include "pipeline_test_inputs.hpp"
#include "support/seed.hpp"
#include "support/test_name.hpp"

namespace {

using namespace magfx;
using fixed::heading_pipeline;
using fixed::pipeline_input;
using fixed::pipeline_stages;
using fixed::test::random_constants;
using fixed::test::random_input;

struct variant {
  std::string spec;
  int sensors;
  bool accelerometer;
};

std::string variant_label(const variant& v) {
  return v.spec + (v.sensors == 2 ? "_dual" : "") + (v.accelerometer ? "_accel" : "");
}

// gtest prints a parameter without a printer as its bytes (here a std::string's pointer), which
// ctest puts into the test's name: the label instead keeps the names readable and stable.
void PrintTo(const variant& v, std::ostream* os) {
  *os << variant_label(v);
}

std::string variant_name(const ::testing::TestParamInfo<variant>& info) {
  return magfx::test_support::gtest_name(variant_label(info.param));
}

fixed::pipeline_spec load_variant(const variant& v) {
  auto spec = analysis::load_spec(v.spec);
  spec.sensors = v.sensors;
  if (v.accelerometer) spec.attitude = fixed::attitude_source::accelerometer;
  return spec;
}

class PipelineBatch : public ::testing::TestWithParam<variant> {};

TEST_P(PipelineBatch, run_batch_equals_run_on_every_stage) {
  const auto spec = load_variant(GetParam());
  const std::uint64_t seed =
      magfx::test_support::test_seed(20261213, "run_batch_equals_run_on_every_stage");
  std::mt19937_64 rng(seed);
  const auto constants = random_constants(spec, rng);
  // want: run() with every sin/cos by its micro-rotations; both forms of both models must match.
  const heading_pipeline cordic(spec, constants, fixed::pipeline_options{false});
  const heading_pipeline memo(spec, constants);
  constexpr std::size_t count = 100000;
  std::vector<pipeline_input> in(count);
  for (auto& x : in) x = random_input(spec, rng);
  for (const heading_pipeline* p : {&cordic, &memo}) {
    const char* form = p == &cordic ? "micro-rotations" : "memoised sin/cos";
    std::vector<pipeline_stages> out(count);
    std::vector<std::uint64_t> headings(count);
    p->run_batch(in, out);
    p->run_batch(in, headings);
    std::size_t bad = 0;
    for (std::size_t k = 0; k < count; ++k) {
      const pipeline_stages want = cordic.run(in[k]);
      const pipeline_stages got = p->run(in[k]);
      if (!(out[k] == want) || !(got == want) || headings[k] != want.heading) {
        if (++bad <= 5)
          ADD_FAILURE() << form << ", sample " << k << ": heading batch " << out[k].heading
                        << ", run " << got.heading << ", headings-only " << headings[k] << " vs "
                        << want.heading << "; level " << out[k].level_x << "," << out[k].level_y
                        << " vs " << want.level_x << "," << want.level_y;
      }
    }
    EXPECT_EQ(bad, 0U) << form << ": of " << count << " samples, seed " << seed;
  }
}

TEST_P(PipelineBatch, sincos_tables_are_used_exactly_where_they_fit) {
  const auto spec = load_variant(GetParam());
  const auto k = analysis::quantise(spec, {});
  const heading_pipeline memo(spec, k), cordic(spec, k, fixed::pipeline_options{false});
  EXPECT_EQ(memo.tilt_sincos_table() != nullptr,
            spec.tilt == fixed::tilt_form::eq5_sincos && spec.attitude_bits <= 16);
  EXPECT_EQ(memo.deviation_sincos_table() != nullptr, spec.deviation && spec.heading_bits <= 16);
  EXPECT_EQ(cordic.tilt_sincos_table(), nullptr);
  EXPECT_EQ(cordic.deviation_sincos_table(), nullptr);
  const heading_pipeline copy = memo;  // copies share the tables
  EXPECT_EQ(copy.tilt_sincos_table(), memo.tilt_sincos_table());
}

TEST_P(PipelineBatch, run_batch_equals_run_for_odd_block_sizes) {
  const auto spec = load_variant(GetParam());
  const std::uint64_t seed =
      magfx::test_support::test_seed(77, "run_batch_equals_run_for_odd_block_sizes");
  std::mt19937_64 rng(seed);
  const heading_pipeline p(spec, random_constants(spec, rng));
  for (const std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{7}, std::size_t{63},
                              std::size_t{64}, std::size_t{65}, std::size_t{1000}}) {
    std::vector<pipeline_input> in(n);
    for (auto& x : in) x = random_input(spec, rng);
    std::vector<pipeline_stages> out(n);
    std::vector<std::uint64_t> headings(n);
    p.run_batch(in, out);
    p.run_batch(in, headings);
    for (std::size_t k = 0; k < n; ++k) {
      const pipeline_stages want = p.run(in[k]);
      ASSERT_TRUE(out[k] == want) << "block size " << n << ", sample " << k << ", seed " << seed;
      ASSERT_EQ(headings[k], want.heading) << "block size " << n << ", sample " << k;
    }
  }
}

TEST_P(PipelineBatch, run_batch_equals_run_on_input_extremes) {
  // Every combination of extreme field components (min, max, 0) with extreme angles: the
  // calibrated and level formats saturate here, and the heading CORDIC sees its widest inputs.
  const auto spec = load_variant(GetParam());
  const std::uint64_t seed =
      magfx::test_support::test_seed(5, "run_batch_equals_run_on_input_extremes");
  std::mt19937_64 rng(seed);
  const heading_pipeline p(spec, random_constants(spec, rng));
  const std::int64_t lim = std::int64_t{1} << (spec.mag_bits - 1);
  const std::int64_t alim = std::int64_t{1} << (spec.accel_bits - 1);
  const std::uint64_t amask = (std::uint64_t{1} << spec.attitude_bits) - 1U;
  const std::int64_t vals[] = {-lim, lim - 1, 0};
  const std::int64_t avals[] = {-alim, alim - 1, 0};
  const std::uint64_t angs[] = {0, amask, amask / 8, amask / 4 + 1, amask / 2 + 1};
  std::vector<pipeline_input> in;
  for (const auto x : vals)
    for (const auto y : vals)
      for (const auto z : vals)
        for (const auto pa : angs)
          for (const auto ra : angs) {
            pipeline_input s;
            s.mag[0] = {x, y, z};
            if (spec.sensors == 2) s.mag[1] = {y, z, x};
            if (spec.attitude == fixed::attitude_source::angles) {
              s.pitch = pa;
              s.roll = ra;
            } else {
              s.accel = {avals[pa % 3], avals[ra % 3], avals[(pa + ra) % 3]};
            }
            in.push_back(s);
          }
  std::vector<pipeline_stages> out(in.size());
  p.run_batch(in, out);
  for (std::size_t k = 0; k < in.size(); ++k)
    ASSERT_TRUE(out[k] == p.run(in[k])) << "extreme sample " << k;
}

TEST_P(PipelineBatch, run_batch_rejects_out_of_range_input_like_run) {
  const auto spec = load_variant(GetParam());
  const heading_pipeline p(spec, analysis::quantise(spec, {}));
  std::vector<pipeline_input> in(70);
  in[66].mag[0][1] = std::int64_t{1} << (spec.mag_bits - 1);  // one above the maximum
  std::string want;
  try {
    (void)p.run(in[66]);
  } catch (const std::out_of_range& e) {
    want = e.what();
  }
  ASSERT_FALSE(want.empty());
  std::vector<pipeline_stages> out(in.size());
  try {
    p.run_batch(in, out);
    FAIL() << "run_batch accepted mag[0][1] = 2^(mag_bits-1)";
  } catch (const std::out_of_range& e) {
    EXPECT_EQ(std::string(e.what()), want);
  }
  std::vector<pipeline_stages> short_out(3);
  EXPECT_THROW(p.run_batch(in, short_out), std::invalid_argument);
}

INSTANTIATE_TEST_SUITE_P(
    Specs, PipelineBatch,
    ::testing::Values(variant{"default-16", 1, false}, variant{"low-power-12", 1, false},
                      variant{"precise-24", 1, false}, variant{"default-16", 2, false},
                      variant{"default-16", 1, true}, variant{"low-power-12", 2, true},
                      // The mode matrix: every rounding and overflow mode in narrow formats that
                      // clip, so run_batch's status bits are exercised.
                      variant{"modes/m0", 1, false}, variant{"modes/m1", 1, false},
                      variant{"modes/m2", 1, false}, variant{"modes/m3", 1, false},
                      variant{"modes/m4", 1, false}, variant{"modes/m5", 1, false}),
    variant_name);

// With telemetry attached, run_batch observes every requantisation as run() does:
// the same counts, saturations, wraps and ranges per site, on specs whose formats clip.
TEST(PipelineBatchTelemetry, run_batch_records_the_same_telemetry_as_run) {
  for (const char* name : {"default-16", "modes/m0", "modes/m3", "modes/m5"}) {
    const auto spec = analysis::load_spec(name);
    std::mt19937_64 rng(20261223);
    const auto constants = random_constants(spec, rng);
    std::vector<pipeline_input> in(5003);
    for (auto& x : in) x = random_input(spec, rng);
    fixed::overflow_telemetry by_run, by_batch;
    heading_pipeline scalar(spec, constants), batch(spec, constants);
    scalar.attach_telemetry(&by_run);
    batch.attach_telemetry(&by_batch);
    std::vector<pipeline_stages> out(in.size());
    batch.run_batch(in, out);
    std::size_t bad = 0;
    for (std::size_t k = 0; k < in.size(); ++k) bad += out[k] == scalar.run(in[k]) ? 0U : 1U;
    EXPECT_EQ(bad, 0U) << name;
    std::uint64_t out_of_range = 0, observed = 0;
    for (const char* site : {"calibrated", "tilt.trig_product", "level"}) {
      const fixed::overflow_site* a = by_run.find(site);
      const fixed::overflow_site* b = by_batch.find(site);
      ASSERT_NE(a, nullptr) << name << " " << site;
      ASSERT_NE(b, nullptr) << name << " " << site;
      EXPECT_EQ(b->samples, a->samples) << name << " " << site;
      observed += a->samples;  // a site the spec's tilt form does not use stays at 0
      EXPECT_EQ(b->saturations, a->saturations) << name << " " << site;
      EXPECT_EQ(b->wraps, a->wraps) << name << " " << site;
      EXPECT_TRUE(b->min_seen == a->min_seen && b->max_seen == a->max_seen) << name << " " << site;
      out_of_range += a->saturations + a->wraps;
    }
    EXPECT_GE(observed, 2 * in.size()) << name;
    if (std::string(name) != "default-16") {
      EXPECT_GT(out_of_range, 0U) << name << " never clips";
    }
  }
}

/// A rotation unit's configuration: vector bits B, angle bits W, n iterations, guard bits G, Ga.
fixed::cordic_rotate_config rotate_cfg(int b, int w, int n, int g, int ga) {
  fixed::cordic_rotate_config c;
  c.vector_bits = b;
  c.angle_bits = w;
  c.iterations = n;
  c.xy_guard_bits = g;
  c.angle_guard_bits = ga;
  return c;
}

TEST(SincosBatch, sincos_batch_equals_sincos_on_every_16_bit_angle) {
  // A sized unit and default-16's tilt and deviation units (int32 lanes), and one whose angle
  // register needs 33 bits (int64 lanes).
  for (const auto& cfg :
       {fixed::cordic_rotate_config::sized(16, 16), rotate_cfg(20, 16, 22, 10, 14),
        rotate_cfg(18, 16, 20, 5, 6), rotate_cfg(20, 16, 22, 6, 17)}) {
    const int bits = cfg.vector_bits;
    const fixed::cordic_rotate unit(cfg);
    EXPECT_EQ(unit.sincos_batch_uses_int32(), cfg.angle_guard_bits != 17);
    std::vector<std::uint64_t> a(std::size_t{1} << 16);
    for (std::size_t k = 0; k < a.size(); ++k) a[k] = k;
    std::vector<std::int64_t> c(a.size()), s(a.size());
    unit.sincos_batch(a, c, s);
    for (std::size_t k = 0; k < a.size(); ++k) {
      const auto want = unit.sincos(a[k]);
      ASSERT_EQ(c[k], want.x) << "vector_bits " << bits << " angle " << k;
      ASSERT_EQ(s[k], want.y) << "vector_bits " << bits << " angle " << k;
    }
  }
}

TEST(SincosBatch, sincos_batch_equals_sincos_on_random_wide_angles) {
  const std::uint64_t seed =
      magfx::test_support::test_seed(99, "sincos_batch_equals_sincos_on_random_wide_angles");
  std::mt19937_64 rng(seed);
  // precise-24's tilt (int64 lanes: W + Ga = 34) and deviation units, a 30-bit angle with
  // W + Ga = 32 (int32), a 40-bit angle (int64).
  for (const auto& cfg : {rotate_cfg(26, 24, 28, 4, 10), rotate_cfg(24, 24, 26, 6, 6),
                          rotate_cfg(14, 30, 18, 4, 2), rotate_cfg(16, 40, 20, 4, 0)}) {
    const int b = cfg.vector_bits, w = cfg.angle_bits;
    const fixed::cordic_rotate unit(cfg);
    std::vector<std::uint64_t> a(20001);
    for (auto& x : a) x = rng() & ((std::uint64_t{1} << w) - 1U);
    std::vector<std::int64_t> c(a.size()), s(a.size());
    unit.sincos_batch(a, c, s);
    for (std::size_t k = 0; k < a.size(); ++k) {
      const auto want = unit.sincos(a[k]);
      ASSERT_EQ(c[k], want.x) << "B " << b << " W " << w << " angle " << a[k] << " seed " << seed;
      ASSERT_EQ(s[k], want.y) << "B " << b << " W " << w << " angle " << a[k] << " seed " << seed;
    }
  }
  const fixed::cordic_rotate unit(fixed::cordic_rotate_config::sized(16, 16));
  std::vector<std::uint64_t> a(3);
  std::vector<std::int64_t> c(3), s(2);
  EXPECT_THROW(unit.sincos_batch(a, c, s), std::invalid_argument);
}

}  // namespace
