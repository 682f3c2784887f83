// magfx heading: the reference pipeline (eq. 7 -> 5 -> 6 -> 4 + declination) over a recording,
// or with --spec the bit-exact fixed-point pipeline of that spec.
#include <boost/program_options.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "magfx/analysis/quantise.hpp"
#include "magfx/analysis/spec_json.hpp"
#include "magfx/fixed/binary_angle.hpp"
#include "magfx/fixed/heading_pipeline.hpp"
#include "magfx/ref/attitude_io.hpp"
#include "magfx/ref/calibration_json.hpp"
#include "magfx/ref/deviation_json.hpp"
#include "magfx/ref/heading_pipeline.hpp"
#include "magfx/ref/samples_io.hpp"

namespace po = boost::program_options;

namespace magfx::app {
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

}  // namespace

int cmd_heading(int argc, char** argv) {
  std::string calib, in, attitude, accel, out, deviation, spec_name;
  double declination = 0.0;
  po::options_description opts(
      "magfx heading: heading per sample through the reference pipeline\n"
      "  raw -> calibration (eq. 7) -> tilt (eq. 5) -> heading (eq. 6) -> deviation (eq. 4) + "
      "declination\n"
      "Axes: x forward, y right, z down (docs/conventions.md); headings in degrees in [0, 360).\n"
      "Options");
  opts.add_options()("help,h", "show this help")("calib", po::value(&calib)->required(),
                                                 "calibration JSON (magfx calibrate --out)")(
      "in", po::value(&in)->required(), "magnetometer samples, x y z per line (raw units)")(
      "attitude", po::value(&attitude), "pitch roll in degrees per line, one per sample")(
      "accel", po::value(&accel), "accelerometer x y z per line (specific force, level = 0 0 -g)")(
      "out", po::value(&out)->required(), "output file, one line per sample")(
      "declination", po::value(&declination)->default_value(0.0),
      "magnetic declination in degrees, east positive")(
      "deviation", po::value(&deviation), "deviation JSON with keys A..E in degrees (eq. 4)")(
      "stages", "also write every stage: magnetic and compass heading, pitch, roll, M1, M2")(
      "spec", po::value(&spec_name),
      "run the bit-exact pipeline of this spec (shipped name or JSON file) instead of the "
      "reference: samples must be integer counts; attitude in degrees is rounded to the spec's "
      "binary angles; output adds the raw heading");
  po::variables_map vm;
  po::store(po::parse_command_line(argc, argv, opts), vm);
  if (vm.count("help")) {
    std::cout << opts << "\n";
    return 0;
  }
  po::notify(vm);
  if (vm.count("attitude") == vm.count("accel"))
    throw std::invalid_argument("give exactly one of --attitude FILE and --accel FILE");

  ref::PipelineConfig cfg;
  cfg.calibration = ref::read_calibration_json(calib);
  if (!deviation.empty()) cfg.deviation = ref::read_deviation_json(deviation);
  cfg.declination_deg = declination;
  const ref::HeadingPipeline pipeline(cfg);

  const std::vector<ref::Vec3> mag = ref::read_samples(in);
  std::vector<ref::Attitude> att;
  std::vector<ref::Vec3> acc;
  const std::string& tilt_file = vm.count("attitude") ? attitude : accel;
  if (vm.count("attitude"))
    att = ref::read_attitudes_deg(attitude);
  else
    acc = ref::read_samples(accel);
  const std::size_t n_tilt = att.empty() ? acc.size() : att.size();
  if (n_tilt != mag.size())
    throw std::invalid_argument(tilt_file + " has " + std::to_string(n_tilt) + " samples but " +
                                in + " has " + std::to_string(mag.size()) +
                                ": they must match line for line");

  std::ofstream os(out);
  if (!os) throw std::runtime_error(out + ": cannot open for writing");
  const bool stages = vm.count("stages") != 0;
  if (!spec_name.empty()) {
    const fixed::pipeline_spec spec = analysis::load_spec(spec_name);
    if (spec.sensors != 1)
      throw std::invalid_argument(spec_name + ": dual-sensor specs need two inputs");
    analysis::reference_constants rc;
    rc.calibration[0] = cfg.calibration;
    rc.deviation = cfg.deviation;
    rc.declination_deg = cfg.declination_deg;
    if (!spec.deviation) rc = {{cfg.calibration}, {}, 0.0};
    const fixed::heading_pipeline p(spec, analysis::quantise(spec, rc));
    const bool from_accel = spec.attitude == fixed::attitude_source::accelerometer;
    if (from_accel && !acc.size())
      throw std::invalid_argument(spec_name +
                                  " takes its attitude from an accelerometer: give --accel");
    os << "# magfx heading --spec " << spec.name << " --calib " << calib << " --in " << in << "\n"
       << (stages ? "# heading_deg heading_raw magnetic_raw correction pitch_raw roll_raw "
                    "m1x m1y m1z m2x m2y (raw, formats in docs/pipeline.md)\n"
                  : "# heading_deg heading_raw\n");
    for (std::size_t i = 0; i < mag.size(); ++i) {
      fixed::pipeline_input x;
      for (int a = 0; a < 3; ++a)
        x.mag[0][static_cast<std::size_t>(a)] = raw_count(mag[i][a], spec.mag_bits, in, i + 1, a);
      if (from_accel) {
        for (int a = 0; a < 3; ++a)
          x.accel[static_cast<std::size_t>(a)] =
              raw_count(acc[i][a], spec.accel_bits, accel, i + 1, a);
      } else {
        const ref::Attitude t = att.empty() ? ref::attitude_from_accel(acc[i]) : att[i];
        x.pitch = fixed::angle_from_degrees(ref::rad2deg(t.pitch), spec.attitude_bits);
        x.roll = fixed::angle_from_degrees(ref::rad2deg(t.roll), spec.attitude_bits);
      }
      const fixed::pipeline_stages st = p.run(x);
      os << fixed::angle_to_degrees(st.heading, spec.heading_bits) << ' ' << st.heading;
      if (stages)
        os << ' ' << st.magnetic_heading << ' ' << st.correction << ' ' << st.pitch << ' '
           << st.roll << ' ' << st.calibrated[0] << ' ' << st.calibrated[1] << ' '
           << st.calibrated[2] << ' ' << st.level_x << ' ' << st.level_y;
      os << '\n';
    }
    if (!os) throw std::runtime_error(out + ": write failed");
    std::printf("magfx heading: %zu samples through %s (bit-exact) -> %s\n", mag.size(),
                spec.name.c_str(), out.c_str());
    return 0;
  }
  os << "# magfx heading --calib " << calib << " --in " << in
     << (att.empty() ? " --accel " : " --attitude ") << tilt_file << " --declination "
     << declination << (deviation.empty() ? "" : " --deviation " + deviation) << "\n";
  os << (stages
             ? "# heading_deg magnetic_deg compass_deg pitch_deg roll_deg m1x m1y m1z m2x m2y m2z\n"
             : "# heading_deg\n");
  char buf[512];
  for (std::size_t i = 0; i < mag.size(); ++i) {
    ref::StageOutputs s;
    try {
      s = att.empty() ? pipeline.run_accel(mag[i], acc[i]) : pipeline.run(mag[i], att[i]);
    } catch (const std::exception& e) {
      throw std::runtime_error(tilt_file + ": sample " + std::to_string(i + 1) + ": " + e.what());
    }
    if (stages)
      std::snprintf(buf, sizeof buf, "%.6f %.6f %.6f %.6f %.6f %.9g %.9g %.9g %.9g %.9g %.9g\n",
                    s.true_heading_deg, s.magnetic_heading_deg, s.compass_heading_deg,
                    ref::rad2deg(s.attitude.pitch), ref::rad2deg(s.attitude.roll), s.calibrated.x(),
                    s.calibrated.y(), s.calibrated.z(), s.level.x(), s.level.y(), s.level.z());
    else
      std::snprintf(buf, sizeof buf, "%.6f\n", s.true_heading_deg);
    os << buf;
  }
  if (!os) throw std::runtime_error(out + ": write failed");
  std::printf("magfx heading: %zu samples -> %s\n", mag.size(), out.c_str());
  return 0;
}

}  // namespace magfx::app
