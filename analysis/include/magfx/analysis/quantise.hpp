// Quantising a reference calibration and deviation model into a spec's coefficient formats, with
// the quantisation error reported.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>

#include "magfx/fixed/heading_pipeline.hpp"
#include "magfx/ref/calibration.hpp"
#include "magfx/ref/deviation.hpp"

namespace magfx::analysis {

/// The reference constants that a fixed pipeline needs.
struct reference_constants {
  std::array<ref::sensor_calibration, 2> calibration{};  ///< [1] only for dual-sensor specs
  ref::deviation_model deviation{};                      ///< degrees
  double declination_deg = 0.0;                          ///< east positive
};

/// Largest quantisation error of each coefficient group, in the units named.
struct quantisation_report {
  double offset_counts = 0.0;  ///< max |MR0 - quantised|, raw counts
  double matrix_abs = 0.0;     ///< max |MR_ij - quantised| (MR is dimensionless)
  double deviation_lsb = 0.0;  ///< max over A..E and declination, heading LSBs
  std::string text() const;    ///< one line per group, for the command line
};

/// Rounds every constant to its format with the format's rounding. A constant that does not
/// fit its format is refused (fixed::spec_error naming it, its value and the format) rather
/// than saturated: a clipped coefficient would silently give a wrong heading.
fixed::pipeline_constants quantise(const fixed::pipeline_spec& spec, const reference_constants& ref,
                                   quantisation_report* report = nullptr);

/// The constants back as the reference sees them (exact): what the datapath cross-check feeds to
/// the reference so that it isolates the datapath's own error.
reference_constants dequantise(const fixed::pipeline_spec& spec,
                               const fixed::pipeline_constants& k);

}  // namespace magfx::analysis
