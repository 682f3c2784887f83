// Reading magnetometer samples (x y z per line), with errors naming file, line, field, value.
#include "magfx/ref/samples_io.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string_view>

namespace magfx::ref {

namespace {

// Fields separated by commas and/or blanks; "a, b" and "a b" are both two fields, but an empty
// field between two commas ("a,,b") is kept so it is reported rather than silently skipped.
std::vector<std::string> split(std::string_view line) {
  std::vector<std::string> fields;
  std::string cur;
  bool have = false, after_comma = false;
  for (char ch : line) {
    if (ch == ',') {
      if (have || after_comma) fields.push_back(cur);
      cur.clear();
      have = false;
      after_comma = true;
    } else if (std::isspace(static_cast<unsigned char>(ch))) {
      if (have) {
        fields.push_back(cur);
        cur.clear();
        have = false;
        after_comma = false;
      }
    } else {
      cur += ch;
      have = true;
    }
  }
  if (have || after_comma) fields.push_back(cur);
  return fields;
}

std::optional<double> to_number(const std::string& s) {
  double v = 0;
  const char* first = s.data();
  if (!s.empty() && s[0] == '+') ++first;  // from_chars does not take a leading '+'
  const auto [ptr, ec] = std::from_chars(first, s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size() || first == s.data() + s.size())
    return std::nullopt;
  return v;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

}  // namespace

std::vector<Vec3> parse_samples(std::istream& in, const std::string& name) {
  std::vector<Vec3> out;
  std::array<std::size_t, 3> columns{0, 1, 2};
  std::size_t expected = 0;  // fields per line, fixed by the header or the first data line
  bool first = true;
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    const std::string where = name + ":" + std::to_string(number);
    if (const auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    const std::vector<std::string> fields = split(line);
    if (fields.empty()) continue;
    if (first) {
      first = false;
      expected = fields.size();
      // A header has only names: a line mixing numbers and junk ("1 2x 3", "1,,3") is a
      // malformed data line and must be reported, not skipped.
      const bool header = std::all_of(fields.begin(), fields.end(), [](const std::string& f) {
        return !f.empty() && !to_number(f);
      });
      if (header) {
        std::array<std::optional<std::size_t>, 3> found;
        for (std::size_t k = 0; k < fields.size(); ++k) {
          const std::string f = lower(fields[k]);
          for (std::size_t axis = 0; axis < 3; ++axis)
            if (f == std::string(1, "xyz"[axis])) found[axis] = k;
        }
        if (found[0] && found[1] && found[2]) {
          columns = {*found[0], *found[1], *found[2]};
        } else if (fields.size() != 3) {
          throw std::runtime_error(where + ": header has " + std::to_string(fields.size()) +
                                   " fields but does not name columns x, y and z");
        }
        continue;
      }
      if (expected != 3)
        throw std::runtime_error(where + ": expected 3 fields (x y z), found " +
                                 std::to_string(expected) +
                                 " (more columns need a header naming x, y and z)");
    }
    if (fields.size() != expected)
      throw std::runtime_error(where + ": expected " + std::to_string(expected) +
                               " fields, found " + std::to_string(fields.size()));
    Vec3 v;
    for (std::size_t k = 0; k < fields.size(); ++k) {
      const auto axis = std::find(columns.begin(), columns.end(), k);
      const std::optional<double> x = to_number(fields[k]);
      const std::string field =
          where + ": field " + std::to_string(k + 1) + ": '" + fields[k] + "': ";
      if (!x) throw std::runtime_error(field + "not a number");
      if (axis == columns.end()) continue;  // a column we do not read (e.g. t_s), still checked
      if (!std::isfinite(*x)) throw std::runtime_error(field + "not a finite number");
      v(static_cast<Eigen::Index>(axis - columns.begin())) = *x;
    }
    out.push_back(v);
  }
  if (in.bad()) throw std::runtime_error(name + ": read error");
  if (out.empty())
    throw std::runtime_error(name +
                             (first ? ": no samples (empty file)" : ": no samples (header only)"));
  return out;
}

std::vector<Vec3> read_samples(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  return parse_samples(in, path);
}

}  // namespace magfx::ref
