// The `magfx vectors` command as a library call: its arguments as a plain struct (parsed by the
// magfx command, apps/magfx/vectors_options.hpp), the generate options they stand for, and the
// whole run. The command, the golden tests and the cross-compiler determinism check all go
// through these, so all three record the same command line and produce the same bytes.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "magfx/ref/share_dir.hpp"  // the shipped files' location
#include "magfx/vectors/generate.hpp"

namespace magfx::vectors {

/// The options of `magfx vectors`, as given.
struct vectors_args {
  std::string spec, scenario, out, calib, deviation, in, accel;
  std::optional<std::uint64_t> count;
  std::uint64_t seed = 1;
  int shard_index = 0, shard_count = 1;
  int bits = 8;
  std::optional<double> declination;
  bool no_rtl = false;
  bool force = false;  ///< generate_options::force (never recorded: it changes where, not what)
  int threads = 2;  ///< generate_options::threads (never recorded: the bytes do not depend on it)
  std::function<void(std::uint64_t, std::uint64_t)> progress;  ///< after each chunk, if set
  /// "magfx vectors" + the arguments as given, space separated (without --threads and
  /// --progress, which change how, not what)
  std::string command_line;
};

/// generate_options for `a` with the documented default constants (no --calib/--deviation; the
/// magfx command resolves those through magfx::ref first). Loads the spec by name or path.
generate_options options_with_defaults(const vectors_args& a);

/// The whole `magfx vectors` command for parsed arguments: constants (--calib or the defaults),
/// the recording (replay), the pipeline's error bound, the rtl-model cycle streams (unless
/// --no-rtl), generation. `report` (if not null) receives the printed summary.
generate_result run_vectors(const vectors_args& a, std::string* report);

}  // namespace magfx::vectors
