// `magfx swing`: fit, table, deviation JSON and plot of a compass swing (swing_report.hpp).
#include "magfx/analysis/swing_report.hpp"

#include <filesystem>
#include <optional>
#include <stdexcept>

#include "appendf.hpp"
#include "gnuplot.hpp"
#include "magfx/analysis/text_file.hpp"
#include "magfx/ref/calibration_json.hpp"
#include "magfx/ref/deviation_json.hpp"
#include "magfx/ref/heading.hpp"

namespace magfx::analysis {

namespace {

std::string curve_data(const ref::deviation_model& m) {
  std::string d = "# compass heading CK (deg)  fitted Delta (deg)\n";
  for (int ck = 0; ck <= 360; ++ck) appendf(d, "%d %.9g\n", ck, m.delta(ck));
  return d;
}

std::string table_data(const ref::deviation_fit& f) {
  std::string d = "# CK (deg)  Delta (deg)  standard error (deg; nan: n = 5)\n";
  for (const auto& e : f.table)
    appendf(d, "%g %.9g %.9g\n", e.compass_deg, e.delta_deg, e.standard_error_deg);
  return d;
}

std::string points_data(const ref::swing_recording& s) {
  std::string d = "# CK (deg)  observed MK - CK (deg, wrapped to [-180, 180))\n";
  for (const auto& p : s.points)
    appendf(d, "%.9g %.9g\n", p.compass_deg, ref::wrap_deg_signed(p.magnetic_deg - p.compass_deg));
  return d;
}

std::string swing_script(const std::string& stem) {
  return "set terminal pngcairo size 900,500\nset grid\nset output '" + stem +
         "-deviation.png'\nset xlabel 'compass heading CK (deg)'\nset ylabel 'deviation Delta "
         "(deg)'\nset xrange [0:360]\nset xtics 45\nset key outside right\nset title 'residual "
         "deviation from the swing (eq. 4)'\nplot '" +
         stem + "-curve.dat' u 1:2 w l lw 2 t 'fitted A..E', '" + stem +
         "-table.dat' u 1:2:3 w yerrorbars pt 7 t 'table (+-1 s.e.)', '" + stem +
         "-points.dat' u 1:2 w p pt 6 t 'observed MK - CK'\n";
}

}  // namespace

std::string swing_text(const ref::swing_recording& s, const ref::deviation_fit& f) {
  std::string t;
  appendf(t, "swing: %zu observations (%s), %d degrees of freedom\n", s.points.size(),
          ref::to_string(s.format), f.degrees_of_freedom);
  const auto& m = f.model;
  const auto& e = f.standard_error;
  appendf(t,
          "eq. 4 fit (degrees, +- 1 standard error):\n  A = %9.4f +- %.4f\n  B = %9.4f +- %.4f\n"
          "  C = %9.4f +- %.4f\n  D = %9.4f +- %.4f\n  E = %9.4f +- %.4f\n",
          m.A, e.A, m.B, e.B, m.C, e.C, m.D, e.D, m.E, e.E);
  appendf(t, "RMS residual %.4f deg, condition number %.3g\n", f.rms_residual_deg, f.condition);
  t += "residual deviation (the paper's table):\n  CK (deg)  Delta (deg)  s.e. (deg)\n";
  for (const auto& r : f.table)
    appendf(t, "  %8.0f  %11.4f  %10.4f\n", r.compass_deg, r.delta_deg, r.standard_error_deg);
  return t;
}

std::string write_swing_plot(const std::string& dir, const ref::swing_recording& s,
                             const ref::deviation_fit& f) {
  std::filesystem::create_directories(dir);
  const std::string stem = dir + "/swing";
  write_text_file(stem + "-curve.dat", curve_data(f.model));
  write_text_file(stem + "-table.dat", table_data(f));
  write_text_file(stem + "-points.dat", points_data(s));
  write_text_file(stem + "-deviation.gp", swing_script(stem));
  run_gnuplot(stem + "-deviation.gp");
  return stem + "-deviation.png";
}

swing_report run_swing(const swing_request& q) {
  swing_report r;
  std::optional<ref::sensor_calibration> cal;
  if (!q.calib.empty()) cal = ref::read_calibration_json(q.calib);
  r.swing = ref::read_swing(q.in, cal);
  try {
    r.fit = ref::fit_deviation(r.swing.points);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(q.in + ": " + e.what());  // the swing's file and the reason
  }
  r.text = swing_text(r.swing, r.fit);
  if (!q.out.empty()) {
    write_text_file(q.out, ref::deviation_to_json(r.fit.model));
    r.files.push_back(q.out);
  }
  if (!q.plot_dir.empty()) r.files.push_back(write_swing_plot(q.plot_dir, r.swing, r.fit));
  for (const auto& f : r.files) r.text += "wrote " + f + "\n";
  return r;
}

}  // namespace magfx::analysis
