// The timed loop of the batch throughput benchmarks: one step per iteration, its output kept from
// the optimiser and written out to memory, `items` items counted per iteration.
#pragma once

#include <benchmark/benchmark.h>

#include <cstddef>
#include <cstdint>

namespace magfx::bench {

/// Times `step` (which fills `out`), counting `items` items per call.
template <class Out, class Step>
void time_batch(benchmark::State& state, Out& out, std::size_t items, Step&& step) {
  for (auto _ : state) {
    step();
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(items));
}

}  // namespace magfx::bench
