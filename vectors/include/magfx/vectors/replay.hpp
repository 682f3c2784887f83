// Checking a vector folder: the manifest's SHA-256 of every file, every word against its column
// width, the expected outputs recomputed by the models from the input files, and optionally a
// results file (or folder) dumped by a user's RTL simulation in the same format.
//
//   magfx::vectors::replay_report r = magfx::vectors::replay({"vectors/golden/default-16/random"});
//   if (!r.ok()) std::puts(r.text().c_str());   // names the first mismatching record, stage, bit
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "magfx/vectors/manifest.hpp"

namespace magfx::vectors {

/// The first difference found by a comparison.
struct mismatch {
  std::string what;          ///< which comparison ("fixed model", "results", "rtl-model serial")
  std::string file;          ///< the file holding the wrong word
  std::uint64_t record = 0;  ///< global record number (shard offset included)
  std::uint32_t line = 0;    ///< line in `file`
  std::string column, stage;
  std::uint64_t expected = 0, found = 0;  ///< words
  int hex_digits = 1;
  std::uint64_t mismatched_records = 0;  ///< records with at least one difference
  /// "results: record 17 (level_x.hex line 25), column level_x, stage tilt: expected 0x.., found
  /// 0x..; bits 2, 5 differ".
  [[nodiscard]] std::string text() const;
};

/// A model that recomputes output columns from the folder's input columns (used for the
/// rtl-model architectures; the fixed model is built in).
struct replay_model {
  std::string name;  ///< e.g. "rtl-model pipelined"
  /// Given the manifest and the input words (column-major, manifest input order), returns the
  /// words of the columns named in `columns` (column-major), or throws.
  std::function<std::vector<std::vector<std::uint64_t>>(
      const manifest&, const std::vector<std::vector<std::uint64_t>>& inputs,
      std::vector<std::string>& columns)>
      run;
};

/// What to check.
struct replay_options {
  std::string vectors_dir;
  std::string results;  ///< empty, a results .hex file, or a folder of them
  bool models = true;   ///< recompute the outputs with the fixed model
  std::vector<replay_model> extra_models;
};

/// The outcome: every problem found, one line each, and what was checked.
struct replay_report {
  std::vector<std::string> problems;  ///< empty when everything matched
  std::vector<std::string> checked;   ///< one line per successful check
  std::optional<mismatch> first_model_mismatch, first_results_mismatch;
  [[nodiscard]] bool ok() const noexcept { return problems.empty(); }
  [[nodiscard]] std::string text() const;
};

/// Runs the checks; file-format errors in the folder are problems, not exceptions. Throws only
/// if the manifest itself cannot be read.
replay_report replay(const replay_options& o);

}  // namespace magfx::vectors
