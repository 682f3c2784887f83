// World Magnetic Model synthesis (docs/wmm.md): geodetic to geocentric spherical coordinates,
// Schmidt semi-normalised associated Legendre functions, the field's spherical harmonic sums, and
// the rotation back to the geodetic north-east-down frame.
#include "magfx/ref/wmm.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace magfx::ref {

namespace {
constexpr double kWgs84SemiMajorKm = 6378.137;
constexpr double kWgs84Flattening = 1.0 / 298.257223563;
constexpr double kWgs84EccentricitySq = kWgs84Flattening * (2.0 - kWgs84Flattening);
constexpr double kReferenceRadiusKm = 6371.2;  // the model's geomagnetic reference radius a
constexpr double kMinAltitudeKm = -10.0, kMaxAltitudeKm = 1000.0;
constexpr double kRadPerDeg = std::numbers::pi / 180.0;

void check_site(const geodetic_site& s) {
  auto fail = [](const char* what, double value, const char* range) {
    char text[160];
    std::snprintf(text, sizeof text, "wmm_field: %s %g is not in %s", what, value, range);
    throw std::invalid_argument(text);
  };
  if (!(std::abs(s.latitude_deg) <= 90.0))
    fail("latitude", s.latitude_deg, "-90..90 degrees (geodetic, north positive)");
  if (!std::isfinite(s.longitude_deg)) fail("longitude", s.longitude_deg, "the finite numbers");
  if (!(kMinAltitudeKm <= s.altitude_km && s.altitude_km <= kMaxAltitudeKm))
    fail("altitude", s.altitude_km, "-10..1000 km above the WGS-84 ellipsoid");
}

// A model built by hand (not parsed) could hold fewer coefficients than its degree needs.
void check_model(const wmm_model& m) {
  const bool degree_ok = 1 <= m.n_max && m.n_max <= 20;
  const std::size_t count = degree_ok ? wmm_index(m.n_max + 1, 0) : 0;
  if (!degree_ok || m.g.size() != count || m.h.size() != count || m.g_dot.size() != count ||
      m.h_dot.size() != count)
    throw std::invalid_argument("wmm_field: model " + m.name + " of degree " +
                                std::to_string(m.n_max) +
                                " does not hold (n_max + 1)(n_max + 2) / 2 coefficients per set");
}

void check_window(const wmm_model& model, double year, const std::string& when) {
  if (model.covers(year)) return;
  throw std::invalid_argument("wmm_field: date " + when + " is outside the validity window of " +
                              model.describe());
}

std::string year_text(double year) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f (decimal year)", year);
  return text;
}

struct GeocentricPosition {
  double radius_km;
  double latitude_rad;  // geocentric latitude phi'
};

// The WGS-84 ellipsoid's prime vertical radius gives the point's cylindrical coordinates p, z.
GeocentricPosition geocentric(const geodetic_site& s) {
  const double lat = s.latitude_deg * kRadPerDeg;
  const double sin_lat = std::sin(lat);
  const double rc = kWgs84SemiMajorKm / std::sqrt(1.0 - kWgs84EccentricitySq * sin_lat * sin_lat);
  const double p = (rc + s.altitude_km) * std::cos(lat);
  const double z = (rc * (1.0 - kWgs84EccentricitySq) + s.altitude_km) * sin_lat;
  return {std::hypot(p, z), std::atan2(z, p)};
}

// Schmidt semi-normalised P(n, m)(sin phi') = cos^m phi' * q(n, m), with q and dq = dq/d(sin phi')
// by the standard recursions in n. Factoring out cos^m keeps every term finite at the poles.
struct ReducedLegendre {
  std::vector<double> q, dq;
};

ReducedLegendre reduced_legendre(int n_max, double t) {
  ReducedLegendre l{std::vector<double>(wmm_index(n_max + 1, 0)),
                    std::vector<double>(wmm_index(n_max + 1, 0))};
  l.q[wmm_index(0, 0)] = 1.0;
  for (int m = 0; m <= n_max; ++m) {
    // q(m, m) = sqrt((2m - 1) / 2m) q(m - 1, m - 1), except q(1, 1) = 1: Schmidt's sqrt 2 for m > 0
    if (m >= 1)
      l.q[wmm_index(m, m)] =
          m == 1 ? 1.0 : std::sqrt((2.0 * m - 1.0) / (2.0 * m)) * l.q[wmm_index(m - 1, m - 1)];
    for (int n = m + 1; n <= n_max; ++n) {
      const double k1 = 2.0 * n - 1.0;
      const double k2 = std::sqrt(static_cast<double>((n - 1) * (n - 1) - m * m));
      const double norm = std::sqrt(static_cast<double>(n * n - m * m));
      const double q2 = n - 2 >= m ? l.q[wmm_index(n - 2, m)] : 0.0;
      const double dq2 = n - 2 >= m ? l.dq[wmm_index(n - 2, m)] : 0.0;
      const double q1 = l.q[wmm_index(n - 1, m)], dq1 = l.dq[wmm_index(n - 1, m)];
      l.q[wmm_index(n, m)] = (k1 * t * q1 - k2 * q2) / norm;
      l.dq[wmm_index(n, m)] = (k1 * (q1 + t * dq1) - k2 * dq2) / norm;
    }
  }
  return l;
}

struct SphericalField {
  double north, east, down;  // X', Y', Z' in the geocentric spherical frame, nT
};

// With P = u^m q (u = cos phi', t = sin phi'), P / u = u^(m-1) q and dP/dphi' = -m t u^(m-1) q +
// u^(m+1) dq, so no division by cos phi' is needed:
//   X' = -sum (a/r)^(n+2) (g cos m lon + h sin m lon) dP/dphi'
//   Y' =  sum (a/r)^(n+2) m (g sin m lon - h cos m lon) P / cos phi'
//   Z' = -sum (n+1) (a/r)^(n+2) (g cos m lon + h sin m lon) P
SphericalField spherical_field(const wmm_model& model, double dt_years, GeocentricPosition pos,
                               double longitude_rad) {
  const double t = std::sin(pos.latitude_rad), u = std::cos(pos.latitude_rad);
  const ReducedLegendre l = reduced_legendre(model.n_max, t);
  SphericalField b{0.0, 0.0, 0.0};
  const double ratio = kReferenceRadiusKm / pos.radius_km;
  double radial = ratio * ratio;  // (a/r)^(n+2), advanced once per degree
  for (int n = 1; n <= model.n_max; ++n) {
    radial *= ratio;
    double u_m = 1.0, u_m_minus_1 = 0.0;  // u^m and u^(m-1) (0 for m = 0, where it has factor m)
    for (int m = 0; m <= n; ++m) {
      const std::size_t i = wmm_index(n, m);
      const double g = model.g[i] + dt_years * model.g_dot[i];
      const double h = model.h[i] + dt_years * model.h_dot[i];
      const double cos_ml = std::cos(m * longitude_rad), sin_ml = std::sin(m * longitude_rad);
      const double in_phase = g * cos_ml + h * sin_ml;
      const double dp = -m * t * u_m_minus_1 * l.q[i] + u_m * u * l.dq[i];
      b.north -= radial * in_phase * dp;
      b.east += radial * m * (g * sin_ml - h * cos_ml) * u_m_minus_1 * l.q[i];
      b.down -= (n + 1) * radial * in_phase * u_m * l.q[i];
      u_m_minus_1 = u_m;
      u_m *= u;
    }
  }
  return b;
}

// Rotates the spherical components by psi = phi' - phi into the geodetic frame and derives H, F,
// D, I and the compass zone.
geomagnetic_field geodetic_field(SphericalField b, double psi) {
  geomagnetic_field f;
  f.x_nt = b.north * std::cos(psi) - b.down * std::sin(psi);
  f.y_nt = b.east;
  f.z_nt = b.north * std::sin(psi) + b.down * std::cos(psi);
  f.horizontal_nt = std::hypot(f.x_nt, f.y_nt);
  f.total_nt = std::hypot(f.horizontal_nt, f.z_nt);
  f.declination_deg = std::atan2(f.y_nt, f.x_nt) / kRadPerDeg;
  f.inclination_deg = std::atan2(f.z_nt, f.horizontal_nt) / kRadPerDeg;
  f.zone = compass_zone_of(f.horizontal_nt);
  return f;
}

geomagnetic_field synthesise(const wmm_model& model, const geodetic_site& site, double year) {
  const GeocentricPosition pos = geocentric(site);
  const SphericalField b =
      spherical_field(model, year - model.epoch, pos, site.longitude_deg * kRadPerDeg);
  return geodetic_field(b, pos.latitude_rad - site.latitude_deg * kRadPerDeg);
}
}  // namespace

compass_zone compass_zone_of(double horizontal_nt) {
  if (horizontal_nt < kBlackoutHorizontalNt) return compass_zone::blackout;
  if (horizontal_nt < kCautionHorizontalNt) return compass_zone::caution;
  return compass_zone::usable;
}

const char* to_string(compass_zone zone) {
  switch (zone) {
    case compass_zone::usable:
      return "usable";
    case compass_zone::caution:
      return "caution";
    case compass_zone::blackout:
      return "blackout";
  }
  return "unknown";
}

geomagnetic_field wmm_field(const wmm_model& model, const geodetic_site& site, double year) {
  check_model(model);
  check_site(site);
  if (!std::isfinite(year))
    throw std::invalid_argument("wmm_field: the decimal year is not finite");
  check_window(model, year, year_text(year));
  return synthesise(model, site, year);
}

geomagnetic_field wmm_field(const wmm_model& model, const geodetic_site& site,
                            const calendar_date& date) {
  check_model(model);
  check_site(site);
  const double year = decimal_year(date);
  check_window(model, year, to_string(date));
  return synthesise(model, site, year);
}

}  // namespace magfx::ref
