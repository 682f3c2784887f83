// magfx version: prints the library version.
#include <cstdio>

#include "options.hpp"

namespace magfx::app {
int cmd_version(int argc, char** argv) {
  // No options but --help: anything else is refused like in every command, not ignored.
  command_options opts("magfx version: print the magfx version");
  if (!opts.parse(argc, argv)) return 0;
  std::puts("magfx " MAGFX_VERSION);
  return 0;
}
}  // namespace magfx::app
