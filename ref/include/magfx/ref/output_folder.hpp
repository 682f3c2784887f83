// The rule for a command's output folder (magfx vectors, magfx hdl; docs/vectors.md "Output
// folders"): a new or empty folder, or --force, which removes only the files the earlier run's
// listing (manifest.json, magfx_sources.f) names, never through a symbolic link out of the folder.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace magfx::ref {

/// True for a plain file name inside a folder: not empty, no '/', '\\' or NUL, not "." or "..".
[[nodiscard]] bool is_plain_file_name(std::string_view name);

/// How an earlier run left its files in a folder.
struct output_listing {
  std::string file;  ///< the file that names them, itself removed too ("manifest.json")
  /// The names it lists, from its path; throws when it cannot be read.
  std::function<std::vector<std::string>(const std::string& path)> names;
  /// Entries it does not list: kept (true) or the folder refused (false).
  bool keep_unlisted = false;
};

/// Makes `dir` ready to be written: created when missing, used as is when empty; otherwise only
/// with `force`, which removes the entries the listing names (a symbolic link is removed, never
/// followed). Everything is checked before anything is removed; std::invalid_argument names the
/// folder and the entry. Returns the unlisted entries kept.
std::vector<std::string> prepare_output_folder(const std::string& dir, bool force,
                                               const output_listing& listing);

}  // namespace magfx::ref
