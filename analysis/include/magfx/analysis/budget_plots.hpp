// The plots of `magfx budget --plot DIR`: per spec the measured error against the true heading
// and, from a word-length sweep, the analytic bound and the measured error against the
// calibrated / level fraction bits; data files, a gnuplot script and the PNGs it draws.
#pragma once

#include <string>
#include <vector>

#include "magfx/analysis/budget_report.hpp"

namespace magfx::analysis {

/// One point of the word-length sweep (degrees).
struct word_length_point {
  int field_frac = 0;  ///< calibrated.frac (= level.frac shifted alike)
  double bound_deg = 0, measured_max_deg = 0;
};

/// The spec with its calibrated and level fraction bits moved by -6..+4 (widths alike), each
/// bounded and cross-checked over max(20000, base.samples / 20) unsharded samples; widths the
/// spec refuses are left out.
std::vector<word_length_point> word_length_sweep(const fixed::pipeline_spec& spec,
                                                 const envelope& env,
                                                 const cross_check_options& base);

/// Writes DIR/SPEC-vs-heading.dat, DIR/SPEC-vs-wordlength.dat and DIR/SPEC.gp (DIR created if
/// missing) and runs gnuplot on the script; returns the PNG paths. Throws std::runtime_error
/// when gnuplot fails.
std::vector<std::string> write_budget_plots(const std::string& dir, const budget_run& run,
                                            const cross_check_options& base);

}  // namespace magfx::analysis
