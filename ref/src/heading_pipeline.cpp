// The reference pipeline, stage by stage.
#include "magfx/ref/heading_pipeline.hpp"

#include "magfx/ref/heading.hpp"
#include "magfx/ref/tilt.hpp"

namespace magfx::ref {

StageOutputs HeadingPipeline::run(const Vec3& raw, const Attitude& attitude) const {
  StageOutputs s;
  s.calibrated = config_.calibration.apply(raw);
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
