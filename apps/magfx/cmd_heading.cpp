// magfx heading: the reference pipeline (eq. 7 -> 5 -> 6 -> 4 + declination) over a recording,
// or with --spec the bit-exact fixed-point pipeline of that spec (magfx/analysis/heading_run.hpp).
#include <boost/json.hpp>
#include <cstdio>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "magfx/analysis/heading_run.hpp"
#include "magfx/analysis/spec_json.hpp"
#include "magfx/analysis/text_file.hpp"
#include "magfx/ref/calibration_json.hpp"
#include "magfx/ref/deviation_json.hpp"
#include "magfx/ref/output_file.hpp"
#include "site_options.hpp"

namespace magfx::app {

namespace {
/// " (WMM at SITE on DATE)" when --site gave the declination.
std::string site_note(const command_options& o) {
  if (!o.has("site")) return "";
  return " (WMM at " + o.get<std::string>("site") + " on " + o.get<std::string>("date") + ")";
}

/// --out and --json must not replace an input (nor --json the --out file).
void refuse_outputs_over_inputs(const std::string& out, const std::string& json,
                                std::vector<ref::named_input> inputs) {
  ref::refuse_output_over_input("out", out, inputs);
  inputs.push_back({"out", out});
  ref::refuse_output_over_input("json", json, inputs);
}
}  // namespace

int cmd_heading(int argc, char** argv) {
  std::string calib, in, attitude, accel, out, deviation, spec_name, json;
  command_options o(
      "magfx heading: heading per sample through the reference pipeline\n"
      "  raw -> calibration (eq. 7) -> tilt (eq. 5) -> heading (eq. 6) -> deviation (eq. 4) + "
      "declination\n"
      "Axes: x forward, y right, z down (docs/conventions.md); headings in degrees in [0, 360).\n"
      "Options");
  o.add()("calib", po::value(&calib)->required(), "calibration JSON (magfx calibrate --out)")(
      "in", po::value(&in)->required(), "magnetometer samples, x y z per line (raw units)")(
      "attitude", po::value(&attitude), "pitch roll in degrees per line, one per sample")(
      "accel", po::value(&accel), "accelerometer x y z per line (specific force, level = 0 0 -g)");
  o.out(&out, "output file, one line per sample ('-': standard output)");
  o.json(&json, "also write a JSON summary (samples, pipeline, output) here");
  o.add()("declination", po::value<double>(),
          "magnetic declination in degrees, east positive (default 0)")(
      "deviation", po::value(&deviation), "deviation JSON with keys A..E in degrees (eq. 4)")(
      "stages", "also write every stage: magnetic and compass heading, pitch, roll, M1, M2");
  o.spec(&spec_name,
         "run the bit-exact pipeline of this spec (shipped name or JSON file) instead of the "
         "reference: samples must be integer counts; attitude in degrees is rounded to the spec's "
         "binary angles; output adds the raw heading and the status word (docs/status.md)",
         false);
  add_site_options(o, "whose WMM declination replaces --declination");
  if (!o.parse(argc, argv)) return 0;
  refuse_outputs_over_inputs(out, json,
                             {{"in", in},
                              {"calib", calib},
                              {"attitude", attitude},
                              {"accel", accel},
                              {"deviation", deviation},
                              {"spec", spec_name}});
  const double declination = declination_of(o).value_or(0.0);
  const analysis::heading_samples s = analysis::read_heading_samples(in, attitude, accel);
  ref::pipeline_config cfg;
  cfg.calibration = ref::read_calibration_json(calib);
  if (!deviation.empty()) cfg.deviation = ref::read_deviation_json(deviation);
  cfg.declination_deg = declination;

  std::optional<ref::output_file> file;
  if (out != "-") file.emplace(out);
  std::ostream& os = file ? file->stream() : std::cout;
  const bool stages = o.has("stages");
  std::string through;  // " through SPEC (bit-exact)" in the summary
  if (!spec_name.empty()) {
    const fixed::pipeline_spec spec = analysis::load_spec(spec_name);
    os << "# magfx heading --spec " << spec.name << " --calib " << calib << " --in " << in << "\n";
    analysis::write_bit_exact_headings(spec, cfg, s, stages, os);
    through = " through " + spec.name + " (bit-exact)";
  } else {
    os << "# magfx heading --calib " << calib << " --in " << in
       << (s.attitude.empty() ? " --accel " : " --attitude ") << s.tilt_file << " --declination "
       << declination << site_note(o) << (deviation.empty() ? "" : " --deviation " + deviation)
       << "\n";
    analysis::write_reference_headings(cfg, s, stages, os);
  }
  if (file) {
    file->commit();  // throws "OUT: write failed: REASON"
  } else if (!os.flush()) {
    throw std::runtime_error("standard output: write failed");
  }
  // With the samples on stdout, the summary goes to stderr.
  std::fprintf(out == "-" ? stderr : stdout, "magfx heading: %zu samples%s -> %s\n", s.mag.size(),
               through.c_str(), out == "-" ? "standard output" : out.c_str());
  if (!json.empty()) {
    const boost::json::object j{{"samples", s.mag.size()},
                                {"pipeline", spec_name.empty() ? "reference" : "bit-exact"},
                                {"spec", spec_name},
                                {"calib", calib},
                                {"in", in},
                                {"declination_deg", declination},
                                {"stages", stages},
                                {"out", out}};
    analysis::write_text_file(json, boost::json::serialize(j) + "\n");
  }
  return 0;
}

}  // namespace magfx::app
