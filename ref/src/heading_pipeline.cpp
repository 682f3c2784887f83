// The reference pipeline, stage by stage.
#include "magfx/ref/heading_pipeline.hpp"

#include <stdexcept>

#include "magfx/ref/dual_sensor.hpp"
#include "magfx/ref/heading.hpp"
#include "magfx/ref/tilt.hpp"

namespace magfx::ref {

StageOutputs HeadingPipeline::run(const Vec3& raw, const Attitude& attitude) const {
  return from_calibrated(config_.calibration.apply(raw), attitude);
}

StageOutputs HeadingPipeline::run_dual(const Vec3& raw1, const Vec3& raw2,
                                       const Attitude& attitude) const {
  if (!config_.second_sensor)
    throw std::logic_error("HeadingPipeline::run_dual: no second_sensor calibration configured");
  const DualSensor dual;  // identity mount: cal2 already maps into body axes
  return from_calibrated(
      dual.combine(config_.calibration.apply(raw1), config_.second_sensor->apply(raw2)), attitude);
}

StageOutputs HeadingPipeline::from_calibrated(const Vec3& calibrated,
                                              const Attitude& attitude) const {
  StageOutputs s;
  s.calibrated = calibrated;
  s.attitude = attitude;
  s.level = tilt_compensate(s.calibrated, attitude);
  s.compass_heading_deg = heading_deg(s.level);
  s.magnetic_heading_deg = config_.deviation.apply(s.compass_heading_deg);
  s.true_heading_deg = true_heading_deg(s.magnetic_heading_deg, config_.declination_deg);
  return s;
}

StageOutputs HeadingPipeline::run_accel(const Vec3& raw, const Vec3& accel) const {
  return run(raw, attitude_from_accel(accel));
}

}  // namespace magfx::ref
