// magfx vectors: golden test vectors ($readmemh files + manifest.json) for RTL testbenches.
#include <cstdio>
#include <string>
#include <vector>

#include "vectors_options.hpp"

namespace magfx::app {

int cmd_vectors(int argc, char** argv) {
  const auto a = parse_vectors_args(std::vector<std::string>(argv + 1, argv + argc));
  if (!a) return 0;
  std::string report;
  vectors::run_vectors(*a, &report);
  std::fputs(report.c_str(), stdout);
  return 0;
}

}  // namespace magfx::app
