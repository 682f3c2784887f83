// The budget's --region LAT0,LAT1,LON0,LON1, --counts-per-ut, --world-map and --limit-lsb
// options, and the region's field they give (magfx/analysis/region_field.hpp), beside --site and
// --date of site_options.hpp.
#pragma once

#include <optional>
#include <vector>

#include "magfx/analysis/region_field.hpp"
#include "site_options.hpp"

namespace magfx::app {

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
