// Build-time provenance (the macros come from vectors/CMakeLists.txt).
#include "provenance.hpp"

#ifndef MAGFX_VECTORS_VERSION
#define MAGFX_VECTORS_VERSION "unknown"
#endif
#ifndef MAGFX_VECTORS_GIT_REVISION
#define MAGFX_VECTORS_GIT_REVISION "unknown"
#endif

namespace magfx::vectors {

std::string generator_version() {
  return MAGFX_VECTORS_VERSION;
}
std::string git_revision() {
  return MAGFX_VECTORS_GIT_REVISION;
}

}  // namespace magfx::vectors
