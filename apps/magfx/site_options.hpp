// The --site LAT,LON[,ALT_KM] and --date YYYY-MM-DD options (World Magnetic Model, the shipped
// data/wmm), shared by `magfx wmm`, `heading`, `vectors` and `budget`: the declination they give
// in place of --declination, and the field over a --region for the budget.
#pragma once

#include <optional>
#include <vector>

#include "magfx/analysis/region_field.hpp"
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

/// --date, or 1 January of the newest model's epoch (2025-01-01 for WMM-2025) without it.
ref::calendar_date date_or_newest_epoch(const command_options& o,
                                        const std::vector<ref::wmm_model>& models);

/// Adds --region LAT0,LAT1,LON0,LON1 and --counts-per-ut (with add_site_options for --site and
/// --date).
void add_region_options(command_options& o);

/// The field of --region (on --date, default 1 January of the newest model's epoch) or of --site
/// on --date, with --counts-per-ut; nullopt when neither is given. Throws std::invalid_argument
/// when both are given or a value is malformed.
std::optional<analysis::region_conditions> region_conditions_of(const command_options& o);

}  // namespace magfx::app
