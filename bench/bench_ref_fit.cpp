// Benchmarks of the reference calibration fits on 10^4 simulated samples.
#include <benchmark/benchmark.h>

#include "magfx/ref/fit.hpp"
#include "magfx/ref/simulator.hpp"

namespace {

std::vector<magfx::ref::vec3> samples_1e4() {
  using namespace magfx::ref;
  const earth_field earth{50.0, 60.0, 0.0};
  sensor_simulator sim(earth, random_sensor(random_sensor_spec{}, earth, 1), 1);
  std::vector<vec3> raw;
  for (const auto& s : sim.run(random_rotations(10000, 2)).samples) raw.push_back(s.raw);
  return raw;
}

void fit_bench(benchmark::State& state, magfx::ref::fit_method method) {
  const auto raw = samples_1e4();
  for (auto _ : state) benchmark::DoNotOptimize(magfx::ref::fit(raw, method));
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(raw.size()));
}

// ref/six_parameter is the baseline the other two are compared with (same run).
void six(benchmark::State& s) {
  fit_bench(s, magfx::ref::fit_method::six_parameter);
}
void ellipsoid(benchmark::State& s) {
  fit_bench(s, magfx::ref::fit_method::ellipsoid);
}
void ellipsoid_lm(benchmark::State& s) {
  fit_bench(s, magfx::ref::fit_method::ellipsoid_lm);
}

}  // namespace

BENCHMARK(six)->Name("ref/fit_six_parameter")->Unit(benchmark::kMillisecond);
BENCHMARK(ellipsoid)->Name("ref/fit_ellipsoid")->Unit(benchmark::kMillisecond);
BENCHMARK(ellipsoid_lm)->Name("ref/fit_ellipsoid_lm")->Unit(benchmark::kMillisecond);
