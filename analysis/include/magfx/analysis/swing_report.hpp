// `magfx swing`: a compass swing (magfx/ref/swing_io.hpp) fitted to eq. 4 with standard errors,
// the paper's residual-deviation table, the deviation JSON the other commands take
// (magfx/ref/deviation_json.hpp) and a gnuplot plot of the residual-deviation curve.
//
//   swing_report r = run_swing({.in = "swing.csv", .out = "deviation.json", .plot_dir = "plots"});
//   std::cout << r.text;
#pragma once

#include <string>
#include <vector>

#include "magfx/ref/deviation.hpp"
#include "magfx/ref/swing_io.hpp"

namespace magfx::analysis {

struct swing_request {
  std::string in;        ///< the swing file
  std::string calib;     ///< calibration JSON, for a raw swing (empty: none)
  std::string out;       ///< deviation JSON to write (empty: none)
  std::string plot_dir;  ///< folder of the plot (empty: no plot)
};

struct swing_report {
  ref::swing_recording swing;
  ref::deviation_fit fit;
  std::string text;                ///< coefficients, fit quality, table, files written
  std::vector<std::string> files;  ///< what was written
};

/// The printed report of a fit: A..E with standard errors, RMS residual, condition number, and
/// the table of Delta at 0, 45, ..., 315 degrees with its standard errors.
std::string swing_text(const ref::swing_recording& swing, const ref::deviation_fit& fit);

/// Writes DIR/swing-curve.dat (the fitted Delta per degree), DIR/swing-table.dat (the table with
/// its standard errors), DIR/swing-points.dat (each observation's MK - CK), DIR/swing-deviation.gp
/// and runs gnuplot on it; returns the path of DIR/swing-deviation.png. Throws std::runtime_error
/// when gnuplot fails.
std::string write_swing_plot(const std::string& dir, const ref::swing_recording& swing,
                             const ref::deviation_fit& fit);

/// Reads, fits (ref::fit_deviation, whose refusals name the reason), writes and reports.
swing_report run_swing(const swing_request& request);

}  // namespace magfx::analysis
