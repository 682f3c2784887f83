// Calendar dates for the World Magnetic Model: validated YYYY-MM-DD parsing and the decimal year
// the model's secular variation is evaluated at.
//
//   double t = decimal_year("2024-07-02");   // 2024.5 (day 184 of 366), as NOAA's software does
#pragma once

#include <string>
#include <string_view>

namespace magfx::ref {

/// A proleptic Gregorian calendar date.
struct calendar_date {
  int year = 0;
  int month = 0;  ///< 1..12
  int day = 0;    ///< 1..days in the month
};

/// Parses exactly "YYYY-MM-DD" (four-digit year 1900..2100, a day that exists in that month).
/// Throws std::invalid_argument quoting the text and naming what is wrong.
calendar_date parse_date(std::string_view iso_date);

/// The date formatted as "YYYY-MM-DD".
std::string to_string(const calendar_date& date);

/// year + (day of year - 1) / (days in the year): 1 January is year.0 (the convention of NOAA's
/// WMM software, so the official test values' decimal years are reproduced).
/// Throws std::invalid_argument for a date that does not exist (as parse_date).
double decimal_year(const calendar_date& date);
/// decimal_year(parse_date(iso_date)).
double decimal_year(std::string_view iso_date);

}  // namespace magfx::ref
