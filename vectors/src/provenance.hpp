// Generator version and git revision, fixed at build time, for manifests (private to vectors/).
#pragma once

#include <string>

namespace magfx::vectors {

/// The project version the generator was built from, e.g. "0.1.0".
std::string generator_version();
/// `git rev-parse HEAD` at configure time, or "unknown" when git or the repository was absent.
std::string git_revision();

}  // namespace magfx::vectors
