// One comparison of replay (private to vectors/): expected words against found ones, column by
// column and record by record, keeping the first mismatch overall and per column.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "magfx/vectors/column.hpp"
#include "magfx/vectors/replay.hpp"

namespace magfx::vectors::detail {

/// One comparison (a model, or the results) over some columns, fed record by record: the first
/// mismatch overall (by record, then column) and per column, and the records that differ.
class comparison {
 public:
  comparison(std::string what, std::uint64_t first) : what_(std::move(what)), offset_(first) {}
  /// Adds a compared column; returns its slot.
  std::size_t add(const column& c, std::string file) {
    cols_.push_back({c, std::move(file), std::nullopt, 0});
    return cols_.size() - 1;
  }
  [[nodiscard]] std::size_t size() const noexcept { return cols_.size(); }
  /// Compares one word of record k (0-based in the folder); found == nullopt: the file ended.
  void word(std::size_t slot, std::uint64_t k, std::uint64_t expected,
            std::optional<std::uint64_t> found, std::uint32_t line) {
    if (found && *found == expected) return;
    slot_state& s = cols_[slot];
    ++s.bad;
    row_bad_ = true;
    if (s.first) return;
    mismatch mm;
    mm.what = what_;
    mm.file = s.file;
    mm.record = offset_ + k;
    mm.line = found ? line : 0;
    mm.column = s.col.name;
    mm.stage = s.col.stage;
    mm.expected = expected;
    mm.found = found.value_or(~std::uint64_t{0});
    mm.hex_digits = s.col.hex_digits();
    mm.width = s.col.width;
    s.first = mm;
    if (!first_) first_ = mm;
  }
  /// Ends a record.
  void end_record() {
    bad_records_ += row_bad_ ? 1U : 0U;
    row_bad_ = false;
  }
  /// The first mismatch with the count of differing records, if any.
  [[nodiscard]] std::optional<mismatch> first() const {
    std::optional<mismatch> m = first_;
    if (m) m->mismatched_records = bad_records_;
    return m;
  }
  /// One case per column.
  void add_cases(const std::string& check, std::vector<replay_case>& cases) const {
    for (const slot_state& s : cols_) {
      std::optional<mismatch> m = s.first;
      if (m) m->mismatched_records = s.bad;
      cases.push_back({check, s.col.name, m ? m->text() : "", m});
    }
  }

 private:
  struct slot_state {
    column col;
    std::string file;
    std::optional<mismatch> first;
    std::uint64_t bad;
  };
  std::string what_;
  std::uint64_t offset_;
  std::vector<slot_state> cols_;
  std::optional<mismatch> first_;
  bool row_bad_ = false;
  std::uint64_t bad_records_ = 0;
};

}  // namespace magfx::vectors::detail
