// The World Magnetic Model at a site and date as the command line gives them: "LAT,LON[,ALT_KM]"
// parsed and checked, the field from the shipped model covering the date, and its report (text
// and JSON) for `magfx wmm`.
//
//   site_field f = field_at(shipped_path("data/wmm"), parse_site("48.1,11.6,0.5"), parse_date(d));
//   f.field.declination_deg;   // what `--site --date` give `magfx heading` for --declination
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "magfx/ref/wmm.hpp"

namespace magfx::ref {

/// "LAT,LON" or "LAT,LON,ALT_KM" in degrees (geodetic) and km. Throws std::invalid_argument
/// quoting the text and naming the bad part (wmm_field checks the ranges).
geodetic_site parse_site(std::string_view text);

/// "LAT,LON,ALT_KM" with the shortest round-trip numbers.
std::string to_string(const geodetic_site& site);

/// A site's field on a date, with the model that gave it.
struct site_field {
  geodetic_site site;
  calendar_date date;
  std::string model;  ///< e.g. "WMM-2025"
  geomagnetic_field field;
};

/// The field from the newest model in `wmm_dir` (load_wmm_models) whose window covers the date.
site_field field_at(const std::filesystem::path& wmm_dir, const geodetic_site& site,
                    const calendar_date& date);

/// X Y Z H F (nT), D I (degrees) and the compass zone, one per line.
std::string field_text(const site_field& f);
/// The same as one JSON object (site, date, model, field in nT and degrees, zone), + "\n".
std::string field_json(const site_field& f);

}  // namespace magfx::ref
