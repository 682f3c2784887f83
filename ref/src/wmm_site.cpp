// The World Magnetic Model at a command-line site and date (wmm_site.hpp).
#include "magfx/ref/wmm_site.hpp"

#include <boost/json.hpp>
#include <charconv>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "magfx/ref/json_text.hpp"
#include "magfx/ref/number_text.hpp"

namespace magfx::ref {

namespace {

std::string shortest(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return {buf, r.ptr};
}

}  // namespace

geodetic_site parse_site(std::string_view text) {
  std::vector<std::string_view> parts;
  std::size_t from = 0;
  for (std::size_t comma; (comma = text.find(',', from)) != std::string_view::npos;
       from = comma + 1)
    parts.push_back(text.substr(from, comma - from));
  parts.push_back(text.substr(from));
  if (parts.size() != 2 && parts.size() != 3)
    throw std::invalid_argument("site '" + std::string(text) +
                                "': expected LAT,LON or LAT,LON,ALT_KM (degrees, km)");
  geodetic_site s;
  s.latitude_deg = list_number("site", text, parts[0], "latitude");
  s.longitude_deg = list_number("site", text, parts[1], "longitude");
  if (parts.size() == 3) s.altitude_km = list_number("site", text, parts[2], "altitude");
  return s;
}

std::string to_string(const geodetic_site& s) {
  return shortest(s.latitude_deg) + "," + shortest(s.longitude_deg) + "," + shortest(s.altitude_km);
}

site_field field_at(const std::filesystem::path& wmm_dir, const geodetic_site& site,
                    const calendar_date& date) {
  const std::vector<wmm_model> models = load_wmm_models(wmm_dir);
  const wmm_model& m = model_covering(models, decimal_year(date));
  return {site, date, m.name, wmm_field(m, site, date)};
}

std::string field_text(const site_field& f) {
  const geomagnetic_field& b = f.field;
  char buf[640];
  std::snprintf(buf, sizeof buf,
                "%s at %s (lat, lon deg, alt km) on %s\n"
                "X %.1f nT (north)\nY %.1f nT (east)\nZ %.1f nT (down)\nH %.1f nT\nF %.1f nT\n"
                "D %.2f deg (declination, east positive)\nI %.2f deg (inclination, down "
                "positive)\nzone %s\n",
                f.model.c_str(), to_string(f.site).c_str(), to_string(f.date).c_str(), b.x_nt,
                b.y_nt, b.z_nt, b.horizontal_nt, b.total_nt, b.declination_deg, b.inclination_deg,
                to_string(b.zone));
  return buf;
}

std::string field_json(const site_field& f) {
  const geomagnetic_field& b = f.field;
  boost::json::object o;
  o["site"] = {{"latitude_deg", f.site.latitude_deg},
               {"longitude_deg", f.site.longitude_deg},
               {"altitude_km", f.site.altitude_km}};
  o["date"] = to_string(f.date);
  o["model"] = f.model;
  o["x_nt"] = b.x_nt;
  o["y_nt"] = b.y_nt;
  o["z_nt"] = b.z_nt;
  o["h_nt"] = b.horizontal_nt;
  o["f_nt"] = b.total_nt;
  o["declination_deg"] = b.declination_deg;
  o["inclination_deg"] = b.inclination_deg;
  o["zone"] = to_string(b.zone);
  return pretty_json(o);
}

}  // namespace magfx::ref
