// Simulation speed of the cycle-accurate rtl-model (simulated samples per second) against the
// bit-exact fixed/ pipeline on the same inputs in the same run (the baseline).
#include <benchmark/benchmark.h>

#include <cstdint>
#include <random>
#include <vector>

#include "magfx/analysis/quantise.hpp"
#include "magfx/analysis/spec_json.hpp"
#include "magfx/fixed/heading_pipeline.hpp"
#include "magfx/rtl_model/pipelined.hpp"
#include "magfx/rtl_model/serial.hpp"

namespace {

using namespace magfx;

constexpr std::size_t batch = 4096;  // distinct inputs cycled through

struct setup {
  fixed::pipeline_spec spec;
  fixed::pipeline_constants k;
  std::vector<fixed::pipeline_input> in;
};

const setup& default16() {
  static const setup s = [] {
    setup r;
    r.spec = analysis::load_spec("default-16");
    r.k = analysis::quantise(r.spec, {});
    std::mt19937_64 g(2026);
    std::uniform_int_distribution<std::int64_t> mag(-32768, 32767);
    for (std::size_t i = 0; i < batch; ++i) {
      fixed::pipeline_input x;
      for (auto& v : x.mag[0]) v = mag(g);
      x.pitch = g() & 0xFFFFU;
      x.roll = g() & 0xFFFFU;
      r.in.push_back(x);
    }
    return r;
  }();
  return s;
}

// Offers a sample whenever the model is ready; counts results (samples simulated).
template <class Model>
void bench_model(benchmark::State& state) {
  const setup& s = default16();
  Model m(s.spec, s.k);
  std::size_t next = 0;
  std::int64_t done = 0;
  std::uint64_t sink = 0;
  for (auto _ : state) {
    if (m.step({true, s.in[next]})) next = (next + 1) % batch;
    if (m.output().valid) {
      sink += m.output().stages->heading;
      ++done;
    }
  }
  benchmark::DoNotOptimize(sink);
  state.SetItemsProcessed(done);
  state.counters["clocks_per_sample"] =
      done ? static_cast<double>(state.iterations()) / static_cast<double>(done) : 0.0;
}

void rtl_pipelined(benchmark::State& state) {
  bench_model<rtl_model::pipelined_model>(state);
}
void rtl_serial(benchmark::State& state) {
  bench_model<rtl_model::serial_model>(state);
}

void rtl_baseline_fixed(benchmark::State& state) {
  const setup& s = default16();
  const fixed::heading_pipeline p(s.spec, s.k);
  std::size_t next = 0;
  std::uint64_t sink = 0;
  for (auto _ : state) {
    sink += p.run(s.in[next]).heading;
    next = (next + 1) % batch;
  }
  benchmark::DoNotOptimize(sink);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

}  // namespace

BENCHMARK(rtl_baseline_fixed)->Name("rtl/baseline/fixed-default-16");
BENCHMARK(rtl_pipelined)->Name("rtl/pipelined/default-16");
BENCHMARK(rtl_serial)->Name("rtl/serial/default-16");
