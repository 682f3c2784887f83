// The --site LAT,LON[,ALT_KM] and --date YYYY-MM-DD options (World Magnetic Model, the shipped
// data/wmm), shared by `magfx wmm`, `heading`, `vectors` and `budget`, and the declination they
// give in place of --declination (the budget's --region: region_options.hpp).
#pragma once

#include <optional>

#include "magfx/ref/wmm_site.hpp"
#include "options.hpp"

namespace magfx::app {

/// Adds --site and --date; `what` ends the description of --site.
void add_site_options(command_options& o, const std::string& what);

/// The field at --site on --date, nullopt when neither is given. Throws std::invalid_argument
/// when only one of them is given, or naming the bad site, date or window.
std::optional<ref::site_field> site_field_of(const command_options& o);

/// --declination (not given: nullopt), or the WMM's declination at --site on --date. Throws
/// std::invalid_argument when both --declination and --site are given.
std::optional<double> declination_of(const command_options& o);

}  // namespace magfx::app
