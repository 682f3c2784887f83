// Reading samples (x y z per line, or t_s,x,y,z), with errors naming file, line, field, value.
#include "magfx/ref/samples_io.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string_view>

#include "magfx/ref/input_file.hpp"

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

/// The columns a header names, in the order of `wanted`; nullopt if one is missing.
std::optional<std::vector<std::size_t>> named_columns(const std::vector<std::string>& fields,
                                                      const std::vector<std::string>& wanted) {
  std::vector<std::size_t> columns;
  for (const std::string& w : wanted) {
    const auto it = std::find_if(fields.begin(), fields.end(),
                                 [&w](const std::string& f) { return lower(f) == w; });
    if (it == fields.end()) return std::nullopt;
    columns.push_back(static_cast<std::size_t>(it - fields.begin()));
  }
  return columns;
}

bool is_header(const std::vector<std::string>& fields) {
  // A header has only names: a line mixing numbers and junk ("1 2x 3", "1,,3") is a malformed
  // data line and must be reported, not skipped.
  return std::all_of(fields.begin(), fields.end(),
                     [](const std::string& f) { return !f.empty() && !to_number(f); });
}

/// The columns of the first line, or throws. Headerless files hold just x y z (time_column false).
std::vector<std::size_t> first_line_columns(const std::vector<std::string>& fields, bool header,
                                            bool time_column, const std::string& where) {
  const std::vector<std::string> wanted = time_column
                                              ? std::vector<std::string>{"t_s", "x", "y", "z"}
                                              : std::vector<std::string>{"x", "y", "z"};
  if (header) {
    if (auto found = named_columns(fields, wanted)) return *found;
    if (time_column)
      throw std::runtime_error(where + ": header does not name columns t_s, x, y and z");
    if (fields.size() != 3)
      throw std::runtime_error(where + ": header has " + std::to_string(fields.size()) +
                               " fields but does not name columns x, y and z");
    return {0, 1, 2};
  }
  if (time_column)
    throw std::runtime_error(where + ": expected a header naming columns t_s, x, y and z");
  if (fields.size() != 3)
    throw std::runtime_error(where + ": expected 3 fields (x y z), found " +
                             std::to_string(fields.size()) +
                             " (more columns need a header naming x, y and z)");
  return {0, 1, 2};
}

/// One data line: the values of `columns` (every field checked to be a number).
std::vector<double> data_values(const std::vector<std::string>& fields,
                                const std::vector<std::size_t>& columns, std::size_t expected,
                                const std::string& where) {
  if (fields.size() != expected)
    throw std::runtime_error(where + ": expected " + std::to_string(expected) + " fields, found " +
                             std::to_string(fields.size()));
  std::vector<double> values(columns.size());
  for (std::size_t k = 0; k < fields.size(); ++k) {
    const auto column = std::find(columns.begin(), columns.end(), k);
    const std::optional<double> x = to_number(fields[k]);
    const std::string field =
        where + ": field " + std::to_string(k + 1) + ": '" + fields[k] + "': ";
    if (!x) throw std::runtime_error(field + "not a number");
    if (column == columns.end()) continue;  // a column we do not read (e.g. t_s), still checked
    if (!std::isfinite(*x)) throw std::runtime_error(field + "not a finite number");
    values[static_cast<std::size_t>(column - columns.begin())] = *x;
  }
  return values;
}

/// Hands each row of the wanted columns ([t_s,] x, y, z) of a samples file to `row`, in order;
/// returns the number of rows.
std::size_t parse_rows(std::istream& in, const std::string& name, bool time_column,
                       const std::function<void(const std::vector<double>&)>& row) {
  std::size_t rows = 0;
  std::vector<std::size_t> columns;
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
      const bool header = is_header(fields);
      columns = first_line_columns(fields, header, time_column, where);
      if (header) continue;
    }
    row(data_values(fields, columns, expected, where));
    ++rows;
  }
  if (in.bad()) throw std::runtime_error(name + ": read error");
  if (rows == 0)
    throw std::runtime_error(name +
                             (first ? ": no samples (empty file)" : ": no samples (header only)"));
  return rows;
}

std::ifstream open(const std::string& path) {
  return open_input_file(path);
}

/// The header of a column table: every field a name, lower-cased.
std::vector<std::string> table_header(const std::vector<std::string>& fields,
                                      const std::string& where) {
  if (!is_header(fields))
    throw std::runtime_error(where + ": expected a header naming the columns, found data");
  std::vector<std::string> names;
  for (const std::string& f : fields) names.push_back(lower(f));
  return names;
}

}  // namespace

std::size_t column_table::find(const std::string& column) const {
  return static_cast<std::size_t>(std::find(columns.begin(), columns.end(), column) -
                                  columns.begin());
}

column_table parse_column_table(std::istream& in, const std::string& name) {
  column_table t;
  t.name = name;
  std::vector<std::size_t> all;
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    const std::string where = name + ":" + std::to_string(number);
    if (const auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    const std::vector<std::string> fields = split(line);
    if (fields.empty()) continue;
    if (t.columns.empty()) {
      t.columns = table_header(fields, where);
      for (std::size_t k = 0; k < fields.size(); ++k) all.push_back(k);
      continue;
    }
    t.rows.push_back(data_values(fields, all, t.columns.size(), where));
    t.lines.push_back(number);
  }
  if (in.bad()) throw std::runtime_error(name + ": read error");
  if (t.rows.empty())
    throw std::runtime_error(
        name + (t.columns.empty() ? ": no samples (empty file)" : ": no samples (header only)"));
  return t;
}

column_table read_column_table(const std::string& path) {
  std::ifstream in = open(path);
  return parse_column_table(in, path);
}

std::size_t for_each_sample(std::istream& in, const std::string& name,
                            const std::function<void(const vec3&)>& sample) {
  return parse_rows(in, name, false,
                    [&](const std::vector<double>& r) { sample(vec3(r[0], r[1], r[2])); });
}

std::size_t for_each_sample(const std::string& path,
                            const std::function<void(const vec3&)>& sample) {
  std::ifstream in = open(path);
  return for_each_sample(in, path, sample);
}

std::vector<vec3> parse_samples(std::istream& in, const std::string& name) {
  std::vector<vec3> out;
  for_each_sample(in, name, [&](const vec3& m) { out.push_back(m); });
  return out;
}

std::vector<stamped_sample> parse_stamped_samples(std::istream& in, const std::string& name) {
  std::vector<stamped_sample> out;
  parse_rows(in, name, true, [&](const std::vector<double>& r) {
    out.push_back({r[0], vec3(r[1], r[2], r[3])});
  });
  return out;
}

std::vector<stamped_sample> read_stamped_samples(const std::string& path) {
  std::ifstream in = open(path);
  return parse_stamped_samples(in, path);
}

std::vector<vec3> read_samples(const std::string& path) {
  std::ifstream in = open(path);
  return parse_samples(in, path);
}

}  // namespace magfx::ref
