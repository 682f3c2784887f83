// Attitude file reader (pitch roll in degrees per line).
#include "magfx/ref/attitude_io.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>

#include "magfx/ref/input_file.hpp"
#include "magfx/ref/number_text.hpp"
#include "text_lines.hpp"

namespace magfx::ref {

namespace {
std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (char ch : line) {
    if (ch == ',' || ch == ' ' || ch == '\t' || ch == '\r') {
      if (!cur.empty()) out.push_back(cur), cur.clear();
    } else {
      cur += ch;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

bool to_double(const std::string& s, double& v) {
  const parsed_number n = parse_decimal(s);
  v = n.value;
  return n.problem != number_problem::not_a_number;
}
}  // namespace

std::vector<attitude_angles> parse_attitudes_deg(std::istream& in, const std::string& name) {
  std::vector<attitude_angles> out;
  std::string line;
  bool first = true;
  for (detail::text_lines lines(in, name); lines.next(line);) {
    if (const auto h = line.find('#'); h != std::string::npos) line.erase(h);
    const std::vector<std::string> f = split(line);
    if (f.empty()) continue;
    double v[2] = {0.0, 0.0};
    bool numeric = f.size() == 2;
    for (std::size_t i = 0; i < f.size() && i < 2; ++i) numeric = to_double(f[i], v[i]) && numeric;
    if (first && !numeric && !to_double(f[0], v[0])) {  // a header line
      first = false;
      continue;
    }
    first = false;
    const std::string where = lines.where() + ": ";
    if (f.size() != 2)
      throw std::runtime_error(where + "expected 2 fields (pitch roll, degrees), found " +
                               std::to_string(f.size()));
    for (std::size_t i = 0; i < 2; ++i) {
      const std::string field =
          where + "field " + std::to_string(i + 1) + ": '" + shown_text(f[i]) + "': ";
      const parsed_number a = parse_decimal(f[i]);
      if (a.problem != number_problem::none) throw std::runtime_error(field + describe(a.problem));
      // Beyond a turn is no attitude but a unit or scale mistake (1e308 degrees was accepted).
      if (std::fabs(a.value) > max_attitude_deg)
        throw std::runtime_error(field + "outside -360..360 degrees");
      v[i] = a.value;
    }
    out.push_back({deg2rad(v[0]), deg2rad(v[1])});
  }
  if (out.empty()) throw std::runtime_error(name + ": no attitudes (empty file)");
  return out;
}

std::vector<attitude_angles> read_attitudes_deg(const std::string& path) {
  std::ifstream in = open_input_file(path);
  return parse_attitudes_deg(in, path);
}

}  // namespace magfx::ref
