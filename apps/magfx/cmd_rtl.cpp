// magfx rtl: the cycle-accurate rtl-model of a spec in one architecture: latency, throughput,
// resources, switching activity and a bit-exact check against fixed/ on a seeded random run
// (magfx/rtl_model/random_check.hpp).
#include <cstdio>
#include <stdexcept>
#include <string>

#include "magfx/analysis/quantise.hpp"
#include "magfx/analysis/spec_json.hpp"
#include "magfx/rtl_model/random_check.hpp"
#include "options.hpp"

namespace magfx::app {

int cmd_rtl(int argc, char** argv) {
  rtl_model::random_check_options r;
  std::string spec_name = "default-16", arch = "pipelined";
  command_options o("magfx rtl: cycle-accurate rtl-model of a pipeline spec\noptions");
  o.spec(&spec_name, "shipped spec name or JSON file", false)
      .count(&r.samples, r.samples, "random samples to simulate")
      .seed(&r.seed, r.seed, "random seed of the inputs")
      .deprecated("samples", "count");
  o.add()("arch", po::value(&arch)->default_value(arch), "pipelined | serial")(
      "vcd", po::value(&r.vcd), "write a VCD waveform of the first --vcd-samples samples")(
      "vcd-samples", po::value(&r.vcd_samples)->default_value(r.vcd_samples), "samples in the VCD")(
      "top", po::value(&r.top)->default_value(r.top), "registers listed by toggle count")(
      "listing", po::bool_switch(&r.listing), "print every stage / microcode word and register");
  if (!o.parse(argc, argv)) return 0;
  if (r.samples == 0) throw std::invalid_argument("--count must be at least 1");
  const auto a = rtl_model::parse_architecture(cli_value("arch", arch));
  if (!a) throw std::invalid_argument("--arch " + arch + ": expected pipelined or serial");
  const fixed::pipeline_spec spec = analysis::load_spec(spec_name);
  // Identity calibration, no deviation: the datapath's cost does not depend on the constants.
  const rtl_model::random_check_report rep =
      rtl_model::random_check(spec, analysis::quantise(spec, {}), *a, r);
  std::fputs(rep.problems.c_str(), stderr);
  std::fputs(rep.text.c_str(), stdout);
  return rep.ok() ? 0 : 1;
}

}  // namespace magfx::app
