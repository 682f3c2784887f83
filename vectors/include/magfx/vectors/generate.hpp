// Generating a vector folder: one $readmemh file per column, constant files, and manifest.json
// (docs/vectors.md is the format's full description).
//
//   magfx::vectors::generate_options o;  // spec, constants, scenario, count, seed, out_dir, ...
//   magfx::vectors::generate_result r = magfx::vectors::generate(o);
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "magfx/fixed/heading_pipeline.hpp"
#include "magfx/vectors/blocks.hpp"
#include "magfx/vectors/scenarios.hpp"

namespace magfx::vectors {

/// The expected output cycles of one rtl-model architecture for pipeline records.
struct cycle_source {
  std::string arch;         ///< e.g. "pipelined", "serial": the file is cycle_<arch>.hex
  std::string description;  ///< the timing contract (when inputs are offered, reset, ...)
  std::uint64_t cycles_per_sample =
      1;  ///< at full rate: a shard starting at record f adds f times this
  /// One run from reset, fed in chunks: each call offers its records back to back after the
  /// earlier calls' and returns the output edges of the records that came out meanwhile, in
  /// record order (with `last`, of every record still inside). Memory does not grow with the
  /// record count.
  using run =
      std::function<std::vector<std::uint64_t>(std::span<const fixed::pipeline_input>, bool last)>;
  std::function<run()> start;
};

/// Everything a vector set is made from.
struct generate_options {
  std::string spec_arg;  ///< as given (--spec), for messages
  fixed::pipeline_spec spec;
  fixed::pipeline_constants constants;
  std::string constants_source = "default";  ///< "default" (docs/vectors.md) or the calib file
  std::string scenario = "random";
  std::optional<std::uint64_t> count;  ///< required unless the scenario defines its own
  std::uint64_t seed = 1;
  int shard_index = 0;  ///< 0-based shard number, < shard_count
  int shard_count = 1;
  int exhaustive_bits = 8;  ///< exhaustive scenario: input width of the unit
  std::string out_dir;      ///< new or empty, or `force` (docs/vectors.md "Output folders")
  /// Replace an earlier set in out_dir (only the files its manifest lists are removed), and
  /// write a set larger than max_set_bytes (never one larger than the free space).
  bool force = false;
  std::string command_line;                   ///< recorded verbatim in the manifest and headers
  const recording* rec = nullptr;             ///< replay scenario
  std::optional<error_bound> pipeline_bound;  ///< the analytic heading bound (pipeline scenarios)
  std::vector<cycle_source> cycles;           ///< rtl-model timing streams (pipeline scenarios)
  /// 1: one thread; 2: the next chunk is computed while this one is written; 3 or more: the
  /// rtl-model architectures run on threads of their own too. The bytes never depend on it.
  int threads = 2;
  /// Called after each chunk with (records written, records of the shard).
  std::function<void(std::uint64_t, std::uint64_t)> progress;
};

/// What was written.
struct generate_result {
  std::uint64_t total = 0, first = 0, count = 0;  ///< the set, and this shard's records
  std::map<std::string, std::string> files;       ///< file name -> SHA-256
  error_bound bound;                              ///< as written into the manifest
  std::string telemetry_text;                     ///< overflow telemetry table (pipeline)
};

/// Records [first, first + count) of shard `index` of `n` of a `total`-record set:
/// first = floor(index * total / n), so the shards in order are the unsharded set.
std::pair<std::uint64_t, std::uint64_t> shard_range(std::uint64_t total, int index, int n);

/// A set's files may take this much without `force`.
inline constexpr std::uintmax_t max_set_bytes = std::uintmax_t{64} << 30;

/// About how many bytes the files of `records` records of `cols` take (at least that much).
std::uintmax_t estimated_set_bytes(const std::vector<column>& cols, std::uint64_t records,
                                   const std::string& command_line);

/// Writes the folder. Throws std::invalid_argument for inconsistent options and
/// std::runtime_error for file errors (each naming the option or file).
generate_result generate(const generate_options& o);

}  // namespace magfx::vectors
