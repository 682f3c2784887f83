// Decimal numbers in text (samples, attitudes, --site, --region): one parser, one wording of its
// refusals. A leading '+' is allowed; hexadecimal, blanks and trailing junk are not.
#pragma once

#include <string>
#include <string_view>

namespace magfx::ref {

/// Why a text is not a usable number.
enum class number_problem {
  none,          ///< a finite number
  not_a_number,  ///< empty, or not a decimal number ("1.5x", "abc")
  out_of_range,  ///< a number beyond the range of double ("1e400")
  not_finite,    ///< nan or inf
};

struct parsed_number {
  double value = 0.0;
  number_problem problem = number_problem::not_a_number;
};

/// `text` as a decimal number, or the reason it is not a finite one.
parsed_number parse_decimal(std::string_view text);

/// "not a number", "out of range for a double", "not a finite number"; "" for none.
std::string describe(number_problem p);

/// `text` as it appears in a message: whole up to 40 characters, else its first 40 characters and
/// "... (N bytes)", so that a 50 MB field does not flood the terminal.
std::string shown_text(std::string_view text);

/// `v` in messages: printf's %g (6 significant digits, "1e+15", "nan").
std::string shown_number(double v);

/// Part `what` of a comma list (e.g. "latitude" of --site 'TEXT') as a finite number; else
/// std::invalid_argument "<kind> '<text>': <what> '<part>' is <problem>".
double list_number(std::string_view kind, std::string_view text, std::string_view part,
                   std::string_view what);

}  // namespace magfx::ref
