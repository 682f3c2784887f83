// magfx heading: the reference pipeline (eq. 7 -> 5 -> 6 -> 4 + declination) over a recording.
#include <boost/program_options.hpp>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "magfx/ref/attitude_io.hpp"
#include "magfx/ref/calibration_json.hpp"
#include "magfx/ref/deviation_json.hpp"
#include "magfx/ref/heading_pipeline.hpp"
#include "magfx/ref/samples_io.hpp"

namespace po = boost::program_options;

namespace magfx::app {

int cmd_heading(int argc, char** argv) {
  std::string calib, in, attitude, accel, out, deviation;
  double declination = 0.0;
  po::options_description opts(
      "magfx heading: heading per sample through the reference pipeline\n"
      "  raw -> calibration (eq. 7) -> tilt (eq. 5) -> heading (eq. 6) -> deviation (eq. 4) + "
      "declination\n"
      "Axes: x forward, y right, z down (docs/conventions.md); headings in degrees in [0, 360).\n"
      "Options");
  opts.add_options()("help,h", "show this help")
      ("calib", po::value(&calib)->required(), "calibration JSON (magfx calibrate --out)")
      ("in", po::value(&in)->required(), "magnetometer samples, x y z per line (raw units)")
      ("attitude", po::value(&attitude), "pitch roll in degrees per line, one per sample")
      ("accel", po::value(&accel), "accelerometer x y z per line (specific force, level = 0 0 -g)")
      ("out", po::value(&out)->required(), "output file, one line per sample")
      ("declination", po::value(&declination)->default_value(0.0),
       "magnetic declination in degrees, east positive")
      ("deviation", po::value(&deviation), "deviation JSON with keys A..E in degrees (eq. 4)")
      ("stages", "also write every stage: magnetic and compass heading, pitch, roll, M1, M2");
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
    throw std::invalid_argument(tilt_file + " has " + std::to_string(n_tilt) +
                                " samples but " + in + " has " + std::to_string(mag.size()) +
                                ": they must match line for line");

  std::ofstream os(out);
  if (!os) throw std::runtime_error(out + ": cannot open for writing");
  const bool stages = vm.count("stages") != 0;
  os << "# magfx heading --calib " << calib << " --in " << in
     << (att.empty() ? " --accel " : " --attitude ") << tilt_file << " --declination "
     << declination << (deviation.empty() ? "" : " --deviation " + deviation) << "\n";
  os << (stages ? "# heading_deg magnetic_deg compass_deg pitch_deg roll_deg m1x m1y m1z m2x m2y m2z\n"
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
                    ref::rad2deg(s.attitude.pitch), ref::rad2deg(s.attitude.roll),
                    s.calibrated.x(), s.calibrated.y(), s.calibrated.z(), s.level.x(), s.level.y(),
                    s.level.z());
    else
      std::snprintf(buf, sizeof buf, "%.6f\n", s.true_heading_deg);
    os << buf;
  }
  if (!os) throw std::runtime_error(out + ": write failed");
  std::printf("magfx heading: %zu samples -> %s\n", mag.size(), out.c_str());
  return 0;
}

}  // namespace magfx::app
