// Residual spread, NXP-style fit error and sphere coverage of a calibration.
#include "magfx/ref/fit_quality.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace magfx::ref {

int coverage_cell(const vec3& d) {
  // Bands uniform in z (Archimedes: equal area), sectors uniform in longitude.
  const double z = std::clamp(d.z(), -1.0, 1.0);
  int band = static_cast<int>(std::floor((z + 1.0) * 0.5 * coverage_bands));
  band = std::clamp(band, 0, coverage_bands - 1);
  const double pi = 3.14159265358979323846;
  const double lon = std::atan2(d.y(), d.x());  // (-pi, pi]
  int sector = static_cast<int>(std::floor((lon + pi) / (2 * pi) * coverage_sectors));
  sector = std::clamp(sector, 0, coverage_sectors - 1);
  return band * coverage_sectors + sector;
}

double sphere_coverage(const std::vector<vec3>& raw, const sensor_calibration& calibration) {
  std::array<bool, coverage_cells> hit{};
  for (const vec3& m : raw) {
    const vec3 c = calibration.apply(m);
    const double n = c.norm();
    if (n > 0 && std::isfinite(n)) hit[static_cast<std::size_t>(coverage_cell(c / n))] = true;
  }
  return static_cast<double>(std::count(hit.begin(), hit.end(), true)) / coverage_cells;
}

fit_quality measure_quality(const std::vector<vec3>& raw, const sensor_calibration& calibration) {
  fit_quality q;
  q.samples = raw.size();
  if (raw.empty()) return q;
  const double n = static_cast<double>(raw.size());
  const double r2 = calibration.field_radius * calibration.field_radius;
  // Two passes, so a tiny spread is not lost to cancellation.
  std::vector<double> len(raw.size());
  double sum = 0, nxp = 0;
  for (std::size_t i = 0; i < raw.size(); ++i) {
    const double len_sq = calibration.apply(raw[i]).squaredNorm();
    len[i] = std::sqrt(len_sq);
    sum += len[i];
    nxp += (len_sq - r2) * (len_sq - r2);
  }
  const double mean = sum / n;
  double var = 0;
  for (double l : len) var += (l - mean) * (l - mean);
  var /= n;
  q.residual_spread_pct = 100.0 * std::sqrt(var) / mean;
  q.fit_error_pct = 100.0 * std::sqrt(nxp / n) / (2.0 * r2);
  q.coverage = sphere_coverage(raw, calibration);
  return q;
}

}  // namespace magfx::ref
