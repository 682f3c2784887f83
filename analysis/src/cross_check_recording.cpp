// The cross-check over a real recording: a calibration fitted to it, then every sample through
// both models (no truth, so only the datapath and implementation comparisons).
#include <stdexcept>

#include "cross_check_detail.hpp"
#include "magfx/ref/fit.hpp"
#include "magfx/ref/splitmix64.hpp"

namespace magfx::analysis {
namespace {

/// Sample i in counts, refused with std::out_of_range unless every axis fits mag_bits.
detail::sample_case recorded_case(const fixed::pipeline_spec& spec, const ref::recording& rec,
                                  std::size_t i) {
  detail::sample_case c;
  const ref::recorded_sample& s = rec.samples[i];
  c.in.mag[0] = s.mag;
  const std::int64_t lim = std::int64_t{1} << (spec.mag_bits - 1);
  for (std::size_t k = 0; k < 3; ++k) {
    if (s.mag[k] < -lim || s.mag[k] >= lim)
      throw std::out_of_range(rec.name + ": sample " + std::to_string(i) + " axis " +
                              std::to_string(k) + " = " + std::to_string(s.mag[k]) +
                              " does not fit magnetometer.bits = " + std::to_string(spec.mag_bits));
    c.raw[static_cast<int>(k)] = static_cast<double>(s.mag[k]);
  }
  detail::set_attitude(spec, rec.attitude(i), c);
  return c;
}

}  // namespace

ref::sensor_calibration fit_recording(const ref::recording& rec) {
  return ref::fit(rec.mag_vectors(), ref::fit_method::ellipsoid_lm).calibration;
}

cross_check_result cross_check_recording(const fixed::pipeline_spec& spec,
                                         const ref::recording& rec, const envelope& env) {
  spec.validate();
  if (spec.sensors != 1 || spec.attitude != fixed::attitude_source::angles)
    throw fixed::spec_error(
        "cross-check of a recording needs a single-sensor spec with angle inputs");
  const budget_model bm(spec, conditions_for(env));
  reference_constants rc;
  rc.calibration[0] = fit_recording(rec);
  rc.deviation = env.deviation;
  rc.declination_deg = env.declination_deg;
  const detail::models m(spec, rc);
  cross_check_result r = detail::empty_result(spec);
  r.source = rec.name;
  r.samples = rec.samples.size();
  r.shards = {0};
  std::uint64_t hash = detail::output_hash_basis;
  for (std::size_t i = 0; i < rec.samples.size(); ++i)
    detail::evaluate(spec, m, bm, recorded_case(spec, rec, i), r, hash);
  detail::collect_telemetry(m.telemetry, r);
  r.output_hash = ref::splitmix64(hash);
  return r;
}

}  // namespace magfx::analysis
