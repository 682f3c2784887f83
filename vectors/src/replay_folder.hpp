// The checks of a vector folder before any comparison (private to vectors/): only the manifest's
// files in it, each a plain file no larger than its records allow and with the manifest's SHA-256,
// every column's record count and word widths, and the column set against the block's.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "magfx/vectors/blocks.hpp"
#include "magfx/vectors/manifest.hpp"
#include "magfx/vectors/replay.hpp"

namespace magfx::vectors::detail {

/// A vector folder: its manifest and, per manifest column, its file and whether it loaded
/// (right record count, every word within the width).
struct replay_folder {
  std::filesystem::path dir;
  manifest m;
  std::vector<std::string> files;  // <name>.hex
  std::vector<bool> ok;
};

/// The block model the folder's manifest names, built from its spec and constants (throws).
std::unique_ptr<block> folder_block(const replay_folder& f);

// The checks, in the order replay() runs them; each adds its problems, checks and cases to rep.
/// 0. The folder holds only the manifest and the files it lists.
void check_entries(const replay_folder& f, replay_report& rep);
/// 1. Hashes of every file the manifest lists.
void check_hashes(const replay_folder& f, replay_report& rep);
/// 2. Every column's file read through once (record count, word widths); fills f.files and f.ok.
void check_columns(replay_folder& f, replay_report& rep);
/// 3. The column set against the block's (a dropped, renamed or foreign column is refused).
void check_column_set(const replay_folder& f, replay_report& rep);

}  // namespace magfx::vectors::detail
