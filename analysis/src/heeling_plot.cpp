// The heeling-deviation plot (heeling_plot.hpp).
#include "magfx/analysis/heeling_plot.hpp"

#include <cmath>
#include <filesystem>
#include <numbers>

#include "appendf.hpp"
#include "gnuplot.hpp"
#include "magfx/analysis/text_file.hpp"
#include "magfx/ref/heading.hpp"
#include "magfx/ref/simulator.hpp"
#include "magfx/ref/tilt.hpp"

namespace magfx::analysis {

namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;

/// Errors without and with tilt compensation of one simulated reading.
std::pair<double, double> errors(ref::sensor_simulator& sim, double heading_deg,
                                 const ref::attitude_angles& att) {
  const ref::sim_sample s = sim.sample({heading_deg * kRadPerDeg, att});
  const double level = ref::heading_deg(s.raw);  // a level compass: no tilt compensation
  const double eq5 = ref::heading_deg(ref::tilt_compensate(s.raw, att));
  return {ref::wrap_deg_signed(level - heading_deg), ref::wrap_deg_signed(eq5 - heading_deg)};
}

}  // namespace

std::vector<heeling_row> heeling_deviation(const heeling_options& o) {
  ref::sensor_simulator sim({50.0, o.inclination_deg, 0.0}, ref::sensor_model{}, 1);
  std::vector<heeling_row> rows;
  const auto n = static_cast<int>(std::floor(o.max_roll_deg));
  for (int r = -n; r <= n; ++r) {
    const ref::attitude_angles att{o.pitch_deg * kRadPerDeg, r * kRadPerDeg};
    heeling_row row;
    row.roll_deg = r;
    std::tie(row.north_uncompensated, row.north_compensated) = errors(sim, 0.0, att);
    std::tie(row.south_uncompensated, row.south_compensated) = errors(sim, 180.0, att);
    rows.push_back(row);
  }
  return rows;
}

std::string write_heeling_plot(const std::string& dir, const heeling_options& o) {
  std::filesystem::create_directories(dir);
  const std::string stem = dir + "/heeling-deviation";
  std::string d =
      "# roll (deg)  heading error (deg): N uncompensated, N eq. 5, S uncompensated, S eq. 5\n";
  for (const heeling_row& r : heeling_deviation(o))
    appendf(d, "%g %.9g %.9g %.9g %.9g\n", r.roll_deg, r.north_uncompensated, r.north_compensated,
            r.south_uncompensated, r.south_compensated);
  write_text_file(stem + ".dat", d);
  std::string gp;
  appendf(gp,
          "set terminal pngcairo size 900,550\nset grid\nset output '%s.png'\n"
          "set xlabel 'roll (deg, right wing down positive)'\nset ylabel 'heading error (deg)'\n"
          "set key top left\nset title \"heeling deviation: heading error against roll, "
          "inclination %g deg, pitch %g deg\\n(simulated ideal sensor; with eq. 5 the error is "
          "zero)\"\nplot '%s.dat' u 1:2 w l lw 2 t 'N, no tilt compensation', "
          "'' u 1:4 w l lw 2 t 'S, no tilt compensation', "
          "'' u 1:3 w lp pt 6 pi 5 t 'N, tilt-compensated (eq. 5)', "
          "'' u 1:5 w lp pt 4 pi 5 t 'S, tilt-compensated (eq. 5)'\n",
          stem.c_str(), o.inclination_deg, o.pitch_deg, stem.c_str());
  write_text_file(stem + ".gp", gp);
  run_gnuplot(stem + ".gp");
  return stem + ".png";
}

}  // namespace magfx::analysis
