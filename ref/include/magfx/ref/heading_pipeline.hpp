// The whole reference pipeline for one sample, with every stage's output kept for stage-by-stage
// comparison against the fixed-point model:
//   raw -> calibration (eq. 7) -> tilt compensation (eq. 5) -> heading (eq. 6)
//       -> deviation (eq. 4) -> declination.
//
//   heading_pipeline p({calibration, deviation, 3.5});
//   stage_outputs s = p.run(raw, attitude);          // or p.run_accel(raw, accel)
//   s.true_heading_deg;                             // [0, 360)
#pragma once

#include <optional>
#include <utility>

#include "magfx/ref/attitude.hpp"
#include "magfx/ref/calibration.hpp"
#include "magfx/ref/deviation.hpp"
#include "magfx/ref/types.hpp"

namespace magfx::ref {

/// What the pipeline needs besides the sample.
struct pipeline_config {
  sensor_calibration calibration;  ///< eq. 7
  deviation_model deviation;       ///< eq. 4 (zero model: no correction)
  double declination_deg = 0.0;    ///< east positive
  /// Dual-sensor mode: sensor 2's calibration, mapping its raw reading into body axes (its
  /// mounting rotation folded into the matrix); run_dual() averages the two calibrated fields.
  std::optional<sensor_calibration> second_sensor;
};

/// Every stage's output for one sample.
struct stage_outputs {
  vec3 calibrated;              ///< M1 = MR (raw - MR0), body axes, raw units
  attitude_angles attitude;     ///< pitch and roll used (given, or from the accelerometer)
  vec3 level;                   ///< M2 = Rx(roll) Ry(pitch) M1, tilt-compensated
  double compass_heading_deg;   ///< CK, eq. 6, [0, 360)
  double magnetic_heading_deg;  ///< MK = CK + Delta(CK), [0, 360)
  double true_heading_deg;      ///< MK + declination, [0, 360)
};

/// The reference pipeline (stateless per sample).
class heading_pipeline {
 public:
  explicit heading_pipeline(pipeline_config config) : config_(std::move(config)) {}
  /// One sample with known pitch and roll.
  stage_outputs run(const vec3& raw, const attitude_angles& attitude) const;
  /// One sample with pitch and roll from the accelerometer's specific force (throws for a zero or
  /// non-finite vector).
  stage_outputs run_accel(const vec3& raw, const vec3& accel) const;
  /// Dual-sensor sample: calibrated = (cal1(raw1) + cal2(raw2)) / 2 (dual_sensor::combine with the
  /// mounting in cal2), then as run(). std::logic_error without config().second_sensor.
  stage_outputs run_dual(const vec3& raw1, const vec3& raw2, const attitude_angles& attitude) const;
  const pipeline_config& config() const { return config_; }

 private:
  stage_outputs from_calibrated(const vec3& calibrated, const attitude_angles& attitude) const;
  pipeline_config config_;
};

}  // namespace magfx::ref
