// The world map of a spec's analytic heading bound: the datapath bound (docs/error-budget.md) at
// every point of a latitude/longitude grid, evaluated at the WMM's H and F there in counts, with
// NOAA's caution and blackout zones; the region where the bound stays within a number of LSB;
// data files, gnuplot script and the heat map PNG (`magfx budget --world-map DIR`).
#pragma once

#include <span>
#include <string>
#include <vector>

#include "magfx/analysis/region_field.hpp"
#include "magfx/fixed/pipeline_spec.hpp"

namespace magfx::analysis {

/// Grid spacing of the world map, degrees of latitude and longitude.
inline constexpr double kWorldMapGridDeg = 1.0;

struct world_map_point {
  double latitude_deg = 0, longitude_deg = 0;
  double horizontal_nt = 0, total_nt = 0;
  double bound_lsb = 0;  ///< datapath heading bound at this point's H and F
  ref::compass_zone zone = ref::compass_zone::usable;
};

struct world_map {
  std::string spec;
  std::string model;
  ref::calendar_date date;
  double counts_per_ut = kDefaultCountsPerMicrotesla;
  double lsb_deg = 0;
  int latitudes = 0, longitudes = 0;    ///< grid size; points are latitude-major
  std::vector<world_map_point> points;  ///< latitude -90..90, longitude -180..180
};

/// The bound over the globe (altitude 0) on `date`; the budget's other conditions (matrix norms,
/// deviation, |M| range) are those of region_envelope over the whole map. Throws as
/// region_envelope when the strongest field does not fit the spec's magnetometer.
world_map bound_map(const fixed::pipeline_spec& spec, std::span<const ref::wmm_model> models,
                    const ref::calendar_date& date, double counts_per_ut);

/// Where the bound stays within `limit_lsb`: the share of the Earth's surface, the band of
/// latitudes around the equator where it holds at every longitude, and the horizontal field
/// below which it fails, as text.
std::string map_summary(const world_map& map, double limit_lsb);

/// Writes DIR/SPEC-world-map.dat (lat lon H F bound_deg, one latitude row per block),
/// DIR/SPEC-world-map.gp and runs gnuplot; returns the path of DIR/SPEC-world-map.png: the bound
/// in degrees on a log colour scale, the caution (H = 6000 nT) and blackout (H = 2000 nT) zone
/// boundaries, and the contour where the bound is `limit_lsb`.
std::string write_world_map(const std::string& dir, const world_map& map, double limit_lsb);

}  // namespace magfx::analysis
