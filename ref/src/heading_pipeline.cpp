// The reference pipeline, stage by stage.
#include "magfx/ref/heading_pipeline.hpp"

#include <stdexcept>

#include "magfx/ref/dual_sensor.hpp"
#include "magfx/ref/heading.hpp"
#include "magfx/ref/tilt.hpp"

namespace magfx::ref {

stage_outputs heading_pipeline::run(const vec3& raw, const attitude_angles& attitude) const {
  return from_calibrated(config_.calibration.apply(raw), attitude);
}

stage_outputs heading_pipeline::run_dual(const vec3& raw1, const vec3& raw2,
                                         const attitude_angles& attitude) const {
  if (!config_.second_sensor)
    throw std::logic_error("heading_pipeline::run_dual: no second_sensor calibration configured");
  const dual_sensor dual;  // identity mount: cal2 already maps into body axes
  return from_calibrated(
      dual.combine(config_.calibration.apply(raw1), config_.second_sensor->apply(raw2)), attitude);
}

stage_outputs heading_pipeline::from_calibrated(const vec3& calibrated,
                                                const attitude_angles& attitude) const {
  stage_outputs s;
  s.calibrated = calibrated;
  s.attitude = attitude;
  s.level = tilt_compensate(s.calibrated, attitude);
  s.compass_heading_deg = heading_deg(s.level);
  s.magnetic_heading_deg = config_.deviation.apply(s.compass_heading_deg);
  s.true_heading_deg = true_heading_deg(s.magnetic_heading_deg, config_.declination_deg);
  return s;
}

stage_outputs heading_pipeline::run_accel(const vec3& raw, const vec3& accel) const {
  return run(raw, attitude_from_accel(accel));
}

}  // namespace magfx::ref
