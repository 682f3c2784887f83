// magfx rtl: the cycle-accurate rtl-model of a spec in one architecture: latency, throughput,
// resources, switching activity and a bit-exact check against fixed/ on a seeded random run
// (magfx/rtl_model/random_check.hpp).
#include <boost/json.hpp>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "magfx/analysis/quantise.hpp"
#include "magfx/analysis/spec_json.hpp"
#include "magfx/analysis/text_file.hpp"
#include "magfx/rtl_model/pipelined.hpp"
#include "magfx/rtl_model/random_check.hpp"
#include "magfx/rtl_model/serial.hpp"
#include "options.hpp"

namespace magfx::app {

namespace {

/// The run as JSON: timing, the equivalence counts and the text report.
std::string rtl_json(const fixed::pipeline_spec& spec, const fixed::pipeline_constants& k,
                     rtl_model::architecture a, const rtl_model::random_check_options& r,
                     const rtl_model::random_check_report& rep) {
  int latency = 0, cycles = 0;
  if (a == rtl_model::architecture::pipelined) {
    const rtl_model::pipelined_model m(spec, k);
    latency = m.latency();
    cycles = m.cycles_per_sample();
  } else {
    const rtl_model::serial_model m(spec, k);
    latency = m.latency();
    cycles = m.cycles_per_sample();
  }
  const boost::json::object o{{"spec", spec.name},
                              {"arch", fixed::name(a)},
                              {"samples", r.samples},
                              {"seed", r.seed},
                              {"latency", latency},
                              {"cycles_per_sample", cycles},
                              {"mismatches", rep.mismatches},
                              {"width_violations", rep.width_violations},
                              {"ok", rep.ok()},
                              {"problems", rep.problems},
                              {"report", rep.text}};
  return boost::json::serialize(o) + "\n";
}

}  // namespace

int cmd_rtl(int argc, char** argv) {
  rtl_model::random_check_options r;
  std::string spec_name = "default-16", arch = "pipelined", json;
  command_options o("magfx rtl: cycle-accurate rtl-model of a pipeline spec\noptions");
  o.spec(&spec_name, "shipped spec name or JSON file", false)
      .count(&r.samples, r.samples, "random samples to simulate")
      .seed(&r.seed, r.seed, "random seed of the inputs")
      .json(&json, "also write the results (timing, equivalence, report) as JSON here")
      .deprecated("samples", "count");
  o.add()("arch", po::value(&arch)->default_value(arch), "pipelined | serial")(
      "vcd", po::value(&r.vcd), "write a VCD waveform of the first --vcd-samples samples")(
      "vcd-samples", whole_number<std::uint64_t>("vcd-samples", &r.vcd_samples, 1, max_count),
      "samples in the VCD (at most --count)")("top",
                                              whole_number<std::size_t>("top", &r.top, 0, 1000000),
                                              "registers listed by toggle count")(
      "listing", po::bool_switch(&r.listing), "print every stage / microcode word and register");
  if (!o.parse(argc, argv)) return 0;
  const auto a = rtl_model::parse_architecture(cli_value("arch", arch));
  if (!a) throw std::invalid_argument("--arch " + arch + ": expected pipelined or serial");
  const fixed::pipeline_spec spec = analysis::load_spec(spec_name);
  // Identity calibration, no deviation: the datapath's cost does not depend on the constants.
  const fixed::pipeline_constants k = analysis::quantise(spec, {});
  const rtl_model::random_check_report rep = rtl_model::random_check(spec, k, *a, r);
  if (!json.empty()) analysis::write_text_file(json, rtl_json(spec, k, *a, r, rep));
  std::fputs(rep.problems.c_str(), stderr);
  std::fputs(rep.text.c_str(), stdout);
  return rep.ok() ? 0 : 1;
}

}  // namespace magfx::app
