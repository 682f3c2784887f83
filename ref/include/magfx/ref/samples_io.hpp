// Reading magnetometer samples: x y z per line (read_samples), or with their time stamps from a
// file whose header names t_s, x, y and z (read_stamped_samples).
//
// Format: fields separated by commas and/or blanks; '#' starts a comment to the end of the line;
// blank lines are skipped. The first non-blank line is a header if every field is a non-empty
// non-number (a name). Columns: if the header names fields x, y and z (case-insensitive), those
// columns are read and the others ignored (so "t_s,x,y,z" reads the last three); a header without
// those names must have exactly 3 fields; without a header every line has exactly 3 fields. Every
// data line must have as many fields as the header (or the first line). Values must be finite
// numbers of magnitude at most max_sample_magnitude (a larger one is a corrupt line or a file in
// the wrong scale, and would turn the fits into NaN). A header naming a column twice is refused.
// Text only: a UTF-8 byte-order mark at the start is skipped; UTF-16 (or any NUL byte) is refused
// at the first NUL, never read on. A field longer than 40 characters is shown cut in messages.
// Errors throw std::runtime_error naming file, line, field (1-based) and value:
//   "mag.csv:17: field 2: 'nan': not a finite number"
//   "mag.csv:3: field 1: '1e400': out of range for a double"
//   "mag.csv:1: header names column 'x' twice (fields 1 and 4)"
//   "mag.csv:9: expected 3 fields, found 2"
//   "mag.csv: no samples (empty file)"
#pragma once

#include <cstddef>
#include <functional>
#include <istream>
#include <string>
#include <vector>

#include "magfx/ref/types.hpp"

namespace magfx::ref {

/// The largest |value| a sample may have: far above any sensor's counts or physical units, far
/// below where the fits' sums of squares overflow.
inline constexpr double max_sample_magnitude = 1e15;

std::vector<vec3> read_samples(const std::string& path);
// The same from a stream; `name` is used in messages in place of the path.
std::vector<vec3> parse_samples(std::istream& in, const std::string& name);
/// The same, one sample at a time (memory flat in the file's length): `sample` gets each in file
/// order, and the count is returned. The errors are those of read_samples, thrown when reached
/// (after the samples before the bad line were handed over).
std::size_t for_each_sample(const std::string& path,
                            const std::function<void(const vec3&)>& sample);
std::size_t for_each_sample(std::istream& in, const std::string& name,
                            const std::function<void(const vec3&)>& sample);

/// A sample and its time stamp (column t_s, seconds).
struct stamped_sample {
  double time_s = 0.0;
  vec3 value = vec3::Zero();
};
/// Samples of a file whose header names t_s, x, y and z (other columns ignored), under the same
/// rules and messages as read_samples; a file without such a header is refused by line.
std::vector<stamped_sample> read_stamped_samples(const std::string& path);
std::vector<stamped_sample> parse_stamped_samples(std::istream& in, const std::string& name);

/// A file of named numeric columns (the swing recordings of magfx/ref/swing_io.hpp): a header of
/// names is required, then every data line has one finite number per header field, under the
/// same splitting, comment and message rules as read_samples.
struct column_table {
  std::string name;                       ///< the path (or stream name), for messages
  std::vector<std::string> columns;       ///< header names, lower-cased
  std::vector<std::vector<double>> rows;  ///< one value per column
  std::vector<std::size_t> lines;         ///< the 1-based file line of each row
  /// Index of a column named `column` (lower case), or columns.size() when absent.
  [[nodiscard]] std::size_t find(const std::string& column) const;
  [[nodiscard]] bool has(const std::string& column) const { return find(column) < columns.size(); }
};
column_table read_column_table(const std::string& path);
column_table parse_column_table(std::istream& in, const std::string& name);

}  // namespace magfx::ref
