// The pipelined model's micro-rotations run as vector lanes on the SIMD path chosen at
// construction (fixed/simd_path.hpp). On every path this CPU supports, every shipped spec and
// variant, with idle clocks among the offers (lanes whose stage holds no sample keep their
// registers), every output equals heading_pipeline::run() on every field (==).
#include <cstdint>
#include <cstdio>
#include <deque>
#include <random>
#include <string>

#include "magfx/fixed/simd_path.hpp"
#include "magfx/rtl_model/pipelined.hpp"
#include "rtl_test_support.hpp"
#include "support/seed.hpp"
#include "support/test_name.hpp"

namespace {

using namespace magfx;

/// Mismatching outputs of `count` samples through a pipelined model built on path p, offered on
/// 3 clocks of 4 at random.
std::uint64_t mismatches_on_path(fixed::simd_path p, const fixed::pipeline_spec& s,
                                 std::uint64_t count, std::uint64_t seed) {
  fixed::set_simd_path(p);
  std::mt19937_64 g(seed);
  const auto k = rtl_test::constants(s, g);
  rtl_model::pipelined_model m(s, k);
  const fixed::heading_pipeline ref(s, k);
  std::deque<fixed::pipeline_stages> expect;
  std::uint64_t offered = 0, received = 0, bad = 0;
  fixed::pipeline_input next = rtl_test::input(s, g);
  while (received < count) {
    const bool offer = offered < count && g() % 4 != 0;
    if (m.step({offer, next})) {
      expect.push_back(ref.run(next));
      ++offered;
      next = rtl_test::input(s, g);
    }
    if (!m.output().valid) continue;
    if (expect.empty()) return bad + 1;  // a result with nothing in flight
    if (!(*m.output().stages == expect.front()) && ++bad <= 3)
      ADD_FAILURE() << s.name << " " << fixed::simd_path_name(p) << ": sample " << received
                    << " heading " << m.output().stages->heading << " expected "
                    << expect.front().heading;
    expect.pop_front();
    ++received;
  }
  return bad;
}

class SimdPaths : public ::testing::TestWithParam<std::string> {};

TEST_P(SimdPaths, every_supported_path_equals_fixed_pipeline_with_idle_clocks) {
  const auto s = rtl_test::spec(GetParam());
  const fixed::simd_path before = fixed::active_simd_path();
  const std::uint64_t seed = test_support::test_seed(0x5eed0003, "simd paths");
  int paths = 0;
  for (const fixed::simd_path p : fixed::all_simd_paths) {
    if (!fixed::simd_path_supported(p)) continue;
    ++paths;
    EXPECT_EQ(mismatches_on_path(p, s, 20000, seed), 0U) << fixed::simd_path_name(p);
  }
  fixed::set_simd_path(before);
  std::printf("%s: %d paths\n", s.name.c_str(), paths);
  EXPECT_GE(paths, 1);
}

INSTANTIATE_TEST_SUITE_P(Specs, SimdPaths,
                         ::testing::Values("default-16", "low-power-12", "precise-24", "dual-16",
                                           "accel-16", "accel-rot-12"),
                         [](const auto& p) { return test_support::gtest_name(p.param); });

}  // namespace
