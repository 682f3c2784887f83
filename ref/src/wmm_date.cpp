// Calendar date parsing and the decimal year of a date.
#include "magfx/ref/wmm_date.hpp"

#include <cstdio>
#include <stdexcept>

namespace magfx::ref {

namespace {
constexpr int kFirstYear = 1900, kLastYear = 2100;

bool is_leap(int year) {
  return (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
}

int days_in_month(int year, int month) {
  constexpr int days[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  return month == 2 && is_leap(year) ? 29 : days[month - 1];
}

[[noreturn]] void reject(std::string_view text, const std::string& why) {
  throw std::invalid_argument("date '" + std::string(text) + "': " + why);
}

int digits(std::string_view text, std::size_t from, std::size_t count) {
  int value = 0;
  for (std::size_t i = from; i < from + count; ++i) {
    if (text[i] < '0' || text[i] > '9') reject(text, "expected YYYY-MM-DD");
    value = value * 10 + (text[i] - '0');
  }
  return value;
}

void check(const calendar_date& date, std::string_view text) {
  if (date.year < kFirstYear || date.year > kLastYear)
    reject(text, "year outside " + std::to_string(kFirstYear) + ".." + std::to_string(kLastYear));
  if (date.month < 1 || date.month > 12) reject(text, "month must be 01..12");
  if (date.day < 1 || date.day > days_in_month(date.year, date.month))
    reject(text, "day must be 01.." + std::to_string(days_in_month(date.year, date.month)) +
                     " in that month");
}
}  // namespace

calendar_date parse_date(std::string_view text) {
  if (text.size() != 10 || text[4] != '-' || text[7] != '-') reject(text, "expected YYYY-MM-DD");
  const calendar_date date{digits(text, 0, 4), digits(text, 5, 2), digits(text, 8, 2)};
  check(date, text);
  return date;
}

std::string to_string(const calendar_date& date) {
  char text[32];
  std::snprintf(text, sizeof text, "%04d-%02d-%02d", date.year, date.month, date.day);
  return text;
}

double decimal_year(const calendar_date& date) {
  check(date, to_string(date));
  int day_of_year = date.day;
  for (int month = 1; month < date.month; ++month) day_of_year += days_in_month(date.year, month);
  const double days_in_year = is_leap(date.year) ? 366.0 : 365.0;
  return date.year + (day_of_year - 1) / days_in_year;
}

double decimal_year(std::string_view iso_date) {
  return decimal_year(parse_date(iso_date));
}

}  // namespace magfx::ref
