// `magfx cordic`'s two runs as one call each (the command only parses its options): the sweep of
// one configuration named as the options name it, and the accuracy document written to a file.
//
//   magfx::analysis::cordic_sweep_request q;  // 16 bits, sized, half-to-even
//   const bool ok = magfx::analysis::run_cordic_sweep(q, nullptr);  // prints the report
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "magfx/analysis/cordic_report.hpp"
#include "magfx/fixed/cordic_atan2.hpp"

namespace magfx::analysis {

/// `magfx cordic --sweep` as its options name it: the sizing of (input_bits, angle_bits), each
/// given field overriding it.
struct cordic_sweep_request {
  int input_bits = 16, angle_bits = 16;
  std::optional<int> iterations, xy_guard_bits, angle_guard_bits;
  std::string rounding = "half-to-even";  ///< a rounding.hpp name, '-' or '_' between words
  unsigned threads = 1;
  std::string json;  ///< also write the configuration, verdict and report as JSON here
};

/// The request's configuration; std::invalid_argument naming the option (--rounding) or all
/// five sizes as options when it is not a valid one.
fixed::cordic_atan2_config cordic_config(const cordic_sweep_request& q);

/// Sweeps the request's configuration: a header line, then the report, on stdout; the JSON file
/// when asked (a JSON path that cannot be written is refused before the sweep, by a
/// std::runtime_error naming it). True when it passed (batch equals scalar, no error above the
/// budget).
bool run_cordic_sweep(const cordic_sweep_request& q,
                      const std::function<void(std::uint64_t, std::uint64_t)>& progress);

/// Writes the accuracy document (cordic_accuracy_document) to `path` ("-": stdout; a file is
/// named on stderr once written), logging each configuration on stderr unless `o.log` is set.
/// A path that cannot be written is refused before the run (std::runtime_error naming it). False
/// when stdout refused the text.
bool write_cordic_accuracy(const std::string& path, cordic_table_options o);

}  // namespace magfx::analysis
