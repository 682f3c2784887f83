// int64_lanes (run_batch's lanes arithmetic) against the scalar rules lane by lane with ==, on
// every SIMD path this CPU supports: requantize (every rounding and overflow mode, shifts 0..62,
// widths 1..63, values near the rails and at random), less and not_equal. The pipeline comparisons
// of unit_simd_paths.cpp reach the lanes path only with the shipped specs' modes; this covers the
// rest.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "magfx/fixed/int64_lanes.hpp"
#include "magfx/fixed/qformat.hpp"
#include "support/seed.hpp"

namespace {

using namespace magfx::fixed;

/// Counts the lanes of `v` where int64_lanes<P> differs from the scalar rules.
template <simd_path P>
std::size_t lanes_mismatches(const std::vector<std::int64_t>& v, int shift, const qformat& to) {
  using L = detail::int64_lanes<P>;
  using S = typename L::S;
  const auto t = detail::lanes_shift::of(shift, to.round);
  std::size_t bad = 0;
  for (std::size_t j = 0; j + L::width <= v.size(); j += L::width) {
    S x, y, clipped{}, lt, ne;
    L::load(x, &v[j]);
    L::load(y, &v[v.size() - j - L::width]);
    L::less(lt, x, y);
    L::not_equal(ne, x, y);
    L::requantize(x, t, to, clipped);
    for (std::size_t k = 0; k < L::width; ++k) {
      bool c = false;
      const std::int64_t want = detail::requantize_int64(v[j + k], shift, to, nullptr, &c);
      const std::int64_t a = v[j + k], b = v[v.size() - j - L::width + k];
      bad += x[k] != want || (clipped[k] != 0) != c || (lt[k] != 0) != (a < b) ||
                     (ne[k] != 0) != (a != b) || (lt[k] != 0 && lt[k] != -1)
                 ? 1U
                 : 0U;
    }
  }
  return bad;
}

TEST(Int64Lanes, requantize_less_and_not_equal_equal_the_scalar_rules_on_every_path) {
  std::mt19937_64 rng(magfx::test_support::test_seed(20261223, "int64_lanes"));
  std::vector<std::int64_t> v;
  for (int e = 0; e < 63; ++e)
    for (const std::int64_t d : {-2, -1, 0, 1, 2}) {
      const std::int64_t p = std::int64_t{1} << e;
      v.push_back(p + d);
      v.push_back(-p + d);
    }
  v.push_back(INT64_MIN);
  v.push_back(INT64_MAX);
  while (v.size() % 8 != 0 || v.size() < 2048) {
    const int bits = static_cast<int>(rng() % 62) + 1;
    v.push_back(static_cast<std::int64_t>(rng()) >> (64 - bits));
  }
  std::size_t checked = 0;
  for (const simd_path p : all_simd_paths) {
    if (!simd_path_supported(p)) continue;
    set_simd_path(p);
    for (const rounding r : all_roundings)
      for (const overflow o : all_overflows)
        for (int shift = 0; shift <= 62; shift += 3)
          for (const int width : {1, 2, 17, 30, 62, 63}) {
            const qformat to{width, 0, true, r, o};
            // Values whose shifted form stays below 2^62, as the int64 plan guarantees.
            std::vector<std::int64_t> in;
            for (const std::int64_t x : v)
              if ((x >> shift) > -(std::int64_t{1} << 61) && (x >> shift) < (std::int64_t{1} << 61))
                in.push_back(x);
            in.resize(in.size() / 8 * 8);
            std::size_t bad = 0;
            with_simd_path([&]<simd_path Q>() { bad = lanes_mismatches<Q>(in, shift, to); });
            EXPECT_EQ(bad, 0U) << simd_path_name(p) << " shift " << shift << " width " << width
                               << " rounding " << static_cast<int>(r) << " overflow "
                               << static_cast<int>(o);
            checked += in.size();
          }
  }
  set_simd_path(widest_simd_path());
  EXPECT_GT(checked, 0U);
}

}  // namespace
