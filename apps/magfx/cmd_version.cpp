// magfx version: prints the library version.
#include <cstdio>

namespace magfx::app {
int cmd_version(int, char**) {
  std::puts("magfx " MAGFX_VERSION);
  return 0;
}
}  // namespace magfx::app
