// The World Magnetic Model over a region as a budget envelope (region_field.hpp).
#include "magfx/analysis/region_field.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "appendf.hpp"
#include "magfx/ref/number_text.hpp"

namespace magfx::analysis {

namespace {

/// n + 1 equally spaced values from a to b (n steps of at most kRegionGridDeg; one value if a = b).
std::vector<double> grid(double a, double b) {
  const auto steps = static_cast<int>(std::ceil((b - a) / kRegionGridDeg - 1e-9));
  std::vector<double> v;
  for (int i = 0; i <= steps; ++i) v.push_back(steps == 0 ? a : a + (b - a) * i / steps);
  return v;
}

}  // namespace

geo_region parse_region(std::string_view text) {
  std::vector<std::string_view> parts;
  std::size_t from = 0;
  for (std::size_t comma; (comma = text.find(',', from)) != std::string_view::npos;
       from = comma + 1)
    parts.push_back(text.substr(from, comma - from));
  parts.push_back(text.substr(from));
  const std::string quoted = "region '" + std::string(text) + "': ";
  if (parts.size() != 4)
    throw std::invalid_argument(quoted + "expected LAT0,LAT1,LON0,LON1 (degrees)");
  geo_region g;
  g.lat0 = ref::list_number("region", text, parts[0], "LAT0");
  g.lat1 = ref::list_number("region", text, parts[1], "LAT1");
  g.lon0 = ref::list_number("region", text, parts[2], "LON0");
  g.lon1 = ref::list_number("region", text, parts[3], "LON1");
  if (!(-90 <= g.lat0 && g.lat0 <= g.lat1 && g.lat1 <= 90))
    throw std::invalid_argument(quoted + "need -90 <= LAT0 <= LAT1 <= 90");
  if (!(g.lon0 <= g.lon1 && g.lon1 - g.lon0 <= 360))
    throw std::invalid_argument(quoted + "need LON0 <= LON1 <= LON0 + 360");
  return g;
}

geo_region region_of(const ref::geodetic_site& s) {
  return {s.latitude_deg, s.latitude_deg, s.longitude_deg, s.longitude_deg, s.altitude_km};
}

region_field sample_region(std::span<const ref::wmm_model> models, const geo_region& region,
                           const ref::calendar_date& date) {
  const ref::wmm_model& m = ref::model_covering(models, ref::decimal_year(date));
  region_field f;
  f.region = region;
  f.date = date;
  f.model = m.name;
  f.min_total_nt = f.min_horizontal_nt = INFINITY;
  for (double lat : grid(region.lat0, region.lat1))
    for (double lon : grid(region.lon0, region.lon1)) {
      const ref::geomagnetic_field b = ref::wmm_field(m, {lat, lon, region.altitude_km}, date);
      ++f.points;
      f.min_total_nt = std::min(f.min_total_nt, b.total_nt);
      f.max_total_nt = std::max(f.max_total_nt, b.total_nt);
      f.max_abs_inclination_deg = std::max(f.max_abs_inclination_deg, std::abs(b.inclination_deg));
      f.min_horizontal_nt = std::min(f.min_horizontal_nt, b.horizontal_nt);
      f.caution_points += b.zone == ref::compass_zone::caution ? 1 : 0;
      f.blackout_points += b.zone == ref::compass_zone::blackout ? 1 : 0;
    }
  return f;
}

envelope region_envelope(const fixed::pipeline_spec& spec, const region_conditions& rc) {
  if (!(rc.counts_per_ut > 0) || !std::isfinite(rc.counts_per_ut))
    throw std::invalid_argument("counts per microtesla " + std::to_string(rc.counts_per_ut) +
                                ": must be a positive number");
  envelope e = default_envelope(spec);
  const double fits = e.max_field_counts;  // the largest |B| the spec's magnetometer holds
  e.min_field_counts = rc.field.min_total_nt * 1e-3 * rc.counts_per_ut;
  e.max_field_counts = rc.field.max_total_nt * 1e-3 * rc.counts_per_ut;
  e.max_inclination_deg = rc.field.max_abs_inclination_deg;
  if (e.max_field_counts > fits) {
    std::string what;
    appendf(what,
            "counts per microtesla %g: the region's strongest field, %.0f nT, is %.0f counts, "
            "more than the %d-bit magnetometer of %s holds (%.0f counts)",
            rc.counts_per_ut, rc.field.max_total_nt, e.max_field_counts, spec.mag_bits,
            spec.name.c_str(), fits);
    throw std::invalid_argument(what);
  }
  return e;
}

std::string region_text(const region_conditions& rc) {
  const region_field& f = rc.field;
  const geo_region& g = f.region;
  std::string t;
  appendf(t,
          "region: latitude %g..%g, longitude %g..%g deg, altitude %g km, %s on %s: %zu grid "
          "points (at most %g deg apart)\n",
          g.lat0, g.lat1, g.lon0, g.lon1, g.altitude_km, f.model.c_str(),
          ref::to_string(f.date).c_str(), f.points, kRegionGridDeg);
  const double k = rc.counts_per_ut * 1e-3;
  const double h_env =
      f.min_total_nt * std::cos(f.max_abs_inclination_deg * std::numbers::pi / 180.0);
  appendf(t,
          "  F %.0f..%.0f nT, |I| <= %.2f deg, weakest H %.0f nT; at %g counts/uT: |B| %.1f..%.1f "
          "counts, H_min = F_min cos(max |I|) = %.2f counts (grid's weakest H %.2f counts)\n",
          f.min_total_nt, f.max_total_nt, f.max_abs_inclination_deg, f.min_horizontal_nt,
          rc.counts_per_ut, f.min_total_nt * k, f.max_total_nt * k, h_env * k,
          f.min_horizontal_nt * k);
  if (f.caution_points + f.blackout_points > 0)
    appendf(t, "  compass zones: %zu caution (H < 6000 nT), %zu blackout (H < 2000 nT) points\n",
            f.caution_points, f.blackout_points);
  return t;
}

}  // namespace magfx::analysis
