// vectors/generate: records per second of `magfx vectors` generation written to disk (10^6
// records of the default-16 random set: 22 hex files and their SHA-256), against the baseline
// vectors/compute-only (the same records generated and computed in one thread, nothing written).
// Wall-clock time: generate() computes the next chunk on a second thread while it writes.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>

#include "magfx/analysis/spec_json.hpp"
#include "magfx/vectors/generate.hpp"
#include "magfx/vectors/reading_synthesis.hpp"

namespace {

using namespace magfx;
constexpr std::uint64_t records = 1000000;

vectors::generate_options bench_options(const std::string& scenario, const std::string& dir) {
  vectors::generate_options o;
  o.spec = analysis::load_spec("default-16");
  o.constants = vectors::default_constants(o.spec);
  o.scenario = scenario;
  o.count = records;
  o.seed = 1;
  o.out_dir = dir;
  o.force = true;  // every iteration replaces the last one's set
  o.command_line = "bench";
  return o;
}

void generate_case(benchmark::State& state, const std::string& scenario) {
  const auto dir = (std::filesystem::temp_directory_path() / "magfx_bench_vectors").string();
  const vectors::generate_options o = bench_options(scenario, dir);
  std::uint64_t bytes = 0;
  for (auto _ : state) {
    const vectors::generate_result r = vectors::generate(o);
    benchmark::DoNotOptimize(r.files.size());
    bytes = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir)) bytes += e.file_size();
  }
  state.counters["records_per_s"] =
      benchmark::Counter(static_cast<double>(records) * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate);
  state.counters["MB_written"] = static_cast<double>(bytes) / 1e6;
  std::filesystem::remove_all(dir);
}

void BM_vectors_generate(benchmark::State& state) {
  generate_case(state, "random");
}
void BM_vectors_generate_atan2(benchmark::State& state) {
  generate_case(state, "cordic-atan2");
}

/// Baseline: the same records made and computed, nothing formatted or written.
void BM_vectors_compute_only(benchmark::State& state) {
  const vectors::generate_options o = bench_options("random", "");
  const vectors::block_params bp{o.spec, o.constants, 8};
  const auto blk = vectors::make_block("pipeline", bp);
  const auto sc = vectors::make_scenario("random", bp, *blk, 1, nullptr);
  const std::size_t width = blk->inputs().size() + blk->outputs().size();
  constexpr std::uint64_t chunk = 4096;
  std::vector<std::int64_t> rows(chunk * width);
  for (auto _ : state) {
    for (std::uint64_t k0 = 0; k0 < records; k0 += chunk) {
      const std::uint64_t n = std::min(chunk, records - k0);
      for (std::uint64_t r = 0; r < n; ++r) sc->inputs(k0 + r, records, rows.data() + r * width);
      blk->compute_rows(rows.data(), n, width);
      benchmark::DoNotOptimize(rows.data());
    }
  }
  state.counters["records_per_s"] =
      benchmark::Counter(static_cast<double>(records) * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate);
}

}  // namespace

BENCHMARK(BM_vectors_compute_only)
    ->Name("vectors/compute-only")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);
BENCHMARK(BM_vectors_generate)
    ->Name("vectors/generate")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);
BENCHMARK(BM_vectors_generate_atan2)
    ->Name("vectors/generate/cordic-atan2")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);
