// Benchmarks of the Q-format 3x3 matrix x vector against a plain double baseline (same run).
#include <benchmark/benchmark.h>

#include <array>
#include <cstdint>
#include <random>
#include <vector>

#include "magfx/fixed/matrix.hpp"

namespace mf = magfx::fixed;

namespace {

constexpr std::size_t batch = 1024;  // distinct inputs cycled through, so nothing is hoisted

struct inputs {
  std::vector<std::array<std::int64_t, 9>> m;
  std::vector<std::array<std::int64_t, 3>> x;
  std::vector<std::array<double, 9>> md;
  std::vector<std::array<double, 3>> xd;
};

const inputs& make_inputs() {
  static const inputs in = [] {
    inputs r;
    std::mt19937_64 rng(12345);
    std::uniform_int_distribution<std::int64_t> q16(-32768, 32767);
    for (std::size_t i = 0; i < batch; ++i) {
      std::array<std::int64_t, 9> m{};
      std::array<std::int64_t, 3> x{};
      std::array<double, 9> md{};
      std::array<double, 3> xd{};
      for (std::size_t k = 0; k < 9; ++k) {
        m[k] = q16(rng);
        md[k] = static_cast<double>(m[k]) / 16384.0;
      }
      for (std::size_t k = 0; k < 3; ++k) {
        x[k] = q16(rng);
        xd[k] = static_cast<double>(x[k]) / 32768.0;
      }
      r.m.push_back(m);
      r.x.push_back(x);
      r.md.push_back(md);
      r.xd.push_back(xd);
    }
    return r;
  }();
  return in;
}

// Q2.14 coefficients x Q1.15 vector -> Q3.13 output, full-precision accumulator, half_to_even,
// saturate: the calibration-matrix shape of the pipeline.
void bm_matvec3_q16(benchmark::State& state) {
  const inputs& in = make_inputs();
  const mf::mac_config cfg{{16, 14, true},
                           {16, 15, true},
                           {16, 13, true, mf::rounding::half_to_even, mf::overflow::saturate}};
  std::size_t i = 0;
  for (auto _ : state) {
    auto y = mf::matvec<3, 3>(in.m[i], in.x[i], cfg);
    benchmark::DoNotOptimize(y);
    i = (i + 1) % batch;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

void bm_matvec3_double(benchmark::State& state) {
  const inputs& in = make_inputs();
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& m = in.md[i];
    const auto& x = in.xd[i];
    std::array<double, 3> y{};
    for (std::size_t r = 0; r < 3; ++r) {
      y[r] = m[r * 3] * x[0] + m[r * 3 + 1] * x[1] + m[r * 3 + 2] * x[2];
    }
    benchmark::DoNotOptimize(y);
    i = (i + 1) % batch;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

}  // namespace

BENCHMARK(bm_matvec3_q16)->Name("fixed/matvec3/q16");
BENCHMARK(bm_matvec3_double)->Name("fixed/matvec3/double");
