// manifest.json of a vector folder: provenance, spec, constants, column formats, error bound and
// the SHA-256 of every file. Written by generate(), read back by replay.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "magfx/fixed/heading_pipeline.hpp"
#include "magfx/vectors/blocks.hpp"
#include "magfx/vectors/column.hpp"

namespace magfx::vectors {

/// Overflow counts of one requantisation site over the records of the folder.
struct telemetry_entry {
  std::string site;
  std::uint64_t samples = 0, saturations = 0, wraps = 0;
};

/// The manifest's content.
struct manifest {
  std::string format = "magfx-vectors/1";
  std::string generator_version, git_revision;  ///< filled by write_manifest when empty
  std::string command;
  std::string spec_json;  ///< canonical spec (analysis::spec_to_json)
  std::string scenario, block;
  std::uint64_t seed = 0;
  int exhaustive_bits = 8;
  std::uint64_t total = 0, first = 0, count = 0;
  int shard_index = 0, shard_count = 1;
  fixed::pipeline_constants constants;
  std::string constants_source;
  std::string recording_source;
  std::vector<column> columns;
  std::map<std::string, std::string> files;  ///< file name -> SHA-256 (hex)
  error_bound bound;
  std::vector<telemetry_entry> telemetry;
};

/// `m` as indented JSON.
std::string manifest_text(const manifest& m);
/// Writes manifest_text(m) to `path` (atomically; a symbolic link there is refused).
void write_manifest(const manifest& m, const std::string& path);
/// A manifest larger than this is refused unread.
inline constexpr std::uintmax_t max_manifest_bytes = std::uintmax_t{64} << 20;
/// Reads a manifest; std::runtime_error "path: key 'x': problem" on anything missing or malformed.
/// Only a plain file is read (no link, device or folder); file names (sha256 keys, columns) must be
/// plain names inside the folder, and no column is listed twice.
manifest read_manifest(const std::string& path);

}  // namespace magfx::vectors
