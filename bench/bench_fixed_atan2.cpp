// Throughput of the bit-exact CORDIC atan2 (batch and scalar) against std::atan2 on the same
// pre-generated 16-bit input pairs, the batch on every SIMD path (label). Claims are ratios to
// fixed/atan2/std in the same run.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "bench_loop.hpp"
#include "bench_simd.hpp"
#include "magfx/fixed/cordic_atan2.hpp"

namespace {

constexpr std::size_t pairs = 4096;

struct inputs {
  std::vector<std::int32_t> y, x;
  std::vector<double> yd, xd;  // the same pairs as doubles (conversion outside the timed loop)
  inputs() {
    std::mt19937 gen(12345);  // fixed seed: every run times the same data
    std::uniform_int_distribution<std::int32_t> d(-32768, 32767);
    for (std::size_t k = 0; k < pairs; ++k) {
      y.push_back(d(gen));
      x.push_back(d(gen));
      yd.push_back(y.back());
      xd.push_back(x.back());
    }
  }
};

const inputs& data() {
  static const inputs in;
  return in;
}

void bm_std(benchmark::State& state) {
  const auto& in = data();
  std::vector<double> out(pairs);
  magfx::bench::time_batch(state, out, pairs, [&] {
    for (std::size_t k = 0; k < pairs; ++k) out[k] = std::atan2(in.yd[k], in.xd[k]);
  });
}

void bm_cordic16(benchmark::State& state) {
  const auto& in = data();
  const magfx::fixed::cordic_atan2 atan2{magfx::fixed::cordic_atan2_config::sized(16, 16)};
  std::vector<std::uint32_t> out(pairs);
  magfx::bench::time_batch(state, out, pairs, [&] { atan2.batch(in.y, in.x, out); });
}

// The scalar angle (cordic_atan2::angle: the rounding test, micro-rotations only near a rounding
// boundary) and, "_iterated", operator() (every micro-rotation, and the magnitude).
void bm_cordic16_scalar(benchmark::State& state, bool iterated) {
  const auto& in = data();
  const magfx::fixed::cordic_atan2 atan2{magfx::fixed::cordic_atan2_config::sized(16, 16)};
  std::vector<std::uint32_t> out(pairs);
  magfx::bench::time_batch(state, out, pairs, [&] {
    if (iterated)
      for (std::size_t k = 0; k < pairs; ++k)
        out[k] = static_cast<std::uint32_t>(atan2(in.y[k], in.x[k]).angle);
    else
      for (std::size_t k = 0; k < pairs; ++k)
        out[k] = static_cast<std::uint32_t>(atan2.angle(in.y[k], in.x[k]));
  });
}

}  // namespace

BENCHMARK(bm_std)->Name("fixed/atan2/std");
const bool cordic16_registered =
    magfx::bench::register_simd_cases("fixed/atan2/cordic16", bm_cordic16);
BENCHMARK_CAPTURE(bm_cordic16_scalar, angle, false)->Name("fixed/atan2/cordic16_scalar");
BENCHMARK_CAPTURE(bm_cordic16_scalar, iterated, true)->Name("fixed/atan2/cordic16_scalar_iterated");
