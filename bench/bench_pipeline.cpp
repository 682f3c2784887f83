// Benchmarks of the bit-exact pipeline: "fixed/pipeline/default-16" (run(), per sample) and its
// batch form ".../batch" (run_batch(), every stage) and ".../batch-headings", on the same sample
// set shape and count as "ref/pipeline" in bench_ref_heading.cpp (10^4 samples of a random 16-bit
// sensor over uniform random rotations, the same seeds), so all compare in one run. The
// ".../cordic" forms turn the sin/cos tables off (pipeline_options), every sin/cos then runs its
// micro-rotations: the same bits, the cost of the shortcut made visible. The batch forms run on
// every SIMD path ("...@avx2"; bench_simd.hpp) and name their path in the label.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "bench_loop.hpp"
#include "bench_simd.hpp"
#include "magfx/analysis/quantise.hpp"
#include "magfx/analysis/spec_json.hpp"
#include "magfx/fixed/binary_angle.hpp"
#include "magfx/fixed/heading_pipeline.hpp"
#include "magfx/ref/simulator.hpp"

namespace {
using namespace magfx;

struct fixed_data {
  std::vector<fixed::pipeline_input> inputs;
  fixed::pipeline_spec spec;
  fixed::pipeline_constants constants;
};

const fixed_data& data() {
  static const fixed_data d = [] {
    const ref::earth_field earth{50.0, 60.0, 3.0};
    ref::sensor_simulator sim(earth, ref::random_sensor(ref::random_sensor_spec{}, earth, 1), 2);
    const ref::sim_run run = sim.run(ref::random_rotations(10000, 3));
    fixed_data out;
    out.spec = analysis::load_spec("default-16");
    analysis::reference_constants rc;
    rc.calibration[0] = run.calibration;
    rc.deviation = {0.5, -1.0, 0.7, 0.2, -0.3};
    rc.declination_deg = earth.declination_deg;
    out.constants = analysis::quantise(out.spec, rc);
    for (const ref::sim_sample& s : run.samples) {
      fixed::pipeline_input in;
      for (int i = 0; i < 3; ++i) in.mag[0][static_cast<std::size_t>(i)] = std::llround(s.raw[i]);
      in.pitch = fixed::angle_from_degrees(s.truth.attitude.pitch * 57.29577951308232,
                                           out.spec.attitude_bits);
      in.roll = fixed::angle_from_degrees(s.truth.attitude.roll * 57.29577951308232,
                                          out.spec.attitude_bits);
      out.inputs.push_back(in);
    }
    return out;
  }();
  return d;
}

void fixed_pipeline_default16(benchmark::State& state, bool memoise) {
  const fixed_data& d = data();
  const fixed::heading_pipeline p(d.spec, d.constants, fixed::pipeline_options{memoise});
  for (auto _ : state) {
    for (const fixed::pipeline_input& in : d.inputs) {
      fixed::pipeline_stages st = p.run(in);
      benchmark::DoNotOptimize(st);
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(d.inputs.size()));
}
BENCHMARK_CAPTURE(fixed_pipeline_default16, memo, true)->Name("fixed/pipeline/default-16");
BENCHMARK_CAPTURE(fixed_pipeline_default16, cordic, false)
    ->Name("fixed/pipeline/default-16/cordic");

void fixed_pipeline_default16_batch(benchmark::State& state, bool memoise) {
  const fixed_data& d = data();
  const fixed::heading_pipeline p(d.spec, d.constants, fixed::pipeline_options{memoise});
  std::vector<fixed::pipeline_stages> out(d.inputs.size());
  bench::time_batch(state, out, d.inputs.size(), [&] { p.run_batch(d.inputs, out); });
}
const bool batch_registered =
    bench::register_simd_cases(
        "fixed/pipeline/default-16/batch",
        [](benchmark::State& s) { fixed_pipeline_default16_batch(s, true); }) &&
    bench::register_simd_cases("fixed/pipeline/default-16/batch-cordic", [](benchmark::State& s) {
      fixed_pipeline_default16_batch(s, false);
    });

void fixed_pipeline_default16_batch_headings(benchmark::State& state) {
  const fixed_data& d = data();
  const fixed::heading_pipeline p(d.spec, d.constants);
  std::vector<std::uint64_t> out(d.inputs.size());
  bench::time_batch(state, out, d.inputs.size(), [&] { p.run_batch(d.inputs, out); });
}
const bool batch_headings_registered = bench::register_simd_cases(
    "fixed/pipeline/default-16/batch-headings", fixed_pipeline_default16_batch_headings);

/// Construction (the shared sin/cos tables already cached), and the one-time cost of a table:
/// the tilt unit's 2^16 angles through its CORDIC.
void fixed_pipeline_default16_construct(benchmark::State& state, bool memoise) {
  const fixed_data& d = data();
  for (auto _ : state) {
    const fixed::heading_pipeline p(d.spec, d.constants, fixed::pipeline_options{memoise});
    benchmark::DoNotOptimize(&p);
  }
}
BENCHMARK_CAPTURE(fixed_pipeline_default16_construct, memo, true)
    ->Name("fixed/pipeline/default-16/construct")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(fixed_pipeline_default16_construct, cordic, false)
    ->Name("fixed/pipeline/default-16/construct-cordic")
    ->Unit(benchmark::kMicrosecond);

void fixed_sincos_table_build(benchmark::State& state) {
  const fixed_data& d = data();
  const fixed::heading_pipeline p(d.spec, d.constants);
  for (auto _ : state) {
    const fixed::sincos_table t(p.tilt_sincos_unit());
    benchmark::DoNotOptimize(&t);
  }
}
BENCHMARK(fixed_sincos_table_build)
    ->Name("fixed/sincos_table/default-16-tilt")
    ->Unit(benchmark::kMillisecond);

}  // namespace
