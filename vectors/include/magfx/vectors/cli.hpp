// The `magfx vectors` command line, parsed into generate options (shared by the magfx command,
// the golden tests and the cross-compiler determinism check, so all three record the same
// command line and produce the same bytes).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "magfx/vectors/generate.hpp"

namespace magfx::vectors {

/// The raw options of `magfx vectors`.
struct vectors_args {
  std::string spec, scenario, out, calib, deviation, in, accel;
  std::optional<std::uint64_t> count;
  std::uint64_t seed = 1;
  int shard_index = 0, shard_count = 1;
  int bits = 8;
  std::optional<double> declination;
  bool no_rtl = false;
  bool help = false;
  std::string help_text;
  std::string command_line;  ///< "magfx vectors" + the arguments as given, space separated
};

/// Parses `args` (without the program and subcommand names). Throws std::invalid_argument with
/// the option's name for a malformed value (e.g. "--shard 3/2: need 0 <= i < n").
vectors_args parse_vectors_args(const std::vector<std::string>& args);

/// generate_options for `a` with the documented default constants (no --calib/--deviation; the
/// magfx command resolves those through magfx::ref first). Loads the spec by name or path.
generate_options options_with_defaults(const vectors_args& a);

}  // namespace magfx::vectors

namespace magfx::vectors {

/// The whole `magfx vectors` command for parsed arguments: constants (--calib or the defaults),
/// the recording (replay), the pipeline's error bound, the rtl-model cycle streams (unless
/// --no-rtl), generation. `report` (if not null) receives the printed summary.
generate_result run_vectors(const vectors_args& a, std::string* report);

}  // namespace magfx::vectors
