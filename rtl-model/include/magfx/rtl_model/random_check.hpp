// `magfx rtl` as a library call: an rtl-model architecture of a spec over seeded random inputs
// (raw inputs uniform over their full widths, binary angles uniform over the turn), checked
// output by output against fixed::heading_pipeline, with switching activity, register width
// checks and an optional VCD of the first samples; and the report the command prints.
//
//   random_check_options o;
//   o.samples = 100000;
//   random_check_report r = random_check(spec, constants, architecture::serial, o);
#pragma once

#include <cstdint>
#include <random>
#include <string>

#include "magfx/fixed/heading_pipeline.hpp"
#include "magfx/fixed/pipeline_spec.hpp"
#include "magfx/rtl_model/clocked.hpp"

namespace magfx::rtl_model {

struct random_check_options {
  std::uint64_t samples = 100000;  ///< random samples simulated (at least 1)
  std::uint64_t seed = 1;
  std::string vcd;  ///< VCD file of the first vcd_samples samples (empty: none)
  std::uint64_t vcd_samples = 32;
  std::size_t top = 10;  ///< registers listed by toggle count
  bool listing = false;  ///< also list every stage / microcode word and register
};

struct random_check_report {
  std::uint64_t mismatches = 0, width_violations = 0;
  std::string text;      ///< latency, throughput, resources, activity, equivalence
  std::string problems;  ///< the first mismatches, one line each (for stderr)
  [[nodiscard]] bool ok() const { return mismatches == 0 && width_violations == 0; }
};

/// One random input of `spec` from `g`.
fixed::pipeline_input random_input(const fixed::pipeline_spec& spec, std::mt19937_64& g);

/// Runs the check (throws std::runtime_error when the VCD file cannot be written,
/// std::invalid_argument for zero samples).
random_check_report random_check(const fixed::pipeline_spec& spec,
                                 const fixed::pipeline_constants& constants, architecture arch,
                                 const random_check_options& o);

}  // namespace magfx::rtl_model
