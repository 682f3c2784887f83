// The paper's heeling deviation, shown with the simulator: the heading error of a compass rolled
// on a northerly and a southerly heading, without tilt compensation (the level-compass reading
// atan2 of the body field) and with it (eq. 5 with the true attitude). It shows what eq. 5
// removes: the roll error grows with tan(inclination) and flips sign between N and S.
#pragma once

#include <string>
#include <vector>

namespace magfx::analysis {

/// Heading errors (degrees, wrapped to [-180, 180)) at one roll angle.
struct heeling_row {
  double roll_deg = 0;
  double north_uncompensated = 0, north_compensated = 0;
  double south_uncompensated = 0, south_compensated = 0;
};

/// What the plot simulates.
struct heeling_options {
  double inclination_deg = 65.0;  ///< dip of the simulated field
  double max_roll_deg = 45.0;     ///< roll from -this to +this in 1-degree steps
  double pitch_deg = 0.0;
};

/// The rows from an ideal simulated sensor (no iron, no noise) at magnetic headings 0 and 180.
std::vector<heeling_row> heeling_deviation(const heeling_options& options);

/// Writes DIR/heeling-deviation.dat, DIR/heeling-deviation.gp and runs gnuplot; returns the path
/// of DIR/heeling-deviation.png.
std::string write_heeling_plot(const std::string& dir, const heeling_options& options);

}  // namespace magfx::analysis
