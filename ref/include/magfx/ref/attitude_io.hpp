// Reading attitude files: "pitch roll" in degrees per line (the `magfx heading --attitude` input).
//
// Fields separated by commas and/or blanks; '#' starts a comment; blank lines are skipped; a first
// line whose fields are not numbers is a header. Every data line has exactly 2 finite numbers of
// at most max_attitude_deg in magnitude.
// Errors throw std::runtime_error naming file and line: "att.txt:7: field 2: 'x': not a number".
#pragma once

#include <istream>
#include <string>
#include <vector>

#include "magfx/ref/attitude.hpp"

namespace magfx::ref {

/// The largest |pitch| or |roll| an attitude file may hold, degrees: one turn.
inline constexpr double max_attitude_deg = 360.0;

/// Attitudes (converted to radians) from a file of pitch and roll in degrees.
std::vector<attitude_angles> read_attitudes_deg(const std::string& path);
/// The same from a stream; `name` stands for the path in messages.
std::vector<attitude_angles> parse_attitudes_deg(std::istream& in, const std::string& name);

}  // namespace magfx::ref
