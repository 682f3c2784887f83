// magfx vectors: golden test vectors ($readmemh files + manifest.json) for RTL testbenches.
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "magfx/vectors/cli.hpp"

namespace magfx::app {

int cmd_vectors(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  const vectors::vectors_args a = vectors::parse_vectors_args(args);
  if (a.help) {
    std::cout << a.help_text << "\n";
    return 0;
  }
  std::string report;
  vectors::run_vectors(a, &report);
  std::fputs(report.c_str(), stdout);
  return 0;
}

}  // namespace magfx::app
