// magfx swing: fit the residual deviation (eq. 4) to a compass swing, print the paper's table,
// write the deviation JSON of heading/vectors/budget/hdl (magfx/analysis/swing_report.hpp).
#include <iostream>
#include <string>

#include "magfx/analysis/swing_report.hpp"
#include "options.hpp"

namespace magfx::app {

int cmd_swing(int argc, char** argv) {
  analysis::swing_request q;
  command_options o(
      "magfx swing: fit the deviation A..E (eq. 4) to a compass swing (docs/swing.md)\n"
      "Input: a header naming known_deg and measured_deg (pairs, degrees), or known_deg, x, y, z\n"
      "with pitch_deg, roll_deg or ax, ay, az (raw samples, with --calib). Options");
  o.add()("in", po::value(&q.in)->required(), "the swing file (CSV or blank-separated)")(
      "calib", po::value(&q.calib), "calibration JSON (magfx calibrate --out): raw swings");
  o.out(&q.out, "deviation JSON (A..E in degrees) for --deviation of the other commands", false);
  o.add()("plot", po::value(&q.plot_dir), "write the residual-deviation plot (gnuplot) to DIR");
  if (!o.parse(argc, argv)) return 0;
  std::cout << analysis::run_swing(q).text;
  return 0;
}

}  // namespace magfx::app
