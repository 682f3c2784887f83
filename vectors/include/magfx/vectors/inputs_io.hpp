// What `magfx vectors` reads besides the spec: a calibration (magfx calibrate JSON) quantised to
// the spec, a recording for the replay scenario, and the pipeline's analytic error bound.
#pragma once

#include <optional>
#include <string>

#include "magfx/fixed/heading_pipeline.hpp"
#include "magfx/vectors/blocks.hpp"
#include "magfx/vectors/scenarios.hpp"

namespace magfx::vectors {

/// Constants from a calibration JSON (and optional deviation JSON and declination in degrees),
/// quantised by analysis::quantise (refused by name if they do not fit the spec's formats).
fixed::pipeline_constants constants_from_files(const fixed::pipeline_spec& spec,
                                               const std::string& calib_path,
                                               const std::string& deviation_path,
                                               double declination_deg);

/// The replay recording. With `in` empty: the shipped data/sunsided-fullsphere recording
/// (magfx/ref/datasets.hpp: axes mapped to ours, each magnetometer sample paired with the
/// accelerometer sample nearest in time within 10 ms; MPU-6050 at 16384 counts/g), its 12-bit
/// HMC5883L counts scaled by 2^(mag_bits - 12). Otherwise `in` holds magnetometer counts x y z per
/// line (whole numbers that fit mag_bits, used as they are) and `accel` (optional, same number of
/// lines) 16-bit accelerometer counts; without it the attitude is level. Errors name file, line
/// and value.
recording load_recording(const fixed::pipeline_spec& spec, const std::string& in,
                         const std::string& accel);

/// The pipeline's datapath bound (fixed vs the reference on the same inputs and constants) from
/// analysis::analyse at the vector envelope (field 300..30000 counts scaled to mag_bits,
/// inclination up to 75 degrees); `text` (if not null) receives the budget table.
error_bound pipeline_error_bound(const fixed::pipeline_spec& spec,
                                 const fixed::pipeline_constants& constants, std::string* text);

}  // namespace magfx::vectors
