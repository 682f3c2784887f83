// magfx swing: fit the residual deviation (eq. 4) to a compass swing, print the paper's table,
// write the deviation JSON of heading/vectors/budget/hdl (magfx/analysis/swing_report.hpp).
#include <iostream>
#include <stdexcept>
#include <string>

#include "magfx/analysis/heeling_plot.hpp"
#include "magfx/analysis/swing_report.hpp"
#include "magfx/ref/output_file.hpp"
#include "options.hpp"

namespace magfx::app {

int cmd_swing(int argc, char** argv) {
  analysis::swing_request q;
  command_options o(
      "magfx swing: fit the deviation A..E (eq. 4) to a compass swing (docs/swing.md)\n"
      "Input: a header naming known_deg and measured_deg (pairs, degrees), or known_deg, x, y, z\n"
      "with pitch_deg, roll_deg or ax, ay, az (raw samples, with --calib). Options");
  analysis::heeling_options heeling;
  std::string heeling_dir;
  o.add()("in", po::value(&q.in), "the swing file (CSV or blank-separated)")(
      "calib", po::value(&q.calib), "calibration JSON (magfx calibrate --out): raw swings");
  o.out(&q.out, "deviation JSON (A..E in degrees) for --deviation of the other commands", false);
  o.add()("plot", po::value(&q.plot_dir), "write the residual-deviation plot (gnuplot) to DIR")(
      "heeling-plot", po::value(&heeling_dir),
      "instead of a swing: plot the simulated heeling deviation (heading error against roll on "
      "N and S, with and without eq. 5) to DIR")(
      "inclination-deg", po::value(&heeling.inclination_deg)->default_value(65.0),
      "heeling plot: inclination of the simulated field");
  if (!o.parse(argc, argv)) return 0;
  ref::refuse_output_over_input("out", q.out, {{"in", q.in}, {"calib", q.calib}});
  if (!heeling_dir.empty()) {
    std::cout << "wrote " << analysis::write_heeling_plot(heeling_dir, heeling) << "\n";
    return 0;
  }
  if (q.in.empty()) throw std::invalid_argument("--in SWING is required (or --heeling-plot DIR)");
  std::cout << analysis::run_swing(q).text;
  return 0;
}

}  // namespace magfx::app
