// `magfx heading` as library calls (heading_run.hpp).
#include "magfx/analysis/heading_run.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "magfx/analysis/quantise.hpp"
#include "magfx/fixed/binary_angle.hpp"
#include "magfx/fixed/heading_pipeline.hpp"
#include "magfx/ref/attitude_io.hpp"
#include "magfx/ref/samples_io.hpp"

namespace magfx::analysis {

namespace {

/// v as a raw integer of `bits` signed bits, or an error naming the file, line and axis.
std::int64_t raw_count(double v, int bits, const std::string& file, std::size_t line, int axis) {
  const double lim = std::ldexp(1.0, bits - 1);
  if (v != std::floor(v) || v < -lim || v >= lim)
    throw std::invalid_argument(file + ": sample " + std::to_string(line) + ": field " +
                                std::to_string(axis + 1) + ": '" + std::to_string(v) +
                                "' is not a signed " + std::to_string(bits) +
                                "-bit integer count, as the spec's fixed-point inputs must be");
  return static_cast<std::int64_t>(v);
}

/// The quantised constants of `config` for `spec` (the deviation only if the spec corrects it).
fixed::pipeline_constants constants_for(const fixed::pipeline_spec& spec,
                                        const ref::pipeline_config& config) {
  reference_constants rc;
  rc.calibration[0] = config.calibration;
  rc.deviation = config.deviation;
  rc.declination_deg = config.declination_deg;
  if (!spec.deviation) rc = {{config.calibration}, {}, 0.0};
  return quantise(spec, rc);
}

/// Sample i as the spec's raw inputs.
fixed::pipeline_input raw_input(const fixed::pipeline_spec& spec, const heading_samples& s,
                                std::size_t i) {
  fixed::pipeline_input x;
  for (int a = 0; a < 3; ++a)
    x.mag[0][static_cast<std::size_t>(a)] =
        raw_count(s.mag[i][a], spec.mag_bits, s.mag_file, i + 1, a);
  if (spec.attitude == fixed::attitude_source::accelerometer) {
    for (int a = 0; a < 3; ++a)
      x.accel[static_cast<std::size_t>(a)] =
          raw_count(s.accel[i][a], spec.accel_bits, s.tilt_file, i + 1, a);
  } else {
    const ref::attitude_angles t =
        s.attitude.empty() ? ref::attitude_from_accel(s.accel[i]) : s.attitude[i];
    x.pitch = fixed::angle_from_degrees(ref::rad2deg(t.pitch), spec.attitude_bits);
    x.roll = fixed::angle_from_degrees(ref::rad2deg(t.roll), spec.attitude_bits);
  }
  return x;
}

}  // namespace

heading_samples read_heading_samples(const std::string& mag_file, const std::string& attitude_file,
                                     const std::string& accel_file) {
  if (attitude_file.empty() == accel_file.empty())
    throw std::invalid_argument("give exactly one of --attitude FILE and --accel FILE");
  heading_samples s;
  s.mag_file = mag_file;
  s.tilt_file = attitude_file.empty() ? accel_file : attitude_file;
  s.mag = ref::read_samples(mag_file);
  if (!attitude_file.empty())
    s.attitude = ref::read_attitudes_deg(attitude_file);
  else
    s.accel = ref::read_samples(accel_file);
  const std::size_t n_tilt = s.attitude.empty() ? s.accel.size() : s.attitude.size();
  if (n_tilt != s.mag.size())
    throw std::invalid_argument(s.tilt_file + " has " + std::to_string(n_tilt) + " samples but " +
                                mag_file + " has " + std::to_string(s.mag.size()) +
                                ": they must match line for line");
  return s;
}

void write_reference_headings(const ref::pipeline_config& config, const heading_samples& s,
                              bool stages, std::ostream& out) {
  const ref::heading_pipeline pipeline(config);
  out << (stages ? "# heading_deg magnetic_deg compass_deg pitch_deg roll_deg m1x m1y m1z m2x m2y "
                   "m2z\n"
                 : "# heading_deg\n");
  char buf[512];
  for (std::size_t i = 0; i < s.mag.size(); ++i) {
    ref::stage_outputs o;
    try {
      o = s.attitude.empty() ? pipeline.run_accel(s.mag[i], s.accel[i])
                             : pipeline.run(s.mag[i], s.attitude[i]);
    } catch (const std::exception& e) {
      throw std::runtime_error(s.tilt_file + ": sample " + std::to_string(i + 1) + ": " + e.what());
    }
    if (stages)
      std::snprintf(buf, sizeof buf, "%.6f %.6f %.6f %.6f %.6f %.9g %.9g %.9g %.9g %.9g %.9g\n",
                    o.true_heading_deg, o.magnetic_heading_deg, o.compass_heading_deg,
                    ref::rad2deg(o.attitude.pitch), ref::rad2deg(o.attitude.roll), o.calibrated.x(),
                    o.calibrated.y(), o.calibrated.z(), o.level.x(), o.level.y(), o.level.z());
    else
      std::snprintf(buf, sizeof buf, "%.6f\n", o.true_heading_deg);
    out << buf;
  }
}

void write_bit_exact_headings(const fixed::pipeline_spec& spec, const ref::pipeline_config& config,
                              const heading_samples& s, bool stages, std::ostream& out) {
  if (spec.sensors != 1)
    throw std::invalid_argument(spec.name + ": dual-sensor specs need two inputs");
  if (spec.attitude == fixed::attitude_source::accelerometer && s.accel.empty())
    throw std::invalid_argument(spec.name +
                                " takes its attitude from an accelerometer: give --accel");
  const fixed::heading_pipeline p(spec, constants_for(spec, config));
  // status: the sample's status word as an unsigned integer (bits in docs/status.md).
  out << (stages ? "# heading_deg heading_raw status magnetic_raw correction pitch_raw roll_raw "
                   "m1x m1y m1z m2x m2y (raw, formats in docs/pipeline.md; status bits in "
                   "docs/status.md)\n"
                 : "# heading_deg heading_raw status (status bits in docs/status.md)\n");
  for (std::size_t i = 0; i < s.mag.size(); ++i) {
    const fixed::pipeline_stages st = p.run(raw_input(spec, s, i));
    out << fixed::angle_to_degrees(st.heading, spec.heading_bits) << ' ' << st.heading << ' '
        << static_cast<unsigned>(st.status);
    if (stages)
      out << ' ' << st.magnetic_heading << ' ' << st.correction << ' ' << st.pitch << ' ' << st.roll
          << ' ' << st.calibrated[0] << ' ' << st.calibrated[1] << ' ' << st.calibrated[2] << ' '
          << st.level_x << ' ' << st.level_y;
    out << '\n';
  }
}

}  // namespace magfx::analysis
