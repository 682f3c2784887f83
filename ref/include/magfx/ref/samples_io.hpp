// Reading magnetometer samples: x y z per line (read_samples), or with their time stamps from a
// file whose header names t_s, x, y and z (read_stamped_samples).
//
// Format: fields separated by commas and/or blanks; '#' starts a comment to the end of the line;
// blank lines are skipped. The first non-blank line is a header if every field is a non-empty
// non-number (a name). Columns: if the header names fields x, y and z (case-insensitive), those
// columns are read and the others ignored (so "t_s,x,y,z" reads the last three); a header without
// those names must have exactly 3 fields; without a header every line has exactly 3 fields. Every
// data line must have as many fields as the header (or the first line). Values must be finite
// numbers. Errors throw std::runtime_error naming file, line, field (1-based) and value:
//   "mag.csv:17: field 2: 'nan': not a finite number"
//   "mag.csv:9: expected 3 fields, found 2"
//   "mag.csv: no samples (empty file)"
#pragma once

#include <istream>
#include <string>
#include <vector>

#include "magfx/ref/types.hpp"

namespace magfx::ref {

std::vector<vec3> read_samples(const std::string& path);
// The same from a stream; `name` is used in messages in place of the path.
std::vector<vec3> parse_samples(std::istream& in, const std::string& name);

/// A sample and its time stamp (column t_s, seconds).
struct stamped_sample {
  double time_s = 0.0;
  vec3 value = vec3::Zero();
};
/// Samples of a file whose header names t_s, x, y and z (other columns ignored), under the same
/// rules and messages as read_samples; a file without such a header is refused by line.
std::vector<stamped_sample> read_stamped_samples(const std::string& path);
std::vector<stamped_sample> parse_stamped_samples(std::istream& in, const std::string& name);

}  // namespace magfx::ref
