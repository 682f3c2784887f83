// `magfx cordic` as library calls: the exhaustive accuracy sweep of one bit-exact CORDIC atan2
// configuration with its report, and the generated document docs/cordic-accuracy.md (max and
// RMS error against the exact atan2 for the sized default and one-parameter variations).
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "magfx/fixed/cordic_atan2.hpp"

namespace magfx::analysis {

/// "input_bits=16 angle_bits=16 iterations=... (datapath D bits, accumulator A bits)".
std::string describe(const fixed::cordic_atan2_config& c);

struct cordic_sweep_report {
  bool ok = false;   ///< batch equals scalar and no error above the budget
  std::string text;  ///< the per-octave table and the summary lines
};

/// Every pair of input_bits-bit inputs (input_bits <= 16, else std::invalid_argument), folded by
/// symmetry (cordic_sweep_folded); `progress(done, total)` counts rows of representatives.
cordic_sweep_report cordic_sweep(const fixed::cordic_atan2_config& cfg, unsigned threads,
                                 const std::function<void(std::uint64_t, std::uint64_t)>& progress);

/// The parameters of docs/cordic-accuracy.md.
struct cordic_table_options {
  std::string command_line;  ///< recorded in the document ("magfx cordic --table ...")
  std::string version;       ///< magfx version, recorded alike
  unsigned threads = 1;
  std::uint64_t sample_rows = 1024;  ///< rows of 4096 pairs sampled for 20 and 24 bits
  std::uint64_t seed = 20261213;
  std::function<void(const std::string&)> log;  ///< one line per configuration done (optional)
};

/// The whole Markdown document (12 and 16-bit exhaustive, 20 and 24 bits sampled).
std::string cordic_accuracy_document(const cordic_table_options& o);

}  // namespace magfx::analysis
