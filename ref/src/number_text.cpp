// Decimal numbers in text (number_text.hpp).
#include "magfx/ref/number_text.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <system_error>

namespace magfx::ref {

parsed_number parse_decimal(std::string_view text) {
  parsed_number r;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (first != last && *first == '+') ++first;  // from_chars does not take a leading '+'
  if (first == last) return r;
  const auto [ptr, ec] = std::from_chars(first, last, r.value);
  if (ptr != last) return r;  // junk after the number (or no number at all)
  if (ec == std::errc::result_out_of_range) {
    r.problem = number_problem::out_of_range;
  } else if (ec != std::errc{}) {
    r.problem = number_problem::not_a_number;
  } else {
    r.problem = std::isfinite(r.value) ? number_problem::none : number_problem::not_finite;
  }
  return r;
}

std::string describe(number_problem p) {
  switch (p) {
    case number_problem::none:
      return "";
    case number_problem::not_a_number:
      return "not a number";
    case number_problem::out_of_range:
      return "out of range for a double";
    case number_problem::not_finite:
      return "not a finite number";
  }
  return "not a number";
}

std::string shown_text(std::string_view text) {
  constexpr std::size_t shown = 40;
  if (text.size() <= shown) return std::string(text);
  return std::string(text.substr(0, shown)) + "... (" + std::to_string(text.size()) + " bytes)";
}

std::string shown_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

double list_number(std::string_view kind, std::string_view text, std::string_view part,
                   std::string_view what) {
  const parsed_number n = parse_decimal(part);
  if (n.problem != number_problem::none)
    throw std::invalid_argument(std::string(kind) + " '" + shown_text(text) +
                                "': " + std::string(what) + " '" + shown_text(part) + "' is " +
                                describe(n.problem));
  return n.value;
}

}  // namespace magfx::ref
