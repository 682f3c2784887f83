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
  int width = 64;                        ///< the column's bits: a wider found word is named so
  std::uint64_t mismatched_records = 0;  ///< records with at least one difference
  /// "results: record 17 (level_x.hex line 25), column level_x, stage tilt: expected 0x.., found
  /// 0x..; bits 2, 5 differ".
  [[nodiscard]] std::string text() const;
};

/// A run of an extra model fed in chunks: `rows` holds n records' raw input values (manifest
/// input order, `stride` values per record); appends to `out` the words (the started columns'
/// order, one row per record) of the records whose outputs came out meanwhile, in record order
/// (with `last`: of every record still inside).
using replay_run = std::function<void(const std::int64_t* rows, std::size_t n, std::size_t stride,
                                      bool last, std::vector<std::uint64_t>& out)>;

/// A model that recomputes output columns from the folder's input columns (used for the
/// rtl-model architectures; the fixed model is built in).
struct replay_model {
  std::string name;  ///< e.g. "rtl-model pipelined"
  /// Starts a run for the folder: fills `columns` with the names of the columns it computes
  /// (none: it does not apply to this folder, and the run is empty), or throws.
  std::function<replay_run(const manifest&, std::vector<std::string>& columns)> start;
};

/// What to check.
struct replay_options {
  std::string vectors_dir;
  std::string results;  ///< empty, a results .hex file, or a folder of them
  bool models = true;   ///< recompute the outputs with the fixed model
  std::vector<replay_model> extra_models;
  int threads = 2;  ///< > 1: the models run on threads of their own, chunk by chunk
  /// Called after each chunk with (records checked, records of the folder).
  std::function<void(std::uint64_t, std::uint64_t)> progress;
};

/// One check of one file or column: a testcase of the JUnit report.
struct replay_case {
  std::string check;    ///< "SHA-256", "format", "fixed model", "rtl-model serial", "results"
  std::string name;     ///< the file (SHA-256, format) or column
  std::string failure;  ///< empty when it passed
  std::optional<mismatch> first;  ///< the column's first mismatching word (comparisons)
};

/// The outcome: every problem found, one line each, and what was checked.
struct replay_report {
  std::string vectors_dir;
  std::uint64_t records = 0;          ///< records of the folder (its manifest's count)
  std::vector<std::string> problems;  ///< empty when everything matched
  std::vector<std::string> checked;   ///< one line per successful check
  std::vector<replay_case> cases;     ///< per check and column, in the order checked
  std::optional<mismatch> first_model_mismatch, first_results_mismatch;
  [[nodiscard]] bool ok() const noexcept { return problems.empty(); }
  [[nodiscard]] std::string text() const;
};

/// Runs the checks, streaming every file chunk by chunk (memory does not grow with the record
/// count); file-format errors in the folder are problems, not exceptions. Throws only if the
/// manifest itself cannot be read. Only plain files inside the folder are read (no links), each
/// no larger than its records allow; a file the manifest does not list, a column set other than
/// the block's, a results folder with nothing to compare and results with extra records are
/// problems.
replay_report replay(const replay_options& o);

/// JUnit XML of a report: one testsuite per check, one testcase per file or column; a failure
/// names the first mismatching record, stage and bits. Problems that belong to no column are
/// a testcase "folder" of their own.
std::string replay_junit(const replay_report& r);
/// The report as JSON: every case, its first mismatch (record, line, column, stage, words,
/// differing bits) and the problems.
std::string replay_json(const replay_report& r);

}  // namespace magfx::vectors
