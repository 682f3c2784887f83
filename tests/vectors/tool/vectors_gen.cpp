// A minimal vectors generator for the cross-compiler determinism check (tests/vectors/
// determinism.sh): the `magfx vectors` command line (apps/magfx) and generator with the default
// constants, built from vectors/src without Eigen, the rtl-model or the error budget.
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "magfx/vectors/generate.hpp"
#include "vectors_options.hpp"

int main(int argc, char** argv) {
  try {
    const auto parsed = magfx::app::parse_vectors_args({argv + 1, argv + argc});
    if (!parsed) return 0;
    const magfx::vectors::vectors_args& a = *parsed;
    if (!a.calib.empty() || a.scenario == "replay") {
      std::fputs("vectors_gen: --calib and replay need magfx::ref; use magfx vectors\n", stderr);
      return 2;
    }
    const magfx::vectors::generate_result r =
        magfx::vectors::generate(magfx::vectors::options_with_defaults(a));
    std::printf("vectors_gen: %llu records, %zu files\n", static_cast<unsigned long long>(r.count),
                r.files.size());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vectors_gen: error: %s\n", e.what());
    return 1;
  }
}
