// Reading samples (x y z per line, or t_s,x,y,z), with errors naming file, line, field, value.
#include "magfx/ref/samples_io.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string_view>
#include <system_error>

#include "magfx/ref/input_file.hpp"
#include "magfx/ref/number_text.hpp"
#include "text_lines.hpp"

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

bool is_number(const std::string& s) {
  return parse_decimal(s).problem != number_problem::not_a_number;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

bool is_header(const std::vector<std::string>& fields) {
  // A header has only names: a line mixing numbers and junk ("1 2x 3", "1,,3") is a malformed
  // data line and must be reported, not skipped.
  return std::all_of(fields.begin(), fields.end(),
                     [](const std::string& f) { return !f.empty() && !is_number(f); });
}

/// The names of a header line, lower-cased; a name given twice is refused (which column would be
/// read is a guess).
std::vector<std::string> header_names(const std::vector<std::string>& fields,
                                      const std::string& where) {
  std::vector<std::string> names;
  for (const std::string& f : fields) {
    const std::string n = lower(f);
    const auto twice = std::find(names.begin(), names.end(), n);
    if (twice != names.end())
      throw std::runtime_error(where + ": header names column '" + shown_text(f) +
                               "' twice (fields " + std::to_string(twice - names.begin() + 1) +
                               " and " + std::to_string(names.size() + 1) + ")");
    names.push_back(n);
  }
  return names;
}

/// The columns of the first line, or throws. Headerless files hold just x y z (time_column false).
std::vector<std::size_t> first_line_columns(const std::vector<std::string>& fields, bool header,
                                            bool time_column, const std::string& where) {
  const std::vector<std::string> wanted = time_column
                                              ? std::vector<std::string>{"t_s", "x", "y", "z"}
                                              : std::vector<std::string>{"x", "y", "z"};
  if (header) {
    const std::vector<std::string> names = header_names(fields, where);
    std::vector<std::size_t> columns;
    for (const std::string& w : wanted) {
      const auto it = std::find(names.begin(), names.end(), w);
      if (it == names.end()) break;
      columns.push_back(static_cast<std::size_t>(it - names.begin()));
    }
    if (columns.size() == wanted.size()) return columns;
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
    const parsed_number x = parse_decimal(fields[k]);
    const std::string field =
        where + ": field " + std::to_string(k + 1) + ": '" + shown_text(fields[k]) + "': ";
    if (x.problem == number_problem::not_a_number || x.problem == number_problem::out_of_range)
      throw std::runtime_error(field + describe(x.problem));
    if (column == columns.end()) continue;  // a column we do not read (e.g. t_s), still checked
    if (x.problem != number_problem::none) throw std::runtime_error(field + describe(x.problem));
    if (std::fabs(x.value) > max_sample_magnitude)
      throw std::runtime_error(field + "magnitude above " + shown_number(max_sample_magnitude) +
                               " (no sensor reads this; is the file's scale wrong?)");
    values[static_cast<std::size_t>(column - columns.begin())] = x.value;
  }
  return values;
}

/// The lines of a text stream as fields: comments and blank lines skipped (text_lines.hpp for
/// byte-order marks and NUL bytes).
class record_reader {
 public:
  record_reader(std::istream& in, std::string name) : lines_(in, std::move(name)) {}

  /// The next line that holds fields (false at the end).
  bool next(std::vector<std::string>& fields) {
    std::string line;
    while (lines_.next(line)) {
      if (const auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
      fields = split(line);
      if (!fields.empty()) return true;
    }
    return false;
  }
  [[nodiscard]] std::string where() const { return lines_.where(); }
  [[nodiscard]] std::size_t line() const { return lines_.line(); }

 private:
  detail::text_lines lines_;
};

/// Hands each row of the wanted columns ([t_s,] x, y, z) of a samples file to `row`, in order;
/// returns the number of rows.
std::size_t parse_rows(std::istream& in, const std::string& name, bool time_column,
                       const std::function<void(const std::vector<double>&)>& row) {
  std::size_t rows = 0;
  std::vector<std::size_t> columns;
  std::size_t expected = 0;  // fields per line, fixed by the header or the first data line
  bool first = true;
  record_reader lines(in, name);
  for (std::vector<std::string> fields; lines.next(fields);) {
    if (first) {
      first = false;
      expected = fields.size();
      const bool header = is_header(fields);
      columns = first_line_columns(fields, header, time_column, lines.where());
      if (header) continue;
    }
    row(data_values(fields, columns, expected, lines.where()));
    ++rows;
  }
  if (rows == 0)
    throw std::runtime_error(name +
                             (first ? ": no samples (empty file)" : ": no samples (header only)"));
  return rows;
}

std::ifstream open(const std::string& path) {
  return open_input_file(path);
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
  record_reader lines(in, name);
  for (std::vector<std::string> fields; lines.next(fields);) {
    if (t.columns.empty()) {
      if (!is_header(fields))
        throw std::runtime_error(lines.where() +
                                 ": expected a header naming the columns, found data");
      t.columns = header_names(fields, lines.where());
      for (std::size_t k = 0; k < fields.size(); ++k) all.push_back(k);
      continue;
    }
    t.rows.push_back(data_values(fields, all, t.columns.size(), lines.where()));
    t.lines.push_back(lines.line());
  }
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
