// --site and --date (site_options.hpp).
#include "site_options.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "magfx/ref/number_text.hpp"
#include "magfx/ref/share_dir.hpp"

namespace magfx::app {

void add_site_options(command_options& o, const std::string& what) {
  o.add()("site", po::value<std::string>(),
          ("LAT,LON[,ALT_KM]: geodetic site (degrees, km; with --date) " + what).c_str())(
      "date", po::value<std::string>(), "YYYY-MM-DD: date of the World Magnetic Model field");
}

std::optional<ref::site_field> site_field_of(const command_options& o) {
  if (!o.has("site") && !o.has("date")) return std::nullopt;
  if (!o.has("site") || !o.has("date"))
    throw std::invalid_argument(std::string(o.has("site") ? "--site needs --date YYYY-MM-DD"
                                                          : "--date needs --site LAT,LON"));
  return ref::field_at(ref::shipped_path("data/wmm"), ref::parse_site(o.get<std::string>("site")),
                       ref::parse_date(o.get<std::string>("date")));
}

std::optional<double> declination_of(const command_options& o) {
  const bool typed = o.has("declination");
  if (typed && (o.has("site") || o.has("date")))
    throw std::invalid_argument(
        "--declination and --site/--date both give the declination: use one");
  if (typed) {
    const double d = o.get<double>("declination");
    if (!(std::fabs(d) <= 180))  // also refuses nan
      throw std::invalid_argument("--declination " + ref::shown_number(d) +
                                  ": must be -180..180 degrees");
    return d;
  }
  if (const auto f = site_field_of(o)) return f->field.declination_deg;
  return std::nullopt;
}

}  // namespace magfx::app
