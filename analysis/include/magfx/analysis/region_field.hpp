// The error budget for where the unit flies: the World Magnetic Model sampled over a
// latitude/longitude region on a date (a grid, docs/wmm.md "Budget for a region"), turned into
// the cross-check envelope and budget conditions of a spec through the sensor's counts per
// microtesla.
//
//   region_conditions rc{sample_region(models, parse_region("60,80,-180,180"), date), 10.9};
//   envelope env = region_envelope(spec, rc);          // then conditions_for(env), run_cross_check
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <string_view>

#include "magfx/analysis/cross_check.hpp"
#include "magfx/ref/wmm.hpp"

namespace magfx::analysis {

/// A latitude/longitude box in degrees: lat0 <= lat1 in -90..90, lon0 <= lon1 with
/// lon1 - lon0 <= 360 (east positive; -180..180 is the whole circle), at one altitude.
struct geo_region {
  double lat0 = 0, lat1 = 0, lon0 = 0, lon1 = 0;
  double altitude_km = 0;
};

/// "LAT0,LAT1,LON0,LON1". Throws std::invalid_argument quoting the text and naming the bad part
/// or the violated order.
geo_region parse_region(std::string_view text);
/// The one-point region of a site.
geo_region region_of(const ref::geodetic_site& site);

/// Grid spacing of sample_region, degrees of latitude and of longitude.
inline constexpr double kRegionGridDeg = 1.0;

/// The field over a region: extremes over the grid points.
struct region_field {
  geo_region region;
  ref::calendar_date date;
  std::string model;        ///< the WMM release covering the date
  std::size_t points = 0;   ///< grid points sampled
  double min_total_nt = 0;  ///< F
  double max_total_nt = 0;
  double max_abs_inclination_deg = 0;
  double min_horizontal_nt = 0;                         ///< the weakest H at a grid point
  std::size_t caution_points = 0, blackout_points = 0;  ///< NOAA zones (ref::compass_zone)
};

/// The field at every point of a grid over `region`: latitudes lat0..lat1 and longitudes
/// lon0..lon1 each split into equal steps of at most kRegionGridDeg, both ends included (a site:
/// one point). Throws std::invalid_argument for a date outside every model.
region_field sample_region(std::span<const ref::wmm_model> models, const geo_region& region,
                           const ref::calendar_date& date);

/// Counts per microtesla of the HMC5883L at its default gain (1090 counts per gauss), the
/// magnetometer of the shipped sunsided recording: the default of `magfx budget --counts-per-ut`.
inline constexpr double kDefaultCountsPerMicrotesla = 10.9;

/// A region's field and the sensor scale that turns it into counts.
struct region_conditions {
  region_field field;
  double counts_per_ut = kDefaultCountsPerMicrotesla;
};

/// default_envelope(spec) with the field from the region: |B| from F_min to F_max (counts) and
/// inclination within +-max |I|, so h_min() = F_min cos(max |I|) <= H at every grid point. Throws
/// std::invalid_argument naming the value when counts_per_ut is not positive or F_max does not
/// fit the spec's magnetometer.
envelope region_envelope(const fixed::pipeline_spec& spec, const region_conditions& rc);

/// What `magfx budget` prints about the region: grid, field range, zones, H_min in counts.
std::string region_text(const region_conditions& rc);

}  // namespace magfx::analysis
