// The world map of a spec's analytic heading bound (world_map.hpp).
#include "magfx/analysis/world_map.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>

#include "appendf.hpp"
#include "gnuplot.hpp"
#include "magfx/analysis/text_file.hpp"

namespace magfx::analysis {

namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;

/// The largest |latitude| band around the equator whose every grid row keeps the bound.
double band_deg(const world_map& m, double limit_lsb) {
  const auto row = static_cast<std::size_t>(m.longitudes);
  auto row_ok = [&](int i) {
    const auto first =
        m.points.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(i) * row);
    return std::all_of(first, first + static_cast<std::ptrdiff_t>(row),
                       [&](const world_map_point& p) { return p.bound_lsb <= limit_lsb; });
  };
  const int equator = m.latitudes / 2;
  int k = 0;
  while (equator - k - 1 >= 0 && equator + k + 1 < m.latitudes && row_ok(equator - k - 1) &&
         row_ok(equator + k + 1))
    ++k;
  return row_ok(equator) ? k * kWorldMapGridDeg : -1;
}

/// Writes the contour of `column` at `level` to `out` (a gnuplot table pass).
void contour_pass(std::string& gp, const std::string& stem, const char* out, int column,
                  double level) {
  appendf(gp,
          "set table '%s-%s.dat'\nset cntrparam levels discrete %.9g\n"
          "splot '%s-world-map.dat' u 2:1:%d w l\nunset table\n",
          stem.c_str(), out, level, stem.c_str(), column);
}

std::string map_script(const std::string& stem, const world_map& m, double limit_lsb) {
  std::string gp = "set view map\nunset surface\nset contour base\n";
  contour_pass(gp, stem, "caution", 3, ref::kCautionHorizontalNt);
  contour_pass(gp, stem, "blackout", 3, ref::kBlackoutHorizontalNt);
  contour_pass(gp, stem, "limit", 5, limit_lsb * m.lsb_deg);
  appendf(gp,
          "unset contour\nset surface\nset terminal pngcairo size 1200,700\n"
          "set output '%s-world-map.png'\nset xrange [-180:180]\nset yrange [-90:90]\n"
          "set xtics 30\nset ytics 30\nset xlabel 'longitude (deg)'\nset ylabel 'latitude "
          "(deg)'\nset logscale cb\nset cblabel 'datapath heading bound (deg)'\n"
          "set palette rgb 33,13,10\nset key below\nset bmargin 6\n"
          "set title \"%s: analytic datapath heading bound at the WMM field\\n%s on %s, "
          "altitude 0, %g counts/uT\"\n",
          stem.c_str(), m.spec.c_str(), m.model.c_str(), ref::to_string(m.date).c_str(),
          m.counts_per_ut);
  appendf(gp,
          "plot '%s-world-map.dat' u 2:1:5 w image notitle, "
          "'%s-caution.dat' u 1:2 w l lc rgb 'black' lw 1.5 t 'caution: H = 6000 nT', "
          "'%s-blackout.dat' u 1:2 w l lc rgb 'red' lw 2 t 'blackout: H = 2000 nT', "
          "'%s-limit.dat' u 1:2 w l lc rgb 'white' lw 2 dt 2 t 'bound = %g LSB (%.3g deg)'\n",
          stem.c_str(), stem.c_str(), stem.c_str(), stem.c_str(), limit_lsb, limit_lsb * m.lsb_deg);
  return gp;
}

}  // namespace

world_map bound_map(const fixed::pipeline_spec& spec, std::span<const ref::wmm_model> models,
                    const ref::calendar_date& date, double counts_per_ut) {
  const region_conditions world{sample_region(models, {-90, 90, -180, 180, 0}, date),
                                counts_per_ut};
  const budget_model bm(spec, conditions_for(region_envelope(spec, world)));
  const ref::wmm_model& model = ref::model_covering(models, ref::decimal_year(date));
  world_map m{
      spec.name, model.name, date, counts_per_ut, 360.0 / std::ldexp(1.0, spec.heading_bits),
      0,         0,          {}};
  m.latitudes = static_cast<int>(std::lround(180 / kWorldMapGridDeg)) + 1;
  m.longitudes = static_cast<int>(std::lround(360 / kWorldMapGridDeg)) + 1;
  const double k = counts_per_ut * 1e-3;
  for (int i = 0; i < m.latitudes; ++i)
    for (int j = 0; j < m.longitudes; ++j) {
      world_map_point p;
      p.latitude_deg = -90 + i * kWorldMapGridDeg;
      p.longitude_deg = -180 + j * kWorldMapGridDeg;
      const auto b = ref::wmm_field(model, {p.latitude_deg, p.longitude_deg, 0}, date);
      p.horizontal_nt = b.horizontal_nt;
      p.total_nt = b.total_nt;
      p.zone = b.zone;
      p.bound_lsb = bm.at(b.horizontal_nt * k, b.total_nt * k, budget_scope::datapath).heading_lsb;
      m.points.push_back(p);
    }
  return m;
}

std::string map_summary(const world_map& m, double limit_lsb) {
  double area = 0, kept = 0, weakest_kept = INFINITY, strongest_failed = 0;
  for (const auto& p : m.points) {
    const double w = std::cos(p.latitude_deg * kRadPerDeg);  // area of a grid cell
    area += w;
    if (p.bound_lsb <= limit_lsb) {
      kept += w;
      weakest_kept = std::min(weakest_kept, p.horizontal_nt);
    } else {
      strongest_failed = std::max(strongest_failed, p.horizontal_nt);
    }
  }
  std::string t;
  appendf(t,
          "%s keeps its %g-LSB (%.3g deg) datapath bound on %.1f%% of the Earth's surface (%s on "
          "%s, %g counts/uT, %g-degree grid): wherever H > %.0f nT, nowhere with H < %.0f nT",
          m.spec.c_str(), limit_lsb, limit_lsb * m.lsb_deg, 100 * kept / area, m.model.c_str(),
          ref::to_string(m.date).c_str(), m.counts_per_ut, kWorldMapGridDeg, strongest_failed,
          weakest_kept);
  const double band = band_deg(m, limit_lsb);
  if (band >= 0)
    appendf(t, "; at every longitude within %g deg of the equator.\n", band);
  else
    t += "; not at every longitude of the equator.\n";
  return t;
}

std::string write_world_map(const std::string& dir, const world_map& m, double limit_lsb) {
  std::filesystem::create_directories(dir);
  const std::string stem = dir + "/" + m.spec;
  std::string d = "# latitude longitude H_nT F_nT datapath_bound_deg\n";
  for (std::size_t i = 0; i < m.points.size(); ++i) {
    const auto& p = m.points[i];
    if (i > 0 && i % static_cast<std::size_t>(m.longitudes) == 0) d += "\n";
    appendf(d, "%g %g %.1f %.1f %.6g\n", p.latitude_deg, p.longitude_deg, p.horizontal_nt,
            p.total_nt, p.bound_lsb * m.lsb_deg);
  }
  write_text_file(stem + "-world-map.dat", d);
  write_text_file(stem + "-world-map.gp", map_script(stem, m, limit_lsb));
  run_gnuplot(stem + "-world-map.gp");
  return stem + "-world-map.png";
}

}  // namespace magfx::analysis
