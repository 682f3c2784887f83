// magfx vectors: golden test vectors ($readmemh files + manifest.json) for RTL testbenches.
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "progress.hpp"
#include "vectors_options.hpp"

namespace magfx::app {

int cmd_vectors(int argc, char** argv) {
  auto a = parse_vectors_args(std::vector<std::string>(argv + 1, argv + argc));
  if (!a) return 0;
  const std::vector<std::string> args(argv + 1, argv + argc);
  const bool asked = std::find(args.begin(), args.end(), "--progress") != args.end();
  if (auto line = progress_for("vectors", "records", asked))
    a->progress = [line](std::uint64_t done, std::uint64_t total) { (*line)(done, total); };
  std::string report;
  vectors::run_vectors(*a, &report);
  std::fputs(report.c_str(), stdout);
  return 0;
}

}  // namespace magfx::app
