// magfx rtl: the cycle-accurate rtl-model of a spec in one architecture: latency, throughput,
// resources, switching activity and a bit-exact check against fixed/ on a seeded random run.
#include <boost/program_options.hpp>
#include <chrono>
#include <cstdio>
#include <deque>
#include <fstream>
#include <iostream>
#include <memory>
#include <random>
#include <span>
#include <stdexcept>
#include <string>

#include "magfx/analysis/quantise.hpp"
#include "magfx/analysis/spec_json.hpp"
#include "magfx/fixed/heading_pipeline.hpp"
#include "magfx/rtl_model/activity.hpp"
#include "magfx/rtl_model/pipelined.hpp"
#include "magfx/rtl_model/serial.hpp"
#include "magfx/rtl_model/vcd_writer.hpp"

namespace po = boost::program_options;

namespace magfx::app {

namespace {

struct options {
  std::uint64_t samples = 100000;
  std::uint64_t seed = 1;
  std::string vcd;
  std::uint64_t vcd_samples = 32;
  std::size_t top = 10;
  bool listing = false;
};

// Every register grouped by scope: "scope: name[width] ...".
std::string register_listing(std::span<const rtl_model::register_info> regs) {
  std::string out, scope;
  for (const auto& r : regs) {
    if (r.scope != scope) {
      scope = r.scope;
      if (!out.empty()) out += '\n';
      out.append("  ").append(scope).append(":");
    }
    out.append(" ").append(r.name).append("[").append(std::to_string(r.width)).append("]");
  }
  return out + "\n";
}

void print_listing(const rtl_model::pipelined_model& m) {
  std::printf("stages (operations loading each stage register):\n");
  for (const auto& st : m.stages()) {
    std::string ops;
    for (const auto& o : st.ops) ops.append(ops.empty() ? "" : " + ").append(o);
    std::printf("  %3d %-28s %5ld bits  %s\n", st.index, st.name.c_str(), st.register_bits,
                ops.c_str());
  }
  std::printf("\nregisters (scope: name[width]):\n%s\n", register_listing(m.registers()).c_str());
}

void print_listing(const rtl_model::serial_model& m) {
  std::printf("microcode (address, operation, unit, argument):\n%s\n", m.program_listing().c_str());
  std::printf("registers (scope: name[width]):\n%s\n", register_listing(m.registers()).c_str());
}

// Raw inputs uniform over the full widths; binary angles uniform over the turn.
fixed::pipeline_input random_input(const fixed::pipeline_spec& s, std::mt19937_64& g) {
  auto sv = [&](int bits) {
    const std::int64_t lim = std::int64_t{1} << (bits - 1);
    return std::uniform_int_distribution<std::int64_t>(-lim, lim - 1)(g);
  };
  fixed::pipeline_input in;
  for (int n = 0; n < s.sensors; ++n)
    for (auto& v : in.mag[static_cast<std::size_t>(n)]) v = sv(s.mag_bits);
  in.pitch = g() & ((std::uint64_t{1} << s.attitude_bits) - 1U);
  in.roll = g() & ((std::uint64_t{1} << s.attitude_bits) - 1U);
  if (s.attitude == fixed::attitude_source::accelerometer)
    for (auto& v : in.accel) v = sv(s.accel_bits);
  return in;
}

template <class Model>
int run(const fixed::pipeline_spec& spec, const options& o) {
  // Identity calibration, no deviation: the datapath's cost does not depend on the constants.
  const fixed::pipeline_constants k = analysis::quantise(spec, {});
  Model m(spec, k);
  const fixed::heading_pipeline ref(spec, k);
  std::printf("magfx rtl: spec %s, architecture %s\n\n", spec.name.c_str(),
              m.cycles_per_sample() == 1 ? "pipelined" : "serial");
  std::printf("latency: %d clocks (sample accepted at edge t, out_valid after edge t + %d)\n",
              m.latency(), m.latency());
  std::printf("throughput: %.6g samples/clock (cycles per sample %d)\n\n",
              1.0 / m.cycles_per_sample(), m.cycles_per_sample());
  std::printf("resources:\n%s\n", m.resources().table().c_str());
  if (o.listing) print_listing(m);

  rtl_model::activity_counter act(m.registers());
  rtl_model::probe probe;
  probe.activity = &act;
  std::ofstream vcd_file;
  std::unique_ptr<rtl_model::vcd_writer> vcd;
  if (!o.vcd.empty()) {
    vcd_file.open(o.vcd);
    if (!vcd_file) throw std::runtime_error("cannot write --vcd file " + o.vcd);
    std::string module = "rtl_" + spec.name;
    for (char& c : module)
      if (c == '-' || c == '.' || c == '/') c = '_';  // a plain identifier for every viewer
    vcd = std::make_unique<rtl_model::vcd_writer>(
        vcd_file, m.registers(), module,
        "magfx rtl --spec " + spec.name + " --seed " + std::to_string(o.seed));
    probe.vcd = vcd.get();
  }
  m.attach_probe(&probe);
  std::mt19937_64 g(o.seed);
  std::deque<std::uint64_t> expect;
  std::uint64_t offered = 0, received = 0, mismatches = 0;
  fixed::pipeline_input next = random_input(spec, g);
  const auto t0 = std::chrono::steady_clock::now();
  while (received < o.samples) {
    if (m.step({offered < o.samples, next})) {
      expect.push_back(ref.run(next).heading);
      ++offered;
      next = random_input(spec, g);
    }
    if (!m.output().valid) continue;
    if (expect.empty() || m.output().stages->heading != expect.front()) {
      if (++mismatches <= 5)
        std::fprintf(stderr, "mismatch at output %llu, cycle %llu\n",
                     static_cast<unsigned long long>(received),
                     static_cast<unsigned long long>(m.cycle()));
    }
    if (!expect.empty()) expect.pop_front();
    if (++received == o.vcd_samples && vcd) {
      probe.vcd = nullptr;  // waveforms of the first samples only; activity continues
      vcd_file.close();
    }
  }
  const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("activity (seed %llu, %llu random samples):\n%s\n",
              static_cast<unsigned long long>(o.seed), static_cast<unsigned long long>(o.samples),
              act.summary(o.samples, o.top).c_str());
  if (!o.vcd.empty())
    std::printf("VCD: %s (first %llu samples, %zu registers)\n", o.vcd.c_str(),
                static_cast<unsigned long long>(o.vcd_samples), m.registers().size());
  std::printf("simulated %llu samples in %llu clocks, %.3f s (with activity counting)\n",
              static_cast<unsigned long long>(o.samples),
              static_cast<unsigned long long>(m.cycle()), sec);
  std::printf("register widths: %llu values outside their declared width\n",
              static_cast<unsigned long long>(probe.width_violations));
  std::printf("equivalence with fixed/: %llu samples, %llu mismatches (%s)\n",
              static_cast<unsigned long long>(o.samples),
              static_cast<unsigned long long>(mismatches),
              mismatches == 0 ? "bit-exact" : "FAILED");
  return mismatches == 0 && probe.width_violations == 0 ? 0 : 1;
}

}  // namespace

int cmd_rtl(int argc, char** argv) {
  options o;
  std::string spec_name = "default-16", arch = "pipelined";
  po::options_description desc("magfx rtl: cycle-accurate rtl-model of a pipeline spec\noptions");
  desc.add_options()("help,h", "this help")("spec", po::value(&spec_name)->default_value(spec_name),
                                            "shipped spec name or JSON file")(
      "arch", po::value(&arch)->default_value(arch), "pipelined | serial")(
      "samples", po::value(&o.samples)->default_value(o.samples), "random samples to simulate")(
      "seed", po::value(&o.seed)->default_value(o.seed), "random seed of the inputs")(
      "vcd", po::value(&o.vcd), "write a VCD waveform of the first --vcd-samples samples")(
      "vcd-samples", po::value(&o.vcd_samples)->default_value(o.vcd_samples), "samples in the VCD")(
      "top", po::value(&o.top)->default_value(o.top), "registers listed by toggle count")(
      "listing", po::bool_switch(&o.listing), "print every stage / microcode word and register");
  po::variables_map vm;
  po::store(po::parse_command_line(argc, argv, desc), vm);
  if (vm.count("help")) {
    std::cout << desc << '\n';
    return 0;
  }
  po::notify(vm);
  if (o.samples == 0) throw std::invalid_argument("--samples must be at least 1");
  const auto a = rtl_model::parse_architecture(arch);
  if (!a) throw std::invalid_argument("--arch " + arch + ": expected pipelined or serial");
  const fixed::pipeline_spec spec = analysis::load_spec(spec_name);
  return *a == rtl_model::architecture::pipelined ? run<rtl_model::pipelined_model>(spec, o)
                                                  : run<rtl_model::serial_model>(spec, o);
}

}  // namespace magfx::app
