// World Magnetic Model synthesis: the main geomagnetic field at a geodetic (WGS-84) site and date,
// from the model's spherical harmonic expansion (docs/wmm.md has the equations and frames).
//
//   std::vector<wmm_model> models = load_wmm_models(shipped_path("data/wmm"));
//   const double t = decimal_year("2026-03-01");
//   geomagnetic_field b = wmm_field(model_covering(models, t), {48.1, 11.6, 0.5}, t);
//   double declination = b.declination_deg;        // east positive, for true_heading_deg()
//   if (b.zone == compass_zone::blackout) ...       // H < 2000 nT: no usable compass
#pragma once

#include "magfx/ref/wmm_model.hpp"

namespace magfx::ref {

/// A point on or above the WGS-84 ellipsoid.
struct geodetic_site {
  double latitude_deg = 0.0;   ///< geodetic, -90..90, north positive
  double longitude_deg = 0.0;  ///< east positive; any finite value (240 = -120)
  double altitude_km = 0.0;    ///< height above the ellipsoid, -10..1000 km
};

/// NOAA's compass usability zones by the horizontal intensity H.
enum class compass_zone {
  usable,    ///< H >= 6000 nT
  caution,   ///< 2000 nT <= H < 6000 nT: compass errors grow, use with care
  blackout,  ///< H < 2000 nT: the compass is unreliable
};
inline constexpr double kBlackoutHorizontalNt = 2000.0;
inline constexpr double kCautionHorizontalNt = 6000.0;

/// The zone of a horizontal intensity in nT.
compass_zone compass_zone_of(double horizontal_nt);
/// "usable", "caution" or "blackout".
const char* to_string(compass_zone zone);

/// The field in the local geodetic frame: x north, y east, z down (nT); angles in degrees.
struct geomagnetic_field {
  double x_nt = 0.0, y_nt = 0.0, z_nt = 0.0;
  double horizontal_nt = 0.0;    ///< H = sqrt(x^2 + y^2)
  double total_nt = 0.0;         ///< F = sqrt(H^2 + z^2)
  double declination_deg = 0.0;  ///< D = atan2(y, x), east of true north positive
  double inclination_deg = 0.0;  ///< I = atan2(z, H), positive downward
  compass_zone zone = compass_zone::usable;
};

/// The field of `model` at `site` on the decimal year `year` (secular variation linear from the
/// epoch). Throws std::invalid_argument naming the problem for a year outside the model's window
/// (with the window), or a latitude, longitude or altitude out of range or not finite.
geomagnetic_field wmm_field(const wmm_model& model, const geodetic_site& site, double year);
/// As above, the error naming the calendar date.
geomagnetic_field wmm_field(const wmm_model& model, const geodetic_site& site,
                            const calendar_date& date);

}  // namespace magfx::ref
