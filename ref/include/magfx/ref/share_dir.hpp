// Where the shipped specs/ and data/ are found at run time, with no source path compiled in
// (docs/install.md). The folder holds specs/*.json and data/ (the recordings, the WMM tables):
//   1. $MAGFX_SHARE_DIR, if set (an error if it does not hold specs/);
//   2. share/magfx in the folder of the binary holding this code (the executable, or the shared
//      library such as libmagfx_dpi.so) or in any folder above it: <prefix>/bin/magfx and
//      <prefix>/lib/... find <prefix>/share/magfx, and build-tree binaries find
//      <build>/share/magfx, which CMake links to the source tree's specs/ and data/;
//   3. the folders added with add_share_dir_hint(): a program built against an installed
//      prefix gets <prefix>/share/magfx from find_package(magfx) or magfx.pc
//      (MAGFX_SHARE_DIR_HINT, registered by this header).
//
//   const std::filesystem::path wmm = magfx::ref::shipped_path("data/wmm");
#pragma once

#include <filesystem>
#include <string>

namespace magfx::ref {

/// The first folder of the search order above that holds specs/; std::runtime_error listing
/// every place looked at otherwise.
std::filesystem::path share_dir();

/// share_dir() / relative (e.g. "specs", "data/sunsided-fullsphere").
std::filesystem::path shipped_path(const std::string& relative);

/// Adds a folder to search after the environment and the binary's own location.
bool add_share_dir_hint(const std::filesystem::path& dir);

#ifdef MAGFX_SHARE_DIR_HINT
namespace detail {
/// The installed prefix's share/magfx, named by the consumer's build (find_package, magfx.pc).
inline const bool share_dir_hint_added = add_share_dir_hint(MAGFX_SHARE_DIR_HINT);
}  // namespace detail
#endif

}  // namespace magfx::ref
