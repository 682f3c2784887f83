// Registration of the cases that run on a SIMD dispatch path (simd_path.hpp): the case under its
// own name on the active path, plus one copy per path this CPU supports ("<name>@sse2", ...), so
// one run compares the paths. Each reports its path as its label.
#pragma once

#include <benchmark/benchmark.h>

#include <string>
#include <utility>

#include "magfx/fixed/simd_path.hpp"

namespace magfx::bench {

/// Registers `name` (active path) and `name@<path>` for every supported path; fn(state) is the
/// case body. Returns true (for a namespace-scope `const bool` that runs it at start-up).
template <class Fn>
bool register_simd_cases(const std::string& name, Fn fn) {
  benchmark::RegisterBenchmark(name.c_str(), [fn](benchmark::State& state) {
    state.SetLabel(fixed::simd_path_name(fixed::active_simd_path()));
    fn(state);
  });
  for (const fixed::simd_path p : fixed::all_simd_paths) {
    if (!fixed::simd_path_supported(p)) continue;
    const std::string path_name = std::string(name) + "@" + fixed::simd_path_name(p);
    benchmark::RegisterBenchmark(path_name.c_str(), [fn, p](benchmark::State& state) {
      const fixed::simd_path before = fixed::active_simd_path();
      fixed::set_simd_path(p);
      state.SetLabel(fixed::simd_path_name(p));
      fn(state);
      fixed::set_simd_path(before);
    });
  }
  return true;
}

}  // namespace magfx::bench
