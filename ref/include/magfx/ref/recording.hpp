// A recording of real sensor readings, in counts and in our axes (docs/conventions.md: x forward,
// y right, z down), the one input type of every consumer of recorded data (the real-data tests,
// the analysis cross-check, the `magfx vectors` replay scenario). Loaders: magfx/ref/datasets.hpp.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "magfx/ref/attitude.hpp"
#include "magfx/ref/types.hpp"

namespace magfx::ref {

/// One magnetometer sample with the accelerometer sample paired with it, if any.
struct recorded_sample {
  double time_s = 0.0;                  ///< magnetometer time stamp (0 when the file has none)
  std::array<std::int64_t, 3> mag{};    ///< magnetometer counts (mag_bits wide), our axes
  std::array<std::int64_t, 3> accel{};  ///< specific force in counts (accel_bits wide), our axes
  bool has_accel = false;               ///< false: attitude unknown, taken as level

  /// The magnetometer counts as a vector.
  [[nodiscard]] vec3 mag_vector() const;
  /// The specific force in g (accel / counts_per_g); zero without an accelerometer sample.
  [[nodiscard]] vec3 accel_g(double counts_per_g) const;
};

/// A recording: its samples and the widths and scale of their counts.
struct recording {
  std::string name;                   ///< "sunsided-fullsphere", "bazhin", or a file name
  std::string source;                 ///< files, scaling and pairing, for reports and manifests
  int mag_bits = 16;                  ///< width of the magnetometer counts
  int accel_bits = 16;                ///< width of the accelerometer counts
  double accel_counts_per_g = 16384;  ///< accelerometer counts per g (MPU-6050 at +-2 g)
  std::vector<recorded_sample> samples;

  /// The attitude of sample i: from its accelerometer sample, level without one.
  [[nodiscard]] attitude_angles attitude(std::size_t i) const;
  /// Every magnetometer sample as a vector (for fitting a calibration).
  [[nodiscard]] std::vector<vec3> mag_vectors() const;
};

}  // namespace magfx::ref
