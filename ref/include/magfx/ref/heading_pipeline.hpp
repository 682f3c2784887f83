// The whole reference pipeline for one sample, with every stage's output kept for stage-by-stage
// comparison against the fixed-point model:
//   raw -> calibration (eq. 7) -> tilt compensation (eq. 5) -> heading (eq. 6)
//       -> deviation (eq. 4) -> declination.
//
//   HeadingPipeline p({calibration, deviation, 3.5});
//   StageOutputs s = p.run(raw, attitude);          // or p.run_accel(raw, accel)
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
struct PipelineConfig {
  Calibration calibration;       ///< eq. 7
  DeviationModel deviation;      ///< eq. 4 (zero model: no correction)
  double declination_deg = 0.0;  ///< east positive
  /// Dual-sensor mode: sensor 2's calibration, mapping its raw reading into body axes (its
  /// mounting rotation folded into the matrix); run_dual() averages the two calibrated fields.
  std::optional<Calibration> second_sensor;
};

/// Every stage's output for one sample.
struct StageOutputs {
  Vec3 calibrated;              ///< M1 = MR (raw - MR0), body axes, raw units
  Attitude attitude;            ///< pitch and roll used (given, or from the accelerometer)
  Vec3 level;                   ///< M2 = Rx(roll) Ry(pitch) M1, tilt-compensated
  double compass_heading_deg;   ///< CK, eq. 6, [0, 360)
  double magnetic_heading_deg;  ///< MK = CK + Delta(CK), [0, 360)
  double true_heading_deg;      ///< MK + declination, [0, 360)
};

/// The reference pipeline (stateless per sample).
class HeadingPipeline {
 public:
  explicit HeadingPipeline(PipelineConfig config) : config_(std::move(config)) {}
  /// One sample with known pitch and roll.
  StageOutputs run(const Vec3& raw, const Attitude& attitude) const;
  /// One sample with pitch and roll from the accelerometer's specific force (throws for a zero or
  /// non-finite vector).
  StageOutputs run_accel(const Vec3& raw, const Vec3& accel) const;
  /// Dual-sensor sample: calibrated = (cal1(raw1) + cal2(raw2)) / 2 (DualSensor::combine with the
  /// mounting in cal2), then as run(). std::logic_error without config().second_sensor.
  StageOutputs run_dual(const Vec3& raw1, const Vec3& raw2, const Attitude& attitude) const;
  const PipelineConfig& config() const { return config_; }

 private:
  StageOutputs from_calibrated(const Vec3& calibrated, const Attitude& attitude) const;
  PipelineConfig config_;
};

}  // namespace magfx::ref
