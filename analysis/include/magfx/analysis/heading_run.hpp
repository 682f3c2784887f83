// `magfx heading` as library calls: a recording's samples (magnetometer with attitude or
// accelerometer, line for line) through the reference pipeline or the bit-exact pipeline of a
// spec, one output line per sample (formats in docs/pipeline.md).
//
//   heading_samples s = read_heading_samples("mag.txt", "att.txt", "");
//   write_bit_exact_headings(load_spec("default-16"), config, s, false, out);
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "magfx/fixed/pipeline_spec.hpp"
#include "magfx/ref/attitude.hpp"
#include "magfx/ref/heading_pipeline.hpp"
#include "magfx/ref/types.hpp"

namespace magfx::analysis {

/// The inputs of a run; exactly one of attitude and accel is filled, one entry per mag sample.
struct heading_samples {
  std::string mag_file, tilt_file;  ///< named in errors
  std::vector<ref::vec3> mag;
  std::vector<ref::attitude_angles> attitude;  ///< pitch, roll (radians)
  std::vector<ref::vec3> accel;                ///< specific force (level = 0 0 -g)
};

/// Reads `mag_file` and one of `attitude_file` (pitch roll in degrees per line) and `accel_file`
/// (the other empty). Throws std::invalid_argument unless exactly one is given and its sample
/// count equals the magnetometer's.
heading_samples read_heading_samples(const std::string& mag_file, const std::string& attitude_file,
                                     const std::string& accel_file);

/// The reference pipeline: a column header, then per sample the heading in degrees (with
/// `stages`: magnetic and compass heading, pitch, roll, M1, M2).
void write_reference_headings(const ref::pipeline_config& config, const heading_samples& s,
                              bool stages, std::ostream& out);

/// The bit-exact pipeline of a single-sensor `spec`, constants quantised from `config` (deviation
/// only when the spec has a deviation stage): a column header, then per sample the heading in
/// degrees and raw (with `stages`: every stage's raw value). Samples must be integer counts of
/// the spec's widths (std::invalid_argument naming file, sample and field); attitude in degrees
/// is rounded to the spec's binary angles.
void write_bit_exact_headings(const fixed::pipeline_spec& spec, const ref::pipeline_config& config,
                              const heading_samples& s, bool stages, std::ostream& out);

}  // namespace magfx::analysis
