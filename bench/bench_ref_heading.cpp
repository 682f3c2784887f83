// Benchmarks of the reference heading path per sample: "ref/heading" (the stages called directly)
// and "ref/pipeline" (the same through heading_pipeline, with its stage struct).
#include <benchmark/benchmark.h>

#include <vector>

#include "magfx/ref/heading.hpp"
#include "magfx/ref/heading_pipeline.hpp"
#include "magfx/ref/simulator.hpp"
#include "magfx/ref/tilt.hpp"

namespace {
using namespace magfx::ref;

struct Data {
  std::vector<vec3> raw;
  std::vector<attitude_angles> attitude;
  pipeline_config config;
};

// 10^4 samples of a random 16-bit sensor over uniform random rotations (fixed seed).
const Data& data() {
  static const Data d = [] {
    const earth_field earth{50.0, 60.0, 3.0};
    sensor_simulator sim(earth, random_sensor(random_sensor_spec{}, earth, 1), 2);
    const sim_run run = sim.run(random_rotations(10000, 3));
    Data out;
    for (const sim_sample& s : run.samples) {
      out.raw.push_back(s.raw);
      out.attitude.push_back(s.truth.attitude);
    }
    out.config.calibration = run.calibration;
    out.config.deviation = {0.5, -1.0, 0.7, 0.2, -0.3};
    out.config.declination_deg = earth.declination_deg;
    return out;
  }();
  return d;
}

void ref_heading(benchmark::State& state) {
  const Data& d = data();
  const sensor_calibration& cal = d.config.calibration;
  const deviation_model& dev = d.config.deviation;
  for (auto _ : state) {
    for (std::size_t i = 0; i < d.raw.size(); ++i) {
      const double ck = heading_deg(tilt_compensate(cal.apply(d.raw[i]), d.attitude[i]));
      benchmark::DoNotOptimize(dev.apply(ck));
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(d.raw.size()));
}
BENCHMARK(ref_heading)->Name("ref/heading");

void ref_pipeline(benchmark::State& state) {
  const Data& d = data();
  const heading_pipeline p(d.config);
  for (auto _ : state) {
    for (std::size_t i = 0; i < d.raw.size(); ++i) {
      stage_outputs s = p.run(d.raw[i], d.attitude[i]);
      benchmark::DoNotOptimize(s);
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(d.raw.size()));
}
BENCHMARK(ref_pipeline)->Name("ref/pipeline");

}  // namespace
