// Simulated compass swings for the swing tests: a compass with a known deviation A..E read on
// known magnetic headings, with seeded noise, written in the formats of magfx/ref/swing_io.hpp.
#pragma once

#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "magfx/ref/deviation.hpp"
#include "magfx/ref/heading.hpp"
#include "magfx/ref/simulator.hpp"

namespace magfx::test_support {

/// The compass reading CK a compass with deviation `m` shows on magnetic heading MK: solves
/// CK + Delta(CK) = MK by fixed-point iteration (|dDelta/dCK| < 1 for small coefficients).
inline double compass_for(const ref::deviation_model& m, double mk) {
  double ck = mk;
  for (int i = 0; i < 200; ++i) ck = ref::wrap_deg(mk - m.delta(ck));
  return ck;
}

/// `headings` known headings evenly round the circle, `per_heading` readings each with Gaussian
/// noise of `sigma` degrees on the compass reading.
inline std::vector<ref::swing_point> simulated_swing(const ref::deviation_model& m, int headings,
                                                     int per_heading, double sigma,
                                                     std::mt19937_64& rng) {
  std::vector<ref::swing_point> out;
  for (int k = 0; k < headings; ++k) {
    const double mk = 360.0 * k / headings;
    for (int j = 0; j < per_heading; ++j)
      out.push_back({ref::wrap_deg(compass_for(m, mk) + sigma * ref::gaussian(rng)), mk});
  }
  return out;
}

/// The swing as a pairs file (known_deg,measured_deg) at `path`.
inline void write_pairs(const std::filesystem::path& path,
                        const std::vector<ref::swing_point>& swing) {
  std::ofstream f(path);
  f.precision(17);
  f << "known_deg,measured_deg\n";
  for (const auto& p : swing) f << p.magnetic_deg << "," << p.compass_deg << "\n";
}

/// A fresh folder under the build's temporary directory for one test.
inline std::filesystem::path scratch_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("magfx-" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace magfx::test_support
